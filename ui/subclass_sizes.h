#pragma once
#include <cstddef>
#include <vector>

#include "core/scene.h"

namespace fsot::ui {

// The subclasses a class function makes on the scene's points (paper eq. 5: the points with
// w(c_i) > z), summarised for the class editor. Staircases give one subclass per distinct
// value; continuous functions are summarised at a few thresholds.
struct SubclassSize {
    double threshold = 0;  // z
    std::size_t size = 0;  // number of points with w(c_i) > z
};

// Index-coordinate classes only (pixel kernels return an empty list). At most `max_levels`
// entries, ordered by increasing threshold (decreasing size).
std::vector<SubclassSize> subclass_sizes(const Scene& scene, const ClassFunction& f,
                                         int max_levels = 8);

}  // namespace fsot::ui
