#include "app/studio/error_image_rgba.h"

#include <algorithm>
#include <cmath>

namespace fsot::studio {
namespace {

struct Colour {
    double r, g, b;
};

// The ends of the ramp: a blue and a red of about the same lightness, so that neither sign
// reads as the larger error.
constexpr Colour kLow{0.23, 0.30, 0.75}, kZero{1.0, 1.0, 1.0}, kHigh{0.71, 0.02, 0.15};

std::uint8_t byte(double v) { return std::uint8_t(std::lround(std::clamp(v, 0.0, 1.0) * 255.0)); }

}  // namespace

std::vector<std::uint8_t> error_rgba(const std::vector<double>& error, double limit) {
    std::vector<std::uint8_t> rgba(error.size() * 4);
    for (std::size_t i = 0; i < error.size(); ++i) {
        const double t = std::clamp(error[i] / limit, -1.0, 1.0);
        const Colour& end = t < 0 ? kLow : kHigh;
        const double a = std::abs(t);
        rgba[4 * i] = byte(kZero.r + a * (end.r - kZero.r));
        rgba[4 * i + 1] = byte(kZero.g + a * (end.g - kZero.g));
        rgba[4 * i + 2] = byte(kZero.b + a * (end.b - kZero.b));
        rgba[4 * i + 3] = 255;
    }
    return rgba;
}

double shared_error_limit(const std::vector<double>& a, const std::vector<double>& b) {
    double limit = 1e-12;
    for (const auto* image : {&a, &b})
        for (double v : *image) limit = std::max(limit, std::abs(v));
    return limit;
}

}  // namespace fsot::studio
