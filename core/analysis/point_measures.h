#pragma once
#include "core/point_set.h"
#include "core/scene.h"

namespace fsot {

struct NearestNeighbour {
    double min = 0, mean = 0;  // divided by the hexagonal spacing sqrt(2 / (sqrt(3) m)) in 2D
};

// Distances use all coordinates (toroidal: each coordinate wraps around the unit interval).
// In dimensions other than 2 they are divided by the grid spacing m^(-1/d) instead. Throws an
// Error for fewer than 2 points or 2 coordinates.
NearestNeighbour nearest_neighbour_distance(const PointSet& points, bool toroidal);

// The normalising spacing for m points in dimension d (see above).
double nearest_neighbour_unit(std::size_t m, int dim);

}  // namespace fsot
