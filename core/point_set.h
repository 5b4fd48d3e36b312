#pragma once
#include <cstddef>
#include <vector>

namespace fsot {

// n points in [0,1]^dim, stored point after point (row-major n x dim) in index order.
struct PointSet {
    int dim = 2;
    std::vector<double> coords;

    PointSet() = default;
    PointSet(std::size_t n, int dim) : dim(dim), coords(n * dim, 0.0) {}

    std::size_t size() const { return dim > 0 ? coords.size() / dim : 0; }
    double* point(std::size_t i) { return coords.data() + i * dim; }
    const double* point(std::size_t i) const { return coords.data() + i * dim; }
    double& at(std::size_t i, int k) { return coords[i * dim + k]; }
    double at(std::size_t i, int k) const { return coords[i * dim + k]; }
};

// Points drawn uniformly at random (white noise) from a seeded stream.
PointSet white_noise(std::size_t n, int dim, unsigned long long seed);

}  // namespace fsot
