#pragma once
#include <cstdint>
#include <string>
#include <vector>

#include "core/analysis/power_spectrum.h"

namespace fsot::studio {

// The periodogram as an RGBA8 image, (2R+1) pixels square, DC at the centre, k_y upwards
// (row 0 = +R). Grey level from log10 P over [-2, 1] (white noise, P = 1, shows mid grey),
// the convention of the papers' spectrum figures. Display only: the values come from
// core/analysis.
std::vector<std::uint8_t> spectrum_rgba(const PowerSpectrum& spectrum);

// Radial average as CSV: frequency (units of sqrt(m)), mean power, anisotropy in dB.
void write_radial_csv(const std::string& path, const RadialAverage& radial);

}  // namespace fsot::studio
