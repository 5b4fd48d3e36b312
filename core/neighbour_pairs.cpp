#include "core/neighbour_pairs.h"

#include <algorithm>

#include "core/cell_grid.h"
#include "core/error.h"

namespace fsot {

std::vector<std::pair<std::uint32_t, std::uint32_t>> neighbour_pairs(const PointSet& points,
                                                                     int k) {
    if (k < 1) throw Error("neighbour pairs: k must be at least 1");
    const CellGrid grid(points, CellGrid::cells_per_axis(points.size(), points.dim, 2), false);
    std::vector<std::pair<std::uint32_t, std::uint32_t>> pairs;
    std::vector<std::uint32_t> around;
    for (std::uint32_t a = 0; a < points.size(); ++a) {
        grid.points_around(a, 1, around);
        const std::size_t keep = std::min<std::size_t>(k, around.size());
        std::partial_sort(around.begin(), around.begin() + keep, around.end(),
                          [&](std::uint32_t u, std::uint32_t v) {
                              const double du = grid.squared_distance(a, u);
                              const double dv = grid.squared_distance(a, v);
                              return du < dv || (du == dv && u < v);
                          });
        for (std::size_t e = 0; e < keep; ++e)
            pairs.emplace_back(std::min(a, around[e]), std::max(a, around[e]));
    }
    std::sort(pairs.begin(), pairs.end());
    pairs.erase(std::unique(pairs.begin(), pairs.end()), pairs.end());
    return pairs;
}

std::vector<std::vector<std::uint32_t>> points_within(const PointSet& points, double radius) {
    if (!(radius >= 0)) throw Error("points within: the radius must be 0 or more");
    const CellGrid grid(points, CellGrid::cells_per_axis(points.size(), points.dim, 2), false);
    std::vector<std::vector<std::uint32_t>> within(points.size());
    for (std::uint32_t a = 0; a < points.size(); ++a) grid.points_within(a, radius, within[a]);
    return within;
}

}  // namespace fsot
