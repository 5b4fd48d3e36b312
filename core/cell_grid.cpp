#include "core/cell_grid.h"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <limits>
#include <string>

#include "core/dimension.h"
#include "core/error.h"

namespace fsot {
namespace {

// The cells of one axis within `reach` of cell c: `count` coordinates from `first` (taken
// modulo g on a torus), each once. A torus block as wide as the grid takes the whole axis.
struct AxisSpan {
    int first, count;
};

// Distances of points on the cells' faces come out a few units of the last place below what
// their cells' positions promise; searches look this fraction of a cell further.
constexpr double kRoundingMargin = 1e-6;

AxisSpan axis_span(int c, int reach, int g, bool toroidal) {
    if (toroidal) {
        if (2 * reach + 1 >= g) return {0, g};
        return {c - reach, 2 * reach + 1};
    }
    const int lo = std::max(0, c - reach), hi = std::min(g - 1, c + reach);
    return {lo, hi - lo + 1};
}

}  // namespace

int CellGrid::cells_per_axis(std::size_t n, int dim, double per_cell) {
    const double g = std::floor(std::pow(static_cast<double>(n) / per_cell, 1.0 / dim));
    const double most = std::floor(std::pow(double(1 << 22), 1.0 / dim));
    return static_cast<int>(std::max(1.0, std::min(g, most)));
}

CellGrid::CellGrid(const PointSet& points, int cells_per_axis, bool toroidal)
    : points_(points), g_(cells_per_axis), toroidal_(toroidal) {
    if (points.dim < 1 || points.dim > kMaxDimension)
        throw Error("cell grid: points need 1 to " + std::to_string(kMaxDimension) +
                    " coordinates, not " + std::to_string(points.dim));
    if (g_ < 1) throw Error("cell grid: needs at least 1 cell per axis");
    std::size_t cells = 1;
    for (int k = 0; k < points.dim; ++k) cells *= static_cast<std::size_t>(g_);
    // A counting sort by cell: the points land cell after cell, in index order within a cell.
    std::vector<std::size_t> cell(points.size());
    start_.assign(cells + 1, 0);
    for (std::size_t i = 0; i < points.size(); ++i) {
        std::size_t c = 0;
        for (int k = points.dim - 1; k >= 0; --k) c = c * g_ + coordinate(points.at(i, k));
        cell[i] = c;
        ++start_[c + 1];
    }
    for (std::size_t c = 0; c < cells; ++c) start_[c + 1] += start_[c];
    members_.resize(points.size());
    std::vector<std::uint32_t> next(start_.begin(), start_.end() - 1);
    for (std::size_t i = 0; i < points.size(); ++i)
        members_[next[cell[i]]++] = static_cast<std::uint32_t>(i);
}

int CellGrid::coordinate(double x) const {
    return std::min(g_ - 1, std::max(0, static_cast<int>(x * g_)));
}

double CellGrid::squared_distance(std::size_t a, std::size_t b) const {
    double sum = 0;
    for (int k = 0; k < points_.dim; ++k) {
        double d = std::abs(points_.at(a, k) - points_.at(b, k));
        if (toroidal_) d = std::min(d, 1 - d);
        sum += d * d;
    }
    return sum;
}

// Calls visit(cell) for every cell at most `reach` cells from point a's along every axis, or
// with `ring_only` for those exactly `reach` away along at least one (Chebyshev distance),
// each once; the first axis varies fastest.
template <typename Visit>
void CellGrid::visit_block(std::size_t a, int reach, bool ring_only, Visit&& visit) const {
    const int d = points_.dim;
    int centre[kMaxDimension], at[kMaxDimension];
    AxisSpan span[kMaxDimension];
    for (int k = 0; k < d; ++k) {
        centre[k] = coordinate(points_.at(a, k));
        span[k] = axis_span(centre[k], reach, g_, toroidal_);
        at[k] = 0;
    }
    for (;;) {
        std::size_t cell = 0;
        int farthest = 0;
        for (int k = d - 1; k >= 0; --k) {
            int c = span[k].first + at[k];
            if (c < 0) c += g_;  // wraps (a torus span starts at most reach < g / 2 below 0)
            if (c >= g_) c -= g_;
            int apart = std::abs(c - centre[k]);
            if (toroidal_) apart = std::min(apart, g_ - apart);
            farthest = std::max(farthest, apart);
            cell = cell * g_ + c;
        }
        if (!ring_only || farthest == reach) visit(cell);
        int k = 0;
        for (; k < d && at[k] + 1 == span[k].count; ++k) at[k] = 0;
        if (k == d) return;
        ++at[k];
    }
}

double CellGrid::nearest_squared(std::size_t a) const {
    const double cell = 1.0 / g_;
    double best = std::numeric_limits<double>::infinity();
    for (int ring = 0;; ++ring) {
        visit_block(a, ring, true, [&](std::size_t c) {
            for (std::uint32_t e = start_[c]; e < start_[c + 1]; ++e)
                if (members_[e] != a) best = std::min(best, squared_distance(a, members_[e]));
        });
        // A point of a cell more than `ring` cells away along some axis is at least `ring`
        // cell widths away; a millionth of a cell less, for the rounding of the distances of
        // points on the cells' faces (the torus's 1 - d above all).
        const double reach = (ring - kRoundingMargin) * cell;
        if (ring > 0 && best <= reach * reach) break;
        if (toroidal_ ? 2 * ring + 1 >= g_ : ring >= g_ - 1) break;  // every cell seen
    }
    return best;
}

void CellGrid::points_around(std::size_t a, int reach, std::vector<std::uint32_t>& out) const {
    out.clear();
    visit_block(a, reach, false, [&](std::size_t c) {
        for (std::uint32_t e = start_[c]; e < start_[c + 1]; ++e)
            if (members_[e] != a) out.push_back(members_[e]);
    });
}

void CellGrid::points_within(std::size_t a, double radius, std::vector<std::uint32_t>& out) const {
    if (!(radius >= 0)) throw Error("cell grid: the radius must be 0 or more");
    out.clear();
    // A point within `radius` lies at most ceil(radius g) cells away along every axis; one
    // more where radius g is an integer or just below, for the rounding of the distances of
    // points on the cells' faces.
    const int reach =
        static_cast<int>(std::min<double>(g_, std::floor(radius * g_ + kRoundingMargin) + 1));
    visit_block(a, reach, false, [&](std::size_t c) {
        for (std::uint32_t e = start_[c]; e < start_[c + 1]; ++e)
            if (members_[e] != a && squared_distance(a, members_[e]) < radius * radius)
                out.push_back(members_[e]);
    });
    std::sort(out.begin(), out.end());
}

}  // namespace fsot
