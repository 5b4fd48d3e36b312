#pragma once
// Subclass growth, written once for the CPU and CUDA backends: over the first `growth` fraction
// of a scene's iterations a projection's threshold z is drawn from the top `share` of [0, 1)
// only, the share growing geometrically from kGrowthStart to 1 (every octave of it as many
// iterations). The subclasses so open from the smallest (a ramp's first points, a staircase's
// top level) to all of them: a continuation that lets a progressive order's first points settle
// among themselves before later ones join, instead of all prefixes pulling at once from white
// noise. On the ramps it lowers the objective the optimizer reaches (eq. 4 at 1.08e-6 instead of
// 1.2e-6 to 1.29e-6 on `progressive`) and its smallest prefixes' low-frequency power
// (docs/algorithm.md "Application presets").
#include <cmath>
#include <cstdint>

#include "core/host_device.h"

namespace fsot {

inline constexpr double kGrowthStart = 1.0 / 16;  // share of the threshold range at iteration 0

// The share of [0, 1) that thresholds are drawn from at 0-based iteration `iteration` of
// `iterations`: kGrowthStart^(1 - t / (growth iterations)) during the growth, then 1 (also when
// the studio runs past `iterations`).
FSOT_HOST_DEVICE inline double threshold_share(std::uint64_t iteration, int iterations,
                                               double growth) {
    if (!(growth > 0) || iterations <= 0) return 1;
    const double t = static_cast<double>(iteration) / (growth * iterations);
    return t < 1 ? pow(kGrowthStart, 1 - t) : 1.0;
}

// The threshold of a uniform draw u in [0, 1) in the top `share` of the range; u itself at share 1.
FSOT_HOST_DEVICE inline double grown_threshold(double u, double share) {
    return share < 1 ? 1 - share * (1 - u) : u;
}

}  // namespace fsot
