#pragma once
#include <cstddef>
#include <cstdint>
#include <utility>
#include <vector>

#include "core/point_set.h"

namespace fsot {

// Pairs (a, b), a < b, of points of the unit cube where b is among the k nearest of a, or a of
// b, found in a grid of about 2 points a cell (core/cell_grid.h): each point's k nearest among
// the points of its cell and the 3^d cells around it (near enough for candidates: a point's k
// nearest of a well-spread set lie there for k up to about 8 in 2D). Ascending, without repeats.
std::vector<std::pair<std::uint32_t, std::uint32_t>> neighbour_pairs(const PointSet& points, int k);

// For each point, the others nearer than `radius` (ascending indices), exactly.
std::vector<std::vector<std::uint32_t>> points_within(const PointSet& points, double radius);

}  // namespace fsot
