#pragma once
#include <cstddef>
#include <string>
#include <vector>

#include "core/point_set.h"
#include "core/scene.h"

namespace fsot {

// A subset of a point set to analyse (issue 3): a subclass (class t, threshold z: the points
// with w_t(c_i) > z), a class's support (z = 0), the union, an index range or a prefix.
struct SubsetSpec {
    enum class Kind { All, Subclass, IndexRange, Prefix } kind = Kind::All;
    int class_index = 0;     // Subclass
    double threshold = 0.0;  // Subclass: z
    std::size_t begin = 0, end = 0;  // IndexRange [begin, end); Prefix uses end = k

    std::string label() const;  // "all", "class1_red_z0.5", "prefix_256", ...
};

// Indices (ascending) of the points the scene puts in the subset. For pixel-coordinate classes a
// subclass is taken around pixel (0, 0).
std::vector<std::size_t> select_subset(const Scene& scene, const SubsetSpec& subset);

// The selected points, in index order.
PointSet gather(const PointSet& points, const std::vector<std::size_t>& indices);

}  // namespace fsot
