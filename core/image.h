#pragma once
#include <cstdint>
#include <string>
#include <vector>

namespace fsot {

// A float image, row 0 at the top, channels interleaved, values as stored (8/16-bit scaled
// to [0,1]).
struct Image {
    int width = 0, height = 0, channels = 0;
    std::vector<float> pixels;

    float at(int x, int y, int c) const {
        return pixels[(std::size_t(y) * width + x) * channels + c];
    }
};

// Limits on images read as targets (docs/scene-format.md): the size in a file's header is
// checked against them before any pixel is decoded or allocated.
inline constexpr std::uint64_t kMaxImagePixels = std::uint64_t(1) << 26;  // 8192 x 8192
inline constexpr std::uint64_t kMaxImageSide = std::uint64_t(1) << 20;
inline constexpr std::uint64_t kMaxImageFileBytes = std::uint64_t(1) << 30;

// "" when a width x height image is within the limits, else why not ("is 100000 x 100000
// pixels; the limit is ...").
inline std::string image_size_problem(std::uint64_t width, std::uint64_t height) {
    if (width == 0 || height == 0) return "has no pixels";
    if (width <= kMaxImageSide && height <= kMaxImageSide && width * height <= kMaxImagePixels)
        return "";
    return "is " + std::to_string(width) + " x " + std::to_string(height) +
           " pixels; the limit is " + std::to_string(kMaxImagePixels) + " pixels (8192 x 8192), " +
           std::to_string(kMaxImageSide) + " a side";
}

// Reads PNG, JPEG, EXR, ... through OpenImageIO when the build has it; binary PGM/PPM (P5/P6)
// and PFM always. Throws a one-line Error naming the file when it is missing, unreadable,
// corrupt (PNG structure and CRCs are checked before decoding), too large, or holds non-finite
// values or values above a Netpbm file's maximum.
Image read_image(const std::string& path);

// The same from a file's bytes; `name` stands for the file in messages (and picks the format by
// extension where the content does not); `path`, when given, lets OpenImageIO open non-PNG
// formats by name.
Image decode_image(const std::string& bytes, const std::string& name, const std::string& path = "");

// Writes an 8-bit image (PNG through OpenImageIO; .pgm/.ppm always), atomically: `pixels` holds
// width x height x channels values, row 0 at the top. The one PNG writer: `fsot` and the
// studio's screenshots and spectrum exports use it.
void write_image_8bit(const std::string& path, int width, int height, int channels,
                      const std::vector<unsigned char>& pixels);

// Writes linear float values (row 0 at the top, channels interleaved), atomically: .pfm always,
// .exr (32-bit float, channels named by `channel_names` where given) and .png (16-bit, values
// clamped to [0, 1]) through OpenImageIO.
void write_image_float(const std::string& path, int width, int height, int channels,
                       const std::vector<float>& pixels,
                       const std::vector<std::string>& channel_names = {});
// True when this build writes .exr and .png float images (it has OpenImageIO).
bool float_images_supported();

}  // namespace fsot
