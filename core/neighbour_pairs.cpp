#include "core/neighbour_pairs.h"

#include <algorithm>
#include <cmath>

#include "core/error.h"

namespace fsot {
namespace {

// A grid of g^d cells over the unit cube, the points listed cell after cell.
struct CellGrid {
    int d, g;
    std::vector<std::uint32_t> start;  // g^d + 1
    std::vector<std::uint32_t> points;

    int cell_coordinate(double x) const {
        return std::min(g - 1, std::max(0, static_cast<int>(x * g)));
    }
    std::size_t cell_of(const double* x) const {
        std::size_t c = 0;
        for (int k = d - 1; k >= 0; --k) c = c * g + cell_coordinate(x[k]);
        return c;
    }
};

// About 2 points a cell, and at most 2^22 cells.
int cells_per_axis(std::size_t n, int d) {
    const double g = std::floor(std::pow(static_cast<double>(n) / 2, 1.0 / d));
    const double most = std::floor(std::pow(double(1 << 22), 1.0 / d));
    return static_cast<int>(std::max(1.0, std::min(g, most)));
}

// g cells per axis
CellGrid make_grid(const PointSet& points, int g) {
    CellGrid grid{points.dim, g, {}, {}};
    std::size_t cells = 1;
    for (int k = 0; k < grid.d; ++k) cells *= grid.g;
    grid.start.assign(cells + 1, 0);
    std::vector<std::size_t> cell(points.size());
    for (std::size_t i = 0; i < points.size(); ++i) {
        cell[i] = grid.cell_of(points.point(i));
        ++grid.start[cell[i] + 1];
    }
    for (std::size_t c = 0; c < cells; ++c) grid.start[c + 1] += grid.start[c];
    grid.points.resize(points.size());
    std::vector<std::uint32_t> next(grid.start.begin(), grid.start.end() - 1);
    for (std::size_t i = 0; i < points.size(); ++i)
        grid.points[next[cell[i]]++] = static_cast<std::uint32_t>(i);
    return grid;
}

double squared_distance(const PointSet& points, std::size_t a, std::size_t b) {
    double sum = 0;
    for (int k = 0; k < points.dim; ++k) {
        const double t = points.at(a, k) - points.at(b, k);
        sum += t * t;
    }
    return sum;
}

// The points of the cells within one cell of point a's in every coordinate, a left out.
void points_around(const CellGrid& grid, const PointSet& points, std::uint32_t a,
                   std::vector<std::uint32_t>& out) {
    out.clear();
    int lo[16], hi[16], at[16];
    for (int k = 0; k < grid.d; ++k) {
        const int c = grid.cell_coordinate(points.at(a, k));
        lo[k] = std::max(0, c - 1);
        hi[k] = std::min(grid.g - 1, c + 1);
        at[k] = lo[k];
    }
    for (;;) {
        std::size_t cell = 0;
        for (int k = grid.d - 1; k >= 0; --k) cell = cell * grid.g + at[k];
        for (std::uint32_t e = grid.start[cell]; e < grid.start[cell + 1]; ++e)
            if (grid.points[e] != a) out.push_back(grid.points[e]);
        int k = 0;
        for (; k < grid.d && at[k] == hi[k]; ++k) at[k] = lo[k];
        if (k == grid.d) return;
        ++at[k];
    }
}

}  // namespace

std::vector<std::pair<std::uint32_t, std::uint32_t>> neighbour_pairs(const PointSet& points,
                                                                     int k) {
    if (points.dim < 1 || points.dim > 16) throw Error("neighbour pairs: dimensions 1 to 16 only");
    if (k < 1) throw Error("neighbour pairs: k must be at least 1");
    const CellGrid grid = make_grid(points, cells_per_axis(points.size(), points.dim));
    std::vector<std::pair<std::uint32_t, std::uint32_t>> pairs;
    std::vector<std::uint32_t> around;
    for (std::uint32_t a = 0; a < points.size(); ++a) {
        points_around(grid, points, a, around);
        const std::size_t keep = std::min<std::size_t>(k, around.size());
        std::partial_sort(around.begin(), around.begin() + keep, around.end(),
                          [&](std::uint32_t u, std::uint32_t v) {
                              const double du = squared_distance(points, a, u);
                              const double dv = squared_distance(points, a, v);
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
    if (points.dim < 1 || points.dim > 16) throw Error("points within: dimensions 1 to 16 only");
    if (!(radius >= 0)) throw Error("points within: the radius must be 0 or more");
    // cells at least `radius` wide, so that the 3^d around a point's hold all that are nearer
    const int widest =
        radius > 0 ? static_cast<int>(std::max(1.0, std::floor(1 / radius))) : 1 << 30;
    const CellGrid grid =
        make_grid(points, std::min(widest, cells_per_axis(points.size(), points.dim)));
    std::vector<std::vector<std::uint32_t>> within(points.size());
    std::vector<std::uint32_t> around;
    for (std::uint32_t a = 0; a < points.size(); ++a) {
        points_around(grid, points, a, around);
        for (std::uint32_t b : around)
            if (squared_distance(points, a, b) < radius * radius) within[a].push_back(b);
        std::sort(within[a].begin(), within[a].end());
    }
    return within;
}

}  // namespace fsot
