#pragma once
// How close m dots can come to an ink's density at best: a lower bound of the sliced W2 that
// `fsot stipple --report` measures (docs/stippling.md, "Small inks"). Along a direction theta,
// m points are an m-point measure of weight 1/m each, and the best such measure of a 1D density
// is the means of its m equal-mass quantile bins (the bins the optimizer matches, eq. 15): its
// W2^2 is the mass-weighted variance within the bins. No point set does better in any
// direction, so the mean of that over the directions bounds SW2^2 from below; for m = 1 it is
// the projected variance, trace(Sigma) / 2 in 2D.
#include <cstddef>
#include <vector>

namespace fsot {

// The accuracy goal of a stippling: SW2 x sqrt(m) of every class to its target (docs/stippling.md).
inline constexpr double kStippleAccuracyGoal = 0.08;

// SW2 x sqrt(m) that no set of m points can go below for the density `values` (row 0 at the
// top; its mass at the pixel centres, x = (col + 1/2) / max(width, height)), over
// `directions` stratified angles of the half circle.
double stipple_sw2_bound(const std::vector<double>& values, int width, int height, std::size_t m,
                         int directions = 16);

}  // namespace fsot
