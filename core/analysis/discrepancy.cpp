#include "core/analysis/discrepancy.h"

#include <algorithm>
#include <cmath>

#include "core/error.h"

namespace fsot {
namespace {

void check_points(const PointSet& points) {
    if (points.size() == 0) throw Error("discrepancy: no points");
}

// Sum over ordered pairs (i, j) of kernel(i, j), using symmetry: the diagonal once, each
// off-diagonal pair twice.
template <class Kernel>
double symmetric_pair_sum(std::size_t m, Kernel kernel) {
    double sum = 0;
    for (std::size_t i = 0; i < m; ++i) {
        sum += kernel(i, i);
        double row = 0;
        for (std::size_t j = i + 1; j < m; ++j) row += kernel(i, j);
        sum += 2 * row;
    }
    return sum;
}

}  // namespace

double wraparound_l2_discrepancy(const PointSet& points) {
    check_points(points);
    const int d = points.dim;
    const double m = static_cast<double>(points.size());
    const double pairs = symmetric_pair_sum(points.size(), [&](std::size_t i, std::size_t j) {
        double product = 1;
        for (int k = 0; k < d; ++k) {
            const double dx = std::abs(points.at(i, k) - points.at(j, k));
            product *= 1.5 - dx * (1 - dx);
        }
        return product;
    });
    return std::sqrt(std::max(0.0, pairs / (m * m) - std::pow(4.0 / 3.0, d)));
}

double centred_l2_discrepancy(const PointSet& points) {
    check_points(points);
    const int d = points.dim;
    const double m = static_cast<double>(points.size());
    double singles = 0;
    for (std::size_t i = 0; i < points.size(); ++i) {
        double product = 1;
        for (int k = 0; k < d; ++k) {
            const double a = std::abs(points.at(i, k) - 0.5);
            product *= 1 + 0.5 * a - 0.5 * a * a;
        }
        singles += product;
    }
    const double pairs = symmetric_pair_sum(points.size(), [&](std::size_t i, std::size_t j) {
        double product = 1;
        for (int k = 0; k < d; ++k) {
            const double a = std::abs(points.at(i, k) - 0.5), b = std::abs(points.at(j, k) - 0.5);
            product *= 1 + 0.5 * a + 0.5 * b - 0.5 * std::abs(points.at(i, k) - points.at(j, k));
        }
        return product;
    });
    const double squared = std::pow(13.0 / 12.0, d) - 2 * singles / m + pairs / (m * m);
    return std::sqrt(std::max(0.0, squared));
}

}  // namespace fsot
