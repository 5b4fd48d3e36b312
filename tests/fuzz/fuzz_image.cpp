// libFuzzer target: the image loader (core/image.cpp: Netpbm, PFM; core/png_check.cpp and
// core/oiio/png_data_check.cpp: the PNG checks, then OpenImageIO's decoder on what passes). The
// first byte picks the file name's extension; the rest is the file. Any input must give an image
// of finite values or an fsot::Error.
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <string>

#include "core/error.h"
#include "core/image.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    if (size < 1) return 0;
    static const char* names[] = {"fuzz.pgm", "fuzz.ppm", "fuzz.pfm", "fuzz.png"};
    const std::string name = names[data[0] & 3];
    const std::string bytes(reinterpret_cast<const char*>(data + 1), size - 1);
    try {
        fsot::Image img = fsot::decode_image(bytes, name, "/nonexistent-fuzz-folder/" + name);
        if (img.width < 1 || img.height < 1 || img.channels < 1 ||
            img.pixels.size() != std::size_t(img.width) * img.height * img.channels)
            __builtin_trap();
        for (float v : img.pixels)
            if (!std::isfinite(v)) __builtin_trap();
    } catch (const fsot::Error&) {}
    return 0;
}
