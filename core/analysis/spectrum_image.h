#pragma once
#include <string>
#include <vector>

#include "core/analysis/power_spectrum.h"

namespace fsot {

// How power maps to grey levels in [0, 1]. Fixed ranges (not per-image normalisation), so that
// images of different sets compare: white noise (P = 1) is the same grey in every image.
//   Log:  (log10 P - log10 log_min) / (log10 log_max - log10 log_min), clamped
//         (defaults 0.01 .. 10: white noise at 2/3, the removed DC black)
//   Sqrt: sqrt(P / sqrt_max), clamped (default 4: white noise at 1/2)
enum class ToneMap { Log, Sqrt };

struct ToneMapOptions {
    ToneMap mode = ToneMap::Log;
    double log_min = 0.01, log_max = 10;
    double sqrt_max = 4;
};

ToneMap tone_map_from_string(const std::string& name);  // "log" or "sqrt"; throws otherwise
const char* to_string(ToneMap mode);

// Grey levels of the (2R+1)^2 spectrum, row-major from the top row (ky = +R) down, columns from
// kx = -R: DC at the centre, ky upwards as y is in point plots.
std::vector<float> tone_map(const PowerSpectrum& spectrum, const ToneMapOptions& options = {});

// The tone-mapped spectrum as an 8-bit grey image: PNG (OpenImageIO builds only) or PGM, by the
// file's extension; written atomically. Throws an Error naming the file otherwise.
void write_spectrum_image(const std::string& path, const PowerSpectrum& spectrum,
                          const ToneMapOptions& options = {});
// True when this build writes PNG (it has OpenImageIO); PGM is always available.
bool png_supported();

// The spectrum as raw little-endian float32 values in PowerSpectrum's order (row ky + R from
// ky = -R, column kx + R), (2R+1)^2 of them, no header. Written atomically.
void write_spectrum_floats(const std::string& path, const PowerSpectrum& spectrum);

}  // namespace fsot
