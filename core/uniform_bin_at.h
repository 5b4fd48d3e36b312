#pragma once
// Bin j alone of uniform_bins() (projection.h), for backends that compute bins in parallel (one
// GPU thread per rank). It follows uniform_bins() path for path, so each bin is bit-identical
// to the one uniform_bins() writes: d = 2 uses the trapezoid's ramp bins, their mirror images
// and the closed-form flat part; other dimensions the general quantile-and-moment pair.
// tests/test_uniform_bin_at.cpp checks the identity.
#include "host_device.h"
#include "projection.h"
#include "uniform_projection.h"

namespace fsot {

FSOT_HOST_DEVICE inline TargetBin uniform_bin_at(const ProjectedUniformCube& cube, int m, int j,
                                                 double max_gamma) {
    auto general = [&](int b) {
        double e_lo, m_lo, e_hi, m_hi;
        cube.quantile_and_moment(double(b) / m, e_lo, m_lo);
        cube.quantile_and_moment(double(b + 1) / m, e_hi, m_hi);
        return uniform_bin(cube, e_lo, e_hi, m_lo, m_hi, m, max_gamma);
    };
    if (cube.d != 2) return general(j);
    const double lo = cube.a[0], hi = cube.a[1];
    const int ramp = static_cast<int>(lo / (2 * hi) * m);
    const int half = m / 2;
    const int lower_end = ramp < half ? ramp : half;
    auto ramp_bin = [&](int b) {  // uniform_bins' sequential loop, e_lo from 0.0 for b = 0
        double e_lo, m_lo, e_hi, m_hi;
        cube.quantile_and_moment(b == 0 ? 0.0 : double(b) / m, e_lo, m_lo);
        cube.quantile_and_moment(double(b + 1) / m, e_hi, m_hi);
        return uniform_bin(cube, e_lo, e_hi, m_lo, m_hi, m, max_gamma);
    };
    if (j < lower_end) return ramp_bin(j);
    if (j >= m - lower_end) {
        const double centre2 = 2 * cube.offset + cube.length;
        TargetBin b = ramp_bin(m - 1 - j);
        return {centre2 - b.mean, b.gamma};
    }
    const int first = lower_end, last = m - lower_end;
    if (j == first || j == last - 1) return general(j);
    const double width = hi / m, gamma = cube.length / hi < max_gamma ? cube.length / hi : max_gamma;
    const double base = cube.offset + 0.5 * lo;
    return {base + (j + 0.5) * width, gamma};
}

}  // namespace fsot
