#pragma once
// What one FSOT projection draws and computes (paper section 5, appendix B), written once for
// the CPU and CUDA backends. Random numbers come from the projection's own Philox stream, in
// this order: class, threshold z, pixel instance, direction, toroidal shift.
#include <cmath>
#include <cstddef>
#include <cstdint>

#include "core/dimension.h"
#include "core/host_device.h"
#include "core/normal_vector.h"
#include "core/numbers.h"
#include "core/optimizer/threshold_growth.h"
#include "core/optimizer/uniform_projection.h"
#include "core/philox.h"

namespace fsot {

struct ProjectionChoice {
    int class_index = -1;         // -1: no class drawn (all weights zero)
    double z = 0;                 // subclass threshold
    std::uint32_t instance = 0;   // pixel of a pixel-kernel class
    double theta[kMaxDimension];  // unit direction
    double shift[kMaxDimension];  // toroidal shift (zero when bounded)
};

// A direction: a coordinate axis with probability axis_probability; otherwise in 2D a
// stratified angle over the half circle (theta and -theta are the same slice), projection k of K
// in stratum k; in higher dimension a normalised Gaussian vector.
FSOT_HOST_DEVICE inline void sample_direction(Philox& rng, int dim, double axis_probability, int k,
                                              int K, double* theta) {
    double pick = rng.uniform(), u = rng.uniform();
    for (int j = 0; j < dim; ++j) theta[j] = 0;
    if (dim == 1) {
        theta[0] = 1;
        return;
    }
    if (pick < axis_probability) {
        int axis = static_cast<int>(u * dim);
        theta[axis < dim ? axis : dim - 1] = 1;
        return;
    }
    if (dim == 2) {
        double angle = (k + u) / K * kPi;
        theta[0] = cos(angle);
        theta[1] = sin(angle);
        return;
    }
    double norm2 = 0;
    normal_vector(rng, dim, theta);
    for (int j = 0; j < dim; ++j) norm2 += theta[j] * theta[j];
    double inv = 1 / sqrt(norm2);
    for (int j = 0; j < dim; ++j) theta[j] *= inv;
}

// Draws class (probability kappa_t / sum kappa via the cumulative weights), threshold (in the
// top `threshold_share` of its range: threshold_growth.h), instance, direction and shift for
// projection k of K.
FSOT_HOST_DEVICE inline ProjectionChoice choose_projection(Philox& rng, const double* class_cdf,
                                                           int classes,
                                                           const std::uint32_t* instances, int dim,
                                                           bool toroidal, double axis_probability,
                                                           int k, int K, double threshold_share) {
    ProjectionChoice c;
    double u = rng.uniform() * class_cdf[classes - 1];
    int t = 0;
    while (t < classes - 1 && !(u < class_cdf[t])) ++t;
    c.class_index = t;
    c.z = grown_threshold(rng.uniform(), threshold_share);
    c.instance = static_cast<std::uint32_t>(rng.uniform() * instances[t]);
    if (c.instance >= instances[t]) c.instance = instances[t] - 1;
    sample_direction(rng, dim, axis_probability, k, K, c.theta);
    for (int j = 0; j < dim; ++j) c.shift[j] = toroidal ? rng.uniform() : 0.0;
    return c;
}

// theta . x, with x shifted and wrapped on the torus when shift is non-zero.
FSOT_HOST_DEVICE inline double project(const double* x, const double* theta, const double* shift,
                                       int dim, bool toroidal) {
    double p = 0;
    for (int j = 0; j < dim; ++j) {
        double v = x[j];
        if (toroidal) {
            v -= shift[j];
            if (v < 0) v += 1;
        }
        p += theta[j] * v;
    }
    return p;
}

// Bin j (0-based) of m equal-mass bins of the projected uniform cube, from its edges: the mean
// b_j = m (M(e_hi) - M(e_lo)) (eq. 15's integral) and the offset correction of eq. 16,
// gamma_j = (L / m) / (e_hi - e_lo), bounded by max_gamma.
struct TargetBin {
    double mean;
    double gamma;
};

FSOT_HOST_DEVICE inline TargetBin uniform_bin(const ProjectedUniformCube& cube, double e_lo,
                                              double e_hi, double moment_lo, double moment_hi,
                                              int m, double max_gamma) {
    TargetBin b;
    double len = e_hi - e_lo;
    b.mean = m * (moment_hi - moment_lo);
    // rounding in the moment difference can put a tiny bin's mean just outside it
    if (!(b.mean >= e_lo)) b.mean = e_lo;
    if (!(b.mean <= e_hi)) b.mean = e_hi;
    double avg = cube.length / m;
    b.gamma = len > avg / max_gamma ? avg / len : max_gamma;
    return b;
}

// How the m bins of the projected unit square (d = 2, a trapezoid) split: `lower_end` bins
// wholly on each ramp (the upper ramp's bins mirror the lower's about offset + L/2, centre2 =
// 2 offset + L), then [first, last): the flat part, whose two edge bins may straddle a ramp and
// use the general formula, and whose inner bins have equal lengths `width` and means at their
// midpoints base + (j + 1/2) width, all with the same gamma.
struct TrapezoidBins {
    int lower_end, first, last;
    double width, gamma, base, centre2;
};

FSOT_HOST_DEVICE inline TrapezoidBins trapezoid_bins(const ProjectedUniformCube& cube, int m,
                                                     double max_gamma) {
    const double lo = cube.a[0], hi = cube.a[1];
    const int ramp = static_cast<int>(lo / (2 * hi) * m);
    const int half = m / 2;
    TrapezoidBins t;
    t.lower_end = ramp < half ? ramp : half;
    t.first = t.lower_end;
    t.last = m - t.lower_end;
    t.width = hi / m;
    t.gamma = cube.length / hi < max_gamma ? cube.length / hi : max_gamma;
    t.base = cube.offset + 0.5 * lo;
    t.centre2 = 2 * cube.offset + cube.length;
    return t;
}

// Bin j from the quantiles and moments at j/m and (j+1)/m (any dimension).
FSOT_HOST_DEVICE inline TargetBin general_uniform_bin(const ProjectedUniformCube& cube, int m,
                                                      int j, double max_gamma) {
    double e_lo, m_lo, e_hi, m_hi;
    cube.quantile_and_moment(double(j) / m, e_lo, m_lo);
    cube.quantile_and_moment(double(j + 1) / m, e_hi, m_hi);
    return uniform_bin(cube, e_lo, e_hi, m_lo, m_hi, m, max_gamma);
}

// All m bins of the projected uniform cube. In 2D the trapezoid's flat middle has bins of equal
// length whose means are their midpoints, and the upper ramp mirrors the lower one, so only
// the lower ramp's bins need the closed forms (walked in order, each edge computed once): the
// optimizer's hot loop stays a few ns per bin. uniform_bin_at.h gives any one bin alone.
FSOT_HOST_DEVICE inline void uniform_bins(const ProjectedUniformCube& cube, int m, double max_gamma,
                                          TargetBin* bins) {
    if (cube.d != 2) {
        for (int j = 0; j < m; ++j) bins[j] = general_uniform_bin(cube, m, j, max_gamma);
        return;
    }
    const TrapezoidBins t = trapezoid_bins(cube, m, max_gamma);
    double e_lo, m_lo, e_hi, m_hi;
    cube.quantile_and_moment(0.0, e_lo, m_lo);
    for (int j = 0; j < t.lower_end; ++j) {
        cube.quantile_and_moment(double(j + 1) / m, e_hi, m_hi);
        bins[j] = uniform_bin(cube, e_lo, e_hi, m_lo, m_hi, m, max_gamma);
        bins[m - 1 - j] = {t.centre2 - bins[j].mean, bins[j].gamma};
        e_lo = e_hi;
        m_lo = m_hi;
    }
    if (t.first >= t.last) return;
    bins[t.first] = general_uniform_bin(cube, m, t.first, max_gamma);
    if (t.last - 1 > t.first)
        bins[t.last - 1] = general_uniform_bin(cube, m, t.last - 1, max_gamma);
    for (int j = t.first + 1; j < t.last - 1; ++j)
        bins[j] = {t.base + (j + 0.5) * t.width, t.gamma};
}

// Eq. 15's scale of a projection's offsets (docs/algorithm.md, "Offset scaling"): the kept
// fraction m / n (kept_fraction) or 1 (unit), times the class's offset factor (1 for index
// classes; ClassMembers::offset_factor).
FSOT_HOST_DEVICE inline double projection_offset_scale(bool unit, std::size_t m, std::size_t n,
                                                       double factor) {
    return (unit ? 1.0 : double(m) / double(n)) * factor;
}

// The offset of the point of rank j along theta: gamma_j (b_j - p_(j)) times the scale
// (projection_offset_scale).
FSOT_HOST_DEVICE inline double rank_offset(const TargetBin& bin, double p, double scale) {
    return bin.gamma * (bin.mean - p) * scale;
}

// The weight of that offset, gamma_j times the scale: the bounded step rule (point_step.h)
// divides a point's summed offsets by its summed weights.
FSOT_HOST_DEVICE inline double rank_weight(const TargetBin& bin, double scale) {
    return bin.gamma * scale;
}

}  // namespace fsot
