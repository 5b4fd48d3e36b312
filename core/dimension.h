#pragma once
// The largest dimension of a point set (domain.dimension in scene files, coordinates of point
// files): host and device code size their per-point arrays by it.

namespace fsot {

inline constexpr int kMaxDimension = 8;

}  // namespace fsot
