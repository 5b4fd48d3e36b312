#pragma once
#include <cstdint>
#include <vector>

#include "core/scene.h"

namespace fsot::ui {

// What the points view shows of each point: per-class visibility and the optional
// "only this subclass" filter (class t and threshold z: the points with w_t(c_i) > z).
struct PointFilter {
    std::vector<bool> class_visible;  // missing entries count as visible
    bool only_subclass = false;
    int subclass_class = 0;
    double subclass_threshold = 0.0;

    bool operator==(const PointFilter& o) const {
        return class_visible == o.class_visible && only_subclass == o.only_subclass &&
               subclass_class == o.subclass_class && subclass_threshold == o.subclass_threshold;
    }
};

// The class a point shows: the one with the largest w_t(c_i), the first on ties; -1 when no
// class holds the point. Pixel-coordinate scenes have one kernel class that every point is
// in: 0.
std::vector<int> strongest_classes(const Scene& scene);

// RGBA8 per point (R in the lowest byte): the strongest class's colour, alpha 0 for points
// hidden by `filter`. Points in no class are drawn in a neutral grey.
std::vector<std::uint32_t> point_colors(const Scene& scene, const std::vector<int>& strongest,
                                        const PointFilter& filter);

// Whether point i passes the subclass filter (w_t(c_i) > z; pixel kernels around pixel (0, 0)).
bool in_subclass(const Scene& scene, std::size_t i, int class_index, double threshold);

}  // namespace fsot::ui
