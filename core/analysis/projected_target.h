#pragma once
#include <cstddef>
#include <cstdint>
#include <vector>

#include "core/optimizer/projection_sort.h"
#include "core/point_set.h"
#include "core/target_distribution.h"

namespace fsot {

// What the sliced Wasserstein distance needs of a target measure on one direction theta:
// the means of its projected quantile function over m equal-mass bins,
// b_j = m * integral over [(j-1)/m, j/m] of F^-1(u) du, and its second moment E[(theta . X)^2].
struct ProjectedBins {
    std::vector<double> bin_mean;
    double second_moment = 0;
};

// One direction's projected samples and their sort's scratch, kept from one direction to the
// next: a target of 2^16 samples or more would otherwise allocate and clear 1.3 MB each time.
struct ProjectionScratch {
    std::vector<double> values;
    std::vector<KeyedValue> keyed;
};

// The unit cube [0,1]^d (exact quantiles and bin means from core/optimizer/uniform_projection.h),
// or a measure given by dense samples (image targets: the more samples, the closer to the density).
class ProjectedTarget {
  public:
    static ProjectedTarget uniform(int dim);
    static ProjectedTarget from_samples(PointSet samples);
    // Exact when the distribution is analytic (uniform), else `samples` stratified draws from
    // `seed`.
    static ProjectedTarget from_distribution(const TargetDistribution& target, std::size_t samples,
                                             std::uint64_t seed);

    int dim() const { return dim_; }
    bool exact() const { return samples_.size() == 0; }
    ProjectedBins project(const double* theta, std::size_t m) const;
    ProjectedBins project(const double* theta, std::size_t m, ProjectionScratch& scratch) const;

  private:
    int dim_ = 2;
    PointSet samples_;  // empty: the exact unit cube
};

}  // namespace fsot
