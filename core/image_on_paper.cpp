#include "core/image_on_paper.h"

namespace fsot {

bool has_alpha(const Image& image) { return image.channels == 2 || image.channels == 4; }

Image on_white_paper(const Image& image) {
    Image out = image;
    if (!has_alpha(image)) return out;
    const int nc = image.channels, alpha = nc - 1;
    for (std::size_t p = 0; p < out.pixels.size(); p += std::size_t(nc)) {
        const float uncovered = 1.0f - out.pixels[p + std::size_t(alpha)];
        for (int c = 0; c < alpha; ++c) out.pixels[p + std::size_t(c)] += uncovered;
    }
    return out;
}

}  // namespace fsot
