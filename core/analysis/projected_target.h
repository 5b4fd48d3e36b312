#pragma once
#include <cstddef>
#include <vector>

#include "core/point_set.h"

namespace fsot {

// What the sliced Wasserstein distance needs of a target measure on one direction theta:
// the means of its projected quantile function over m equal-mass bins,
// b_j = m * integral over [(j-1)/m, j/m] of F^-1(u) du, and its second moment E[(theta . X)^2].
struct ProjectedBins {
    std::vector<double> bin_mean;
    double second_moment = 0;
};

// The unit cube [0,1]^d (exact quantiles, d <= 2 in closed form; larger d from dense stratified
// samples until the shared closed form of core/uniform_projection.h replaces them), or a
// measure given by dense samples (image targets: the more samples, the closer to the density).
class ProjectedTarget {
public:
    static ProjectedTarget uniform(int dim);
    static ProjectedTarget from_samples(PointSet samples);

    int dim() const { return dim_; }
    bool exact() const { return samples_.size() == 0; }
    ProjectedBins project(const double* theta, std::size_t m) const;

private:
    int dim_ = 2;
    PointSet samples_;  // empty: the exact unit cube
};

// P(theta . X <= s) for X uniform on [0,1]^d, d <= 2 (an Error above, until the shared closed
// form of core/uniform_projection.h is used): the volume of the cube below a hyperplane.
double uniform_projection_cdf(const double* theta, int dim, double s);

}  // namespace fsot
