#include "app/studio/framebuffer_pixels.h"

#include <algorithm>

#include "ui/gl.h"

namespace fsot::studio {

std::vector<std::uint8_t> read_framebuffer_rgba(int width, int height, unsigned int framebuffer) {
    std::vector<std::uint8_t> rows(std::size_t(width) * height * 4);
    glBindFramebuffer(GL_READ_FRAMEBUFFER, framebuffer);
    glReadBuffer(framebuffer ? GL_COLOR_ATTACHMENT0 : GL_BACK);
    glPixelStorei(GL_PACK_ALIGNMENT, 1);
    glReadPixels(0, 0, width, height, GL_RGBA, GL_UNSIGNED_BYTE, rows.data());
    // GL's row 0 is the bottom of the window.
    std::vector<std::uint8_t> flipped(rows.size());
    const std::size_t stride = std::size_t(width) * 4;
    for (int y = 0; y < height; ++y)
        std::copy_n(&rows[std::size_t(height - 1 - y) * stride], stride,
                    &flipped[std::size_t(y) * stride]);
    for (std::size_t i = 3; i < flipped.size(); i += 4) flipped[i] = 255;  // the window is opaque
    return flipped;
}

}  // namespace fsot::studio
