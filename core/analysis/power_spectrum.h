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

inline constexpr int kMaxSpectrumRadius = 4096;

struct SpectrumOptions {
    int radius = 0;         // 0: default_spectrum_radius(m); at most kMaxSpectrumRadius
    bool remove_dc = true;  // set P(0) = 0
};

// 4 sqrt(m) rounded, at least 16 and at most 512 (the cost grows as m R^2: beyond 512 a CPU
// spectrum takes seconds to minutes; ask for a radius explicitly then).
int default_spectrum_radius(std::size_t m);

// The radius a spectrum of m points of dimension dim is computed at: options.radius, or
// default_spectrum_radius(m) for 0. Throws an Error for fewer than 2 coordinates, no points, or
// a radius outside 0..kMaxSpectrumRadius. Both backends (power_spectrum below, the CUDA
// backend's spectra) check their input here, so they accept the same.
int spectrum_radius(int dim, std::size_t m, const SpectrumOptions& options);

PowerSpectrum power_spectrum(const PointSet& points, const SpectrumOptions& options = {});
// Mean of several realisations (Bartlett's method); all must share radius and point count.
PowerSpectrum average_spectra(const std::vector<PowerSpectrum>& spectra);

// Radial average in rings of width 1 in |k|; frequency in units of sqrt(m) (UTK's convention:
// 1.0 is the frequency of a regular grid of m points; PSA's axis is twice this).
// Ring r = 1..R holds the grid frequencies with round(|k|) = r (all of them lie inside the
// grid); the DC ring is left out. A ring whose mean is 0 has anisotropy NaN.
struct RadialAverage {
    std::vector<double> frequency;      // ring centre / sqrt(m)
    std::vector<double> power;          // mean P over the ring
    std::vector<double> anisotropy_db;  // 10 log10(variance / mean^2) over the ring (PSA)
};

RadialAverage radial_average(const PowerSpectrum& spectrum);

// Mean radial power over 0 < |k| < 0.5 sqrt(m): one number for "how blue" (lower is bluer).
// Averaged over rings, not grid points: the grid frequencies with 0 < |k| < 0.5 sqrt(m) are
// grouped into rings round(|k|) = r, each ring gives its mean, and the ring means are averaged
// with equal weight (as reading a radial-average plot does). White noise gives 1, jittered
// sampling about 0.2, good blue noise below 0.01. Throws an Error when the grid has no such
// frequency (m < 5) or the radius does not reach 0.5 sqrt(m).
double low_frequency_power(const PowerSpectrum& spectrum);

}  // namespace fsot
