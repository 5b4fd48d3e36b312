#pragma once
// Bin j alone of uniform_bins() (projection.h), for backends that compute bins in parallel (one
// GPU thread per rank). It follows uniform_bins() path for path, so each bin is bit-identical
// to the one uniform_bins() writes: d = 2 uses the trapezoid's ramp bins, their mirror images
// and the closed-form flat part; other dimensions the general quantile-and-moment pair.
// tests/test_uniform_bin_at.cpp checks the identity.
#include "core/host_device.h"
#include "core/optimizer/projection.h"
#include "core/optimizer/uniform_projection.h"

namespace fsot {

FSOT_HOST_DEVICE inline TargetBin uniform_bin_at(const ProjectedUniformCube& cube, int m, int j,
                                                 double max_gamma) {
    if (cube.d != 2) return general_uniform_bin(cube, m, j, max_gamma);
    const TrapezoidBins t = trapezoid_bins(cube, m, max_gamma);
    if (j < t.lower_end) return general_uniform_bin(cube, m, j, max_gamma);
    if (j >= m - t.lower_end) {
        TargetBin b = general_uniform_bin(cube, m, m - 1 - j, max_gamma);
        return {t.centre2 - b.mean, b.gamma};
    }
    if (j == t.first || j == t.last - 1) return general_uniform_bin(cube, m, j, max_gamma);
    return {t.base + (j + 0.5) * t.width, t.gamma};
}

}  // namespace fsot
