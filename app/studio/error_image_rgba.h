#pragma once
#include <cstdint>
#include <vector>

namespace fsot::studio {

// An error tile's error image as RGBA8 (row 0 = pixel row j = 0, at the top), on a diverging
// ramp: blue at e = -limit (the estimate too low), white at 0, red at +limit (too high); values
// beyond the limit take its colour. Images drawn on one limit compare by eye.
std::vector<std::uint8_t> error_rgba(const std::vector<double>& error, double limit);

// The limit two images share: the largest |e| in either (a tiny positive number for images that
// are zero everywhere, so that they draw white).
double shared_error_limit(const std::vector<double>& a, const std::vector<double>& b);

}  // namespace fsot::studio
