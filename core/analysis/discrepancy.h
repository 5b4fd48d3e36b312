#pragma once
#include "core/point_set.h"

namespace fsot {

// Hickernell's L2 discrepancies of points in [0,1]^d against the uniform measure, returned as
// the discrepancy itself (the square root of the closed forms below). O(m^2 d) time.
//   Wrap-around: WD^2 = -(4/3)^d + 1/m^2 sum_ij prod_k (3/2 - |dx_k| (1 - |dx_k|))
//   Centred:     CD^2 = (13/12)^d - 2/m sum_i prod_k (1 + |x_k - 1/2|/2 - |x_k - 1/2|^2/2)
//                + 1/m^2 sum_ij prod_k (1 + |x_ik - 1/2|/2 + |x_jk - 1/2|/2 - |x_ik - x_jk|/2)
// Both are sums over the non-empty coordinate subsets u of the mean squared local discrepancy
// of the projection on u: over all wrapped boxes (wrap-around, invariant under toroidal
// translation) or over boxes from x to the nearest cube corner (centred).
double wraparound_l2_discrepancy(const PointSet& points);
double centred_l2_discrepancy(const PointSet& points);

}  // namespace fsot
