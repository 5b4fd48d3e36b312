#include "core/analysis/spectrum_image.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstring>

#include "core/atomic_file.h"
#include "core/error.h"
#include "core/image.h"

namespace fsot {
namespace {

double grey_level(double p, const ToneMapOptions& o) {
    if (o.mode == ToneMap::Sqrt)
        return std::clamp(std::sqrt(std::max(p, 0.0) / o.sqrt_max), 0.0, 1.0);
    if (!(p > 0)) return 0.0;
    const double lo = std::log10(o.log_min), hi = std::log10(o.log_max);
    return std::clamp((std::log10(p) - lo) / (hi - lo), 0.0, 1.0);
}

void check_options(const ToneMapOptions& o) {
    if (!(o.log_min > 0 && o.log_max > o.log_min))
        throw Error("tone map: needs 0 < log_min < log_max");
    if (!(o.sqrt_max > 0)) throw Error("tone map: sqrt_max must be > 0");
}

}  // namespace

ToneMap tone_map_from_string(const std::string& name) {
    if (name == "log") return ToneMap::Log;
    if (name == "sqrt") return ToneMap::Sqrt;
    throw Error("unknown tone map '" + name + "' (known: log, sqrt)");
}

const char* to_string(ToneMap mode) { return mode == ToneMap::Log ? "log" : "sqrt"; }

std::vector<float> tone_map(const PowerSpectrum& spectrum, const ToneMapOptions& options) {
    check_options(options);
    const int r = spectrum.radius, w = spectrum.width();
    std::vector<float> grey(static_cast<std::size_t>(w) * w);
    for (int row = 0; row < w; ++row)
        for (int col = 0; col < w; ++col)
            grey[row * w + col] =
                static_cast<float>(grey_level(spectrum.at(col - r, r - row), options));
    return grey;
}

void write_spectrum_image(const std::string& path, const PowerSpectrum& spectrum,
                          const ToneMapOptions& options) {
    const std::vector<float> grey = tone_map(spectrum, options);
    std::vector<unsigned char> bytes(grey.size());
    for (std::size_t i = 0; i < grey.size(); ++i)
        bytes[i] = static_cast<unsigned char>(std::lround(255 * grey[i]));
    write_image_8bit(path, spectrum.width(), spectrum.width(), 1, bytes);
}

bool png_supported() {
#ifdef FSOT_HAVE_OIIO
    return true;
#else
    return false;
#endif
}

void write_spectrum_floats(const std::string& path, const PowerSpectrum& spectrum) {
    write_file_atomically(
        path,
        [&](std::ostream& out) {
            for (double p : spectrum.power) {
                const float v = static_cast<float>(p);
                std::uint32_t bits;
                std::memcpy(&bits, &v, sizeof bits);
                const unsigned char bytes[4] = {
                    static_cast<unsigned char>(bits), static_cast<unsigned char>(bits >> 8),
                    static_cast<unsigned char>(bits >> 16), static_cast<unsigned char>(bits >> 24)};
                out.write(reinterpret_cast<const char*>(bytes), 4);
            }
        },
        true);
}

}  // namespace fsot
