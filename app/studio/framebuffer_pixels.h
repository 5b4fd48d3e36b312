#pragma once
#include <cstdint>
#include <string>
#include <vector>

namespace fsot::studio {

// Writes 8-bit RGBA (row 0 at the top) as PNG with stb_image_write, which the studio links
// anyway (Debian's ImGui needs libstb); creates the parent folder. Throws an Error naming the
// file when it cannot be written.
void write_png_rgba(const std::string& path, int width, int height,
                    const std::vector<std::uint8_t>& rgba);

// Reads the window's back buffer (call before the swap) as RGBA, row 0 at the top.
std::vector<std::uint8_t> read_framebuffer_rgba(int width, int height, unsigned int framebuffer = 0);

}  // namespace fsot::studio
