#pragma once
#include <cstddef>
#include <cstdint>
#include <vector>

#include "core/point_set.h"

namespace fsot {

// Monte-Carlo integration error over random integrands on [0,1]^d with known integrals
// (paper Fig. 14/15), as mean squared error over the integrands of the equal-weight estimate
// (1/m) sum f(x_i):
//   Gaussian  f(x) = exp(-|x - c|^2 / (2 s^2)), c uniform in the cube, s uniform in
//             [0.1, 0.4] (the integral is a product of erf differences);
//   Heaviside f(x) = 1 where (x - p) . v > 0, p uniform in the cube, v a uniform direction
//             (the integral is one minus the uniform projection CDF at p . v).
// The integrands are drawn from `seed`: the same seed gives the same integrands for every set.
struct IntegrationOptions {
    int integrands = 256;
    std::uint64_t seed = 20220;
};

struct IntegrationError {
    double gaussian_mse = 0, heaviside_mse = 0;
};

IntegrationError integration_error(const PointSet& points, const IntegrationOptions& options = {});

// The same errors for every prefix of the first k points, k = 1..m (progressive sets; one pass
// over the points per integrand). Entry k - 1 is the prefix of k points.
struct ProgressiveError {
    std::vector<double> gaussian_mse, heaviside_mse;
};

ProgressiveError progressive_integration_error(const PointSet& points,
                                               const IntegrationOptions& options = {});

}  // namespace fsot
