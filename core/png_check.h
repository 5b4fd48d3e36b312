#pragma once
#include <cstddef>
#include <cstdint>
#include <string>
#include <utility>
#include <vector>

namespace fsot {

// What a PNG file's header promises, read without decoding anything.
struct PngLayout {
    std::uint32_t width = 0, height = 0;
    int channels = 0;  // after expansion: grey 1, grey + alpha 2, RGB or palette 3, RGBA 4
    int bit_depth = 0, colour_type = 0;
    bool interlaced = false;
    std::vector<std::pair<std::size_t, std::size_t>>
        image_data;  // (offset, length) of each IDAT body

    // Bytes of filtered scanlines the image data must inflate to (each row: a filter byte, then
    // its samples; Adam7 passes one after another), and the row lengths in order, filter byte
    // included.
    std::vector<std::uint64_t> scanline_lengths() const;
};

// Checks a PNG file's structure before a decoder sees it: the signature, every chunk's length
// and CRC, the IHDR values, a PLTE before the data of palette images, image data and the end
// chunk. Throws an Error "NAME: ..." in one line, so that a corrupt or truncated file never
// reaches libpng (which prints its own lines) and a header's size can be refused before any
// allocation. Corrupt compressed data under valid CRCs is left to the decoder.
PngLayout check_png(const unsigned char* data, std::size_t size, const std::string& name);

bool looks_like_png(const unsigned char* data, std::size_t size);

}  // namespace fsot
