#include "app/studio/spectrum_rgba.h"

#include <algorithm>
#include <cmath>

#include "core/analysis/spectrum_image.h"

namespace fsot::studio {

std::vector<std::uint8_t> spectrum_rgba(const PowerSpectrum& s) {
    const std::vector<float> grey = tone_map(s);
    std::vector<std::uint8_t> rgba(grey.size() * 4);
    for (std::size_t i = 0; i < grey.size(); ++i) {
        auto g = std::uint8_t(std::lround(std::clamp(grey[i], 0.0f, 1.0f) * 255.0f));
        rgba[4 * i] = rgba[4 * i + 1] = rgba[4 * i + 2] = g;
        rgba[4 * i + 3] = 255;
    }
    return rgba;
}

}  // namespace fsot::studio
