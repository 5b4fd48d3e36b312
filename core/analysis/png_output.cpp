#include "core/analysis/png_output.h"

#include <algorithm>
#include <cmath>

#include "core/atomic_file.h"
#include "core/error.h"

#ifdef FSOT_HAVE_OIIO
#include <OpenImageIO/filesystem.h>
#include <OpenImageIO/imageio.h>
#endif

namespace fsot {
namespace {

std::vector<unsigned char> to_bytes(const std::vector<float>& grey) {
    std::vector<unsigned char> bytes(grey.size());
    for (std::size_t i = 0; i < grey.size(); ++i)
        bytes[i] = static_cast<unsigned char>(std::lround(255 * std::clamp(grey[i], 0.0f, 1.0f)));
    return bytes;
}

}  // namespace

bool png_output_available() {
#ifdef FSOT_HAVE_OIIO
    return true;
#else
    return false;
#endif
}

void write_grey_png(const std::string& path, int width, int height, const std::vector<float>& grey) {
    if (width < 1 || height < 1 || grey.size() != static_cast<std::size_t>(width) * height)
        throw Error("'" + path + "': image size does not match its pixel count");
#ifdef FSOT_HAVE_OIIO
    // Encode into memory, then write through write_file_atomically like every other output.
    std::vector<unsigned char> encoded;
    OIIO::Filesystem::IOVecOutput proxy(encoded);
    auto out = OIIO::ImageOutput::create("spectrum.png", &proxy);
    if (!out) throw Error("'" + path + "': OpenImageIO has no PNG writer");
    const OIIO::ImageSpec spec(width, height, 1, OIIO::TypeDesc::UINT8);
    const std::vector<unsigned char> pixels = to_bytes(grey);
    if (!out->open("spectrum.png", spec) || !out->write_image(OIIO::TypeDesc::UINT8, pixels.data()) ||
        !out->close())
        throw Error("'" + path + "': PNG encoding failed: " + out->geterror());
    write_file_atomically(
        path,
        [&](std::ostream& s) {
            s.write(reinterpret_cast<const char*>(encoded.data()), static_cast<std::streamsize>(encoded.size()));
        },
        true);
#else
    (void)to_bytes;
    throw Error("'" + path + "': this build writes no PNG files (OpenImageIO was not found); "
                "use the raw .f32 spectrum instead");
#endif
}

}  // namespace fsot
