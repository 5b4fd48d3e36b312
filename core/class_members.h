#pragma once
#include <cstdint>
#include <vector>

#include "scene.h"

namespace fsot {

// One class's points ordered by decreasing w (ties in index order), so that the kept set of any
// threshold z, {i : w(c_i) > z}, is a prefix: found by a binary search, never a scan.
//
// Index classes list their point indices directly. A pixel-kernel class stands for T x T
// classes, one per pixel, that share one kernel: it lists pixel offsets (dx, dy) instead, and
// the kept set of pixel p is every sample of the pixels p + (dx, dy) (toroidal) of the prefix.
//
// An index class that gives every point one weight (the usual class "all") lists nothing: its
// members are all points in index order, and `index` and `weight` stay empty (at a million
// points the list would be 12 MB; docs/bench.md "Memory").
struct ClassMembers {
    bool pixel = false;
    std::vector<std::uint32_t> index;  // Index classes: point indices
    std::vector<std::int32_t> dx, dy;  // Pixel classes: offsets
    std::vector<double> weight;        // w, decreasing
    // Index classes of every point with one weight: the point count and that weight (else 0).
    std::size_t every_point = 0;
    double every_weight = 0;

    // Number of entries (listed or not).
    std::size_t entries() const { return every_point ? every_point : weight.size(); }
    // Number of entries with w > z.
    std::size_t kept_entries(double z) const;
    // Number of points a projection at threshold z keeps: its entries, times `spp` samples per
    // pixel for pixel classes.
    std::size_t kept_points(double z, int spp) const {
        return kept_entries(z) * (pixel ? static_cast<std::size_t>(spp) : 1);
    }
    // The point indices and weights as lists, also for a class of every point (for the GPU).
    std::vector<std::uint32_t> listed_index() const;
    std::vector<double> listed_weight() const;
    // Instances a class draws from: T * T pixels, or 1.
    std::uint32_t instances = 1;
    // Multiplies the class's offsets (docs/algorithm.md "Pixel-coordinate scenes"): 1 for index
    // classes; for pixel classes 1 / rho, with rho the expected offset scale a point receives
    // per iteration (W / T^2 for unit, W E[k | kept] / T^4 for kept_fraction), so that a step
    // of d carries a point about all the way to its bins whatever the tile and kernel.
    double offset_factor = 1;
};

// 1 / rho above for a pixel class of `weight` (decreasing) on a T x T tile.
double pixel_offset_factor(const std::vector<double>& weight, int tile, OffsetScale scale);

ClassMembers build_class_members(const Scene& scene, const ClassSpec& spec);

// The kept point indices for instance `pixel` and threshold z. For index classes this points
// into `members.index` (null for a class of every point: kept entry r is point r); pixel
// classes fill `scratch`.
struct KeptSet {
    const std::uint32_t* index = nullptr;
    std::size_t size = 0;
    std::uint32_t point(std::size_t r) const {
        return index ? index[r] : static_cast<std::uint32_t>(r);
    }
};
KeptSet kept_set(const ClassMembers& members, const PointLayout& layout, double z,
                 std::uint32_t pixel, std::vector<std::uint32_t>& scratch);

}  // namespace fsot
