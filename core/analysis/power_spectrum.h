#pragma once
#include <cstddef>
#include <vector>

#include "core/point_set.h"

namespace fsot {

// Periodogram P(k) = |sum_j exp(-2 pi i k . x_j)|^2 / m of a 2D point set on the integer grid
// |k_x|, |k_y| <= radius (first two coordinates). Row-major, (2R+1)^2 values, entry
// (ky + R) * (2R + 1) + (kx + R); DC at the centre.
struct PowerSpectrum {
    int radius = 0;
    std::size_t points = 0;  // m
    std::vector<double> power;

    int width() const { return 2 * radius + 1; }
    double at(int kx, int ky) const { return power[(ky + radius) * width() + (kx + radius)]; }
};

struct SpectrumOptions {
    int radius = 0;          // 0: chosen from m (4 sqrt(m), at least 16)
    bool remove_dc = true;   // set P(0) = 0
};

PowerSpectrum power_spectrum(const PointSet& points, const SpectrumOptions& options = {});
// Mean of several realisations (Bartlett's method).
PowerSpectrum average_spectra(const std::vector<PowerSpectrum>& spectra);

// Radial average in rings of width 1 in |k|; frequency in units of sqrt(m) (UTK's convention:
// 1.0 is the frequency of a regular grid of m points; PSA's axis is twice this).
struct RadialAverage {
    std::vector<double> frequency;      // ring centre / sqrt(m)
    std::vector<double> power;          // mean P over the ring
    std::vector<double> anisotropy_db;  // 10 log10(variance / mean^2) over the ring (PSA)
};

RadialAverage radial_average(const PowerSpectrum& spectrum);

// Mean radial power over 0 < |k| < 0.5 sqrt(m): one number for "how blue" (lower is bluer).
double low_frequency_power(const PowerSpectrum& spectrum);

}  // namespace fsot
