#pragma once
// The finest class of each point: the class that claims the point most (largest w_t(c_i)),
// and among those the narrowest (smallest total weight sum_j w_t(c_j)), then the first. For a
// generated stippling (core/stipple_scene.h) it is the point's ink; for two-class, its half.
#include <vector>

#include "scene.h"

namespace fsot {

// Per point: a class index, or -1 where every class has weight 0. Index-coordinate scenes
// (pixel scenes have one class per pixel: an Error).
std::vector<int> finest_classes(const Scene& scene);

}  // namespace fsot
