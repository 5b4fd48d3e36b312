#include "core/analysis/spectral_peak.h"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <string>

#include "core/error.h"

namespace fsot {

double spectral_peak(const PowerSpectrum& spectrum) {
    const double lowest = 0.5 * std::sqrt(static_cast<double>(spectrum.points));
    const int radius = spectrum.radius;
    if (spectrum.points < 5 || lowest > radius)
        throw Error("spectral peak: no ring of " + std::to_string(radius) +
                    " reaches 0.5 sqrt(m) = " + std::to_string(lowest) +
                    " (m = " + std::to_string(spectrum.points) + ")");
    const RadialAverage rings = radial_average(spectrum);  // rings r = 1..R at index r - 1
    double peak = 0;
    for (int ky = -radius; ky <= radius; ++ky) {
        for (int kx = -radius; kx <= radius; ++kx) {
            const double k = std::hypot(kx, ky);
            const long ring = std::lround(k);
            if (k < lowest || ring > radius || std::abs(kx) <= 1 || std::abs(ky) <= 1) continue;
            const double mean = rings.power[ring - 1];
            if (mean > 0) peak = std::max(peak, spectrum.at(kx, ky) / mean);
        }
    }
    return peak;
}

}  // namespace fsot
