#pragma once
#include <cstdint>
#include <vector>

namespace fsot::studio {

// Reads the window's back buffer (call before the swap) as RGBA, row 0 at the top, alpha 255:
// what a screenshot writes (core/image.h's write_image_8bit, the one PNG writer).
std::vector<std::uint8_t> read_framebuffer_rgba(int width, int height,
                                                unsigned int framebuffer = 0);

}  // namespace fsot::studio
