#pragma once
// Point sets with known spectra and distances, shared by the analysis tests.
#include <algorithm>
#include <cmath>
#include <random>

#include "core/point_set.h"
#include "core/scene.h"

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

// An n x n grid at the cell centres, each point moved by a Gaussian of `jitter` cell widths
// per coordinate (kept inside the square): a lattice with thermal noise.
inline PointSet perturbed_grid(int n, double jitter, unsigned seed) {
    std::mt19937_64 rng(seed);
    std::normal_distribution<double> g(0.0, jitter / n);
    PointSet p = regular_grid(n);
    for (double& x : p.coords) x = std::min(std::max(x + g(rng), 0.0), std::nextafter(1.0, 0.0));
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

// n points in two classes, red = first half, blue = second half: each class function is 1 on
// its own half and `other` on the other (paper Fig. 2 with other = 1/3).
inline Scene two_halves_scene(double other, std::size_t n = 1024) {
    Scene s;
    s.points.count = n;
    ClassSpec red, blue;
    red.name = "red";
    red.function = ClassFunction::staircase({{0, 1}, {0.5, other}});
    blue.name = "blue";
    blue.function = ClassFunction::staircase({{0, other}, {0.5, 1}});
    s.classes = {red, blue};
    s.validate();
    return s;
}

}  // namespace fsot::test
