#pragma once
#include <string>
#include <vector>

namespace fsot {

// A float image, row 0 at the top, channels interleaved, values as stored (8/16-bit scaled
// to [0,1]).
struct Image {
    int width = 0, height = 0, channels = 0;
    std::vector<float> pixels;

    float at(int x, int y, int c) const { return pixels[(std::size_t(y) * width + x) * channels + c]; }
};

// Reads PNG, JPEG, EXR, ... through OpenImageIO when the build has it; binary PGM/PPM (P5/P6)
// and PFM always. Throws an Error naming the file when it is missing or unreadable.
Image read_image(const std::string& path);

// Writes an 8-bit image (PNG through OpenImageIO; .pgm/.ppm always), atomically.
void write_image_8bit(const std::string& path, int width, int height, int channels,
                      const std::vector<unsigned char>& pixels);

// Writes a float32 image with named channels (EXR through OpenImageIO), atomically. Throws an
// Error naming the file when the build has no OpenImageIO or the write fails.
void write_image_float(const std::string& path, int width, int height, int channels,
                       const std::vector<float>& pixels, const std::vector<std::string>& channel_names);
// True when this build writes float images (it has OpenImageIO).
bool float_images_supported();

}  // namespace fsot
