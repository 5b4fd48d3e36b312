#pragma once
#include <cstddef>
#include <cstdint>
#include <vector>

#include "core/point_set.h"

namespace fsot {

// Points of the unit cube [0,1]^d bucketed in g^d equal cells (g per axis), so that the points
// near one are found among a few cells instead of all n. The cube is bounded, or a torus where
// every coordinate wraps around the unit interval (distances min(|dx|, 1 - |dx|) per axis).
// Points on a cell's face belong to the cell above it, points at 1 to the last cell; points
// outside the cube go to the border cells, which keeps the bounded searches exact.
// Nearest-neighbour measures (core/analysis/point_measures.h) and the label swaps' candidate
// pairs (core/neighbour_pairs.h) both search it.
class CellGrid {
  public:
    // About `per_cell` points a cell for n points in dimension `dim`, and at most 2^22 cells.
    static int cells_per_axis(std::size_t n, int dim, double per_cell);

    // Holds a reference to `points`, which must outlive the grid. Throws an Error for
    // dimensions outside 1 to kMaxDimension or fewer than 1 cell per axis.
    CellGrid(const PointSet& points, int cells_per_axis, bool toroidal);

    int cells_per_axis() const { return g_; }
    bool toroidal() const { return toroidal_; }

    // Squared distance between points a and b (wrapping on the torus).
    double squared_distance(std::size_t a, std::size_t b) const;

    // Squared distance from point a to its nearest other point, exactly; infinity for one point.
    double nearest_squared(std::size_t a) const;

    // The points other than a in the cells at most `reach` cells from a's along every axis
    // (wrapping on the torus), each cell once: `out` is overwritten, in cell order.
    void points_around(std::size_t a, int reach, std::vector<std::uint32_t>& out) const;

    // The points other than a nearer to it than `radius` (ascending indices into `out`).
    void points_within(std::size_t a, double radius, std::vector<std::uint32_t>& out) const;

  private:
    int coordinate(double x) const;
    template <typename Visit>
    void visit_block(std::size_t a, int reach, bool ring_only, Visit&& visit) const;

    const PointSet& points_;
    int g_;
    bool toroidal_;
    std::vector<std::uint32_t> start_;    // g^d + 1: where each cell's points begin in members_
    std::vector<std::uint32_t> members_;  // the points, cell after cell, ascending within a cell
};

}  // namespace fsot
