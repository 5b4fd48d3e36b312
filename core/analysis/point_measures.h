#pragma once
#include "core/point_set.h"
#include "core/scene.h"

namespace fsot {

struct NearestNeighbour {
    double min = 0, mean = 0;  // divided by the hexagonal spacing sqrt(2 / (sqrt(3) m)) in 2D
};

NearestNeighbour nearest_neighbour_distance(const PointSet& points, bool toroidal);

}  // namespace fsot
