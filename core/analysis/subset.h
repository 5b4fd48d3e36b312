#pragma once
#include <cstddef>
#include <string>
#include <vector>

#include "core/point_set.h"
#include "core/scene.h"

namespace fsot {

// A subset of a point set to analyse: a subclass (class t, threshold z: the points
// with w_t(c_i) > z), a class's support (z = 0), the union, an index range or a prefix.
struct SubsetSpec {
    enum class Kind { All, Subclass, IndexRange, Prefix } kind = Kind::All;
    int class_index = 0;             // Subclass
    double threshold = 0.0;          // Subclass: z
    std::size_t begin = 0, end = 0;  // IndexRange [begin, end); Prefix uses end = k
    std::string class_name;          // Subclass: only for label(); filled by subclass()

    std::string label() const;  // "all", "class1_red_z0.5", "prefix_256", ...

    static SubsetSpec all();
    static SubsetSpec subclass(const Scene& scene, int class_index, double threshold);
    static SubsetSpec index_range(std::size_t begin, std::size_t end);
    static SubsetSpec prefix(std::size_t k);
};

// Indices (ascending) of the points the scene puts in the subset. For pixel-coordinate classes a
// subclass is taken around pixel (0, 0). Subclasses come from the optimizer's member lists
// (core/class_members.h), so both agree. Throws an Error for a class index, threshold or range
// the scene cannot have.
std::vector<std::size_t> select_subset(const Scene& scene, const SubsetSpec& subset);

// The selected points, in index order.
PointSet gather(const PointSet& points, const std::vector<std::size_t>& indices);

// "t:z" with t a class index or name ("1:0.5", "red:0"), as `fsot analyze --subclass` takes it.
SubsetSpec parse_subclass(const Scene& scene, const std::string& text);
// "b:e" for the index range [b, e).
SubsetSpec parse_index_range(const std::string& text);

// What `fsot analyze` looks at when no subset is named: the union, and for index-coordinate
// scenes each class's subclasses at the distinct levels of its class function when it has at
// most a few (staircases, boxes), else its support and its upper half (z = 0 and z = 0.5).
// Subsets selecting the same points as an earlier one are left out.
std::vector<SubsetSpec> default_subsets(const Scene& scene);

}  // namespace fsot
