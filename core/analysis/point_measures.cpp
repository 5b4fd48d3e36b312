#include "core/analysis/point_measures.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

#include "core/error.h"

namespace fsot {
namespace {

// Points bucketed in a G x G grid over their first two coordinates, about one point per cell:
// the nearest neighbour is found by visiting rings of cells outwards.
class CellGrid {
  public:
    CellGrid(const PointSet& points, bool toroidal)
        : points_(points),
          toroidal_(toroidal),
          side_(std::max<std::size_t>(1, static_cast<std::size_t>(std::sqrt(points.size())))) {
        std::vector<std::size_t> counts(side_ * side_ + 1, 0);
        for (std::size_t i = 0; i < points.size(); ++i) ++counts[cell_of(i) + 1];
        for (std::size_t c = 1; c < counts.size(); ++c) counts[c] += counts[c - 1];
        start_ = counts;
        members_.resize(points.size());
        for (std::size_t i = 0; i < points.size(); ++i) members_[counts[cell_of(i)]++] = i;
    }

    // Squared distance from point i to its nearest other point.
    double nearest_squared(std::size_t i) const {
        const long cx = cell_coord(points_.at(i, 0)), cy = cell_coord(points_.at(i, 1));
        const long side = static_cast<long>(side_);
        const double cell = 1.0 / static_cast<double>(side_);
        double best = std::numeric_limits<double>::infinity();
        for (long ring = 0;; ++ring) {
            visit_ring(i, cx, cy, ring, best);
            // Every point outside the (2 ring + 1)^2 block is at least `ring` cells away.
            const double reach = ring * cell;
            if (best <= reach * reach) break;
            if (toroidal_ ? 2 * ring + 1 >= side : ring >= side) break;
        }
        return best;
    }

  private:
    long cell_coord(double v) const {
        const long side = static_cast<long>(side_);
        return std::clamp(static_cast<long>(v * side), 0L, side - 1);
    }
    std::size_t cell_of(std::size_t i) const {
        return cell_coord(points_.at(i, 1)) * side_ + cell_coord(points_.at(i, 0));
    }

    double distance_squared(std::size_t i, std::size_t j) const {
        double d2 = 0;
        for (int k = 0; k < points_.dim; ++k) {
            double d = std::abs(points_.at(i, k) - points_.at(j, k));
            if (toroidal_) d = std::min(d, 1 - d);
            d2 += d * d;
        }
        return d2;
    }

    // The cells at Chebyshev distance exactly `ring` from (cx, cy).
    void visit_ring(std::size_t i, long cx, long cy, long ring, double& best) const {
        const long side = static_cast<long>(side_);
        for (long dy = -ring; dy <= ring; ++dy) {
            const bool edge_row = dy == -ring || dy == ring;
            for (long dx = -ring; dx <= ring; dx += edge_row ? 1 : 2 * ring) {
                long x = cx + dx, y = cy + dy;
                if (toroidal_) {
                    x = ((x % side) + side) % side;
                    y = ((y % side) + side) % side;
                } else if (x < 0 || y < 0 || x >= side || y >= side) {
                    if (ring == 0) break;
                    continue;
                }
                visit_cell(i, static_cast<std::size_t>(y) * side_ + x, best);
                if (ring == 0) break;
            }
        }
    }

    void visit_cell(std::size_t i, std::size_t cell, double& best) const {
        for (std::size_t k = start_[cell]; k < start_[cell + 1]; ++k)
            if (members_[k] != i) best = std::min(best, distance_squared(i, members_[k]));
    }

    const PointSet& points_;
    bool toroidal_;
    std::size_t side_;
    std::vector<std::size_t> start_, members_;
};

}  // namespace

double nearest_neighbour_unit(std::size_t m, int dim) {
    const double n = static_cast<double>(m);
    if (dim == 2) return std::sqrt(2 / (std::sqrt(3.0) * n));
    return std::pow(n, -1.0 / dim);
}

NearestNeighbour nearest_neighbour_distance(const PointSet& points, bool toroidal) {
    if (points.dim < 2)
        throw Error("nearest-neighbour distance: points need at least 2 coordinates");
    if (points.size() < 2) throw Error("nearest-neighbour distance: needs at least 2 points");
    const CellGrid grid(points, toroidal);
    double min2 = std::numeric_limits<double>::infinity(), sum = 0;
    for (std::size_t i = 0; i < points.size(); ++i) {
        const double d2 = grid.nearest_squared(i);
        min2 = std::min(min2, d2);
        sum += std::sqrt(d2);
    }
    const double unit = nearest_neighbour_unit(points.size(), points.dim);
    return {std::sqrt(min2) / unit, sum / static_cast<double>(points.size()) / unit};
}

}  // namespace fsot
