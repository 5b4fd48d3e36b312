#pragma once
// Point sets with known spectra and distances, shared by the analysis tests.
#include <random>

#include "core/point_set.h"

namespace fsot::test {

// n x n points at the cell centres ((i + 0.5) / n, (j + 0.5) / n).
inline PointSet regular_grid(int n) {
    PointSet p(static_cast<std::size_t>(n) * n, 2);
    for (int j = 0; j < n; ++j)
        for (int i = 0; i < n; ++i) {
            p.at(j * n + i, 0) = (i + 0.5) / n;
            p.at(j * n + i, 1) = (j + 0.5) / n;
        }
    return p;
}

// One uniform point in each cell of an n x n grid.
inline PointSet jittered_grid(int n, unsigned seed) {
    std::mt19937_64 rng(seed);
    std::uniform_real_distribution<double> u(0.0, 1.0);
    PointSet p(static_cast<std::size_t>(n) * n, 2);
    for (int j = 0; j < n; ++j)
        for (int i = 0; i < n; ++i) {
            p.at(j * n + i, 0) = (i + u(rng)) / n;
            p.at(j * n + i, 1) = (j + u(rng)) / n;
        }
    return p;
}

}  // namespace fsot::test
