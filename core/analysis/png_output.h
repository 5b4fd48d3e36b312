#pragma once
#include <string>
#include <vector>

namespace fsot {

// True when this build writes PNG files (OpenImageIO was found).
bool png_output_available();

// An 8-bit grey PNG of width x height values in [0, 1], row-major from the top, written
// atomically. Throws an Error naming the file when the build has no PNG support or writing fails.
void write_grey_png(const std::string& path, int width, int height, const std::vector<float>& grey);

}  // namespace fsot
