#include "core/analysis/face_rows.h"

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include "core/error.h"
#include "core/numbers.h"

namespace fsot {

double face_rows(const PointSet& points) {
    const std::size_t m = points.size();
    const int dim = points.dim;
    if (m < 16) throw Error("face rows: " + std::to_string(m) + " points, at least 16 needed");
    const double h = std::pow(static_cast<double>(m), -1.0 / dim);
    const double start = kFaceRowsBandStart, length = kFaceRowsBandEnd - kFaceRowsBandStart;
    // The band's points: their distance to the nearest face in spacings, and their taper weight.
    std::vector<double> distance, weight;
    double weight2 = 0;
    for (std::size_t i = 0; i < m; ++i) {
        double d = 1;
        for (int j = 0; j < dim; ++j) {
            const double x = points.coords[i * dim + j];
            d = std::min({d, x, 1 - x});
        }
        const double u = (d / h - start) / length;  // 0 to 1 across the band
        if (!(u > 0 && u < 1)) continue;
        const double s = std::sin(kPi * u), w = s * s;  // Hann taper
        distance.push_back(d / h);
        weight.push_back(w);
        weight2 += w * w;
    }
    if (!(weight2 > 0)) return 0;
    // Row periods 0.7 to 1.4 spacings, sampled 8 times finer than the band's own resolution
    // (1 / length), so the largest value is not missed between two samples.
    const double lowest = 1 / 1.4, highest = 1 / 0.7;
    const int samples = static_cast<int>(std::ceil((highest - lowest) * length * 8)) + 1;
    double peak = 0;
    for (int s = 0; s < samples; ++s) {
        const double q = lowest + (highest - lowest) * s / (samples - 1);
        double re = 0, im = 0;
        for (std::size_t i = 0; i < distance.size(); ++i) {
            const double phase = 2 * kPi * q * distance[i];
            re += weight[i] * std::cos(phase);
            im += weight[i] * std::sin(phase);
        }
        peak = std::max(peak, (re * re + im * im) / weight2);
    }
    return peak;
}

}  // namespace fsot
