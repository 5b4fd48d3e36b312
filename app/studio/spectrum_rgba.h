#pragma once
#include <cstdint>
#include <string>
#include <vector>

#include "core/analysis/power_spectrum.h"

namespace fsot::studio {

// The periodogram as an RGBA8 image, (2R+1) pixels square, DC at the centre, k_y upwards
// (row 0 = +R), grey levels from core/analysis's tone mapping (log scale by default), so
// that the studio shows and exports the same image as `fsot analyze`.
std::vector<std::uint8_t> spectrum_rgba(const PowerSpectrum& spectrum);

}  // namespace fsot::studio
