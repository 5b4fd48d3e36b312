#pragma once
#include <cstdint>
#include <vector>

namespace fsot {

struct ProjectedPoint {
    double p;             // projection theta . x
    std::uint32_t index;  // point (or target sample) index
};

// Sorts by p. Projections of a point set spread over a known interval, so a distribution sort
// (about one bucket per element, then insertion within buckets) runs in linear time: several
// times faster than a comparison sort for the thousands of keys of a projection. Crowded
// buckets (strongly clustered data) fall back to std::sort, so the worst case stays n log n.
// Ties keep no particular order; the order is deterministic for given input.
void sort_projected(std::vector<ProjectedPoint>& points, std::vector<ProjectedPoint>& buffer,
                    std::vector<std::uint32_t>& counts);

}  // namespace fsot
