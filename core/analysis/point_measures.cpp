#include "core/analysis/point_measures.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "core/cell_grid.h"
#include "core/error.h"

namespace fsot {

double nearest_neighbour_unit(std::size_t m, int dim) {
    const double n = static_cast<double>(m);
    if (dim == 2) return std::sqrt(2 / (std::sqrt(3.0) * n));
    return std::pow(n, -1.0 / dim);
}

NearestNeighbour nearest_neighbour_distance(const PointSet& points, bool toroidal) {
    if (points.dim < 2)
        throw Error("nearest-neighbour distance: points need at least 2 coordinates");
    if (points.size() < 2) throw Error("nearest-neighbour distance: needs at least 2 points");
    // about one point a cell: most nearest neighbours lie in the cell or the 3^d around it
    const CellGrid grid(points, CellGrid::cells_per_axis(points.size(), points.dim, 1), toroidal);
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
