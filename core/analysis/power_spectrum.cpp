#include "core/analysis/power_spectrum.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "core/analysis/matrix_product.h"
#include "core/error.h"
#include "core/numbers.h"

namespace fsot {
namespace {

constexpr double kTwoPi = 2 * kPi;
// Points per phasor-table chunk: bounds memory (2 tables of chunk x 2(R+1) doubles) while
// keeping each matrix product deep enough to run at full speed.
constexpr std::size_t kChunk = 1024;

// Row j of the table: cos(2 pi k v_j) for k = 0..R, then sin(2 pi k v_j) for k = 0..R, with
// v_j coordinate `axis` of point `first + j`. The angle-addition recurrence costs two
// multiplications per entry instead of a cos and a sin; its rounding error grows only linearly
// in k (below 1e-13 at k = 4096).
void fill_phasor_table(const PointSet& points, int axis, std::size_t first, std::size_t count,
                       int radius, std::vector<double>& table) {
    const std::size_t w = radius + 1, stride = 2 * w;
    table.assign(count * stride, 0.0);
    for (std::size_t j = 0; j < count; ++j) {
        const double angle = kTwoPi * points.at(first + j, axis);
        const double c1 = std::cos(angle), s1 = std::sin(angle);
        double* cos_row = table.data() + j * stride;
        double* sin_row = cos_row + w;
        double c = 1, s = 0;
        for (std::size_t k = 0; k < w; ++k) {
            cos_row[k] = c;
            sin_row[k] = s;
            const double next_c = c * c1 - s * s1;
            s = s * c1 + c * s1;
            c = next_c;
        }
    }
}

// Sums over the points of products of y and x phasors, for ky, kx = 0..R:
// [CC CS; SC SS] with CC[ky][kx] = sum cos(2 pi ky y) cos(2 pi kx x), CS = sum cos(y) sin(x), ...
std::vector<double> phasor_products(const PointSet& points, int radius) {
    const std::size_t stride = 2 * (radius + 1);
    std::vector<double> sums(stride * stride, 0.0), xs, ys;
    for (std::size_t first = 0; first < points.size(); first += kChunk) {
        const std::size_t count = std::min(kChunk, points.size() - first);
        fill_phasor_table(points, 0, first, count, radius, xs);
        fill_phasor_table(points, 1, first, count, radius, ys);
        product_accumulate(ys.data(), xs.data(), sums.data(), count, stride, stride);
    }
    return sums;
}

}  // namespace

int default_spectrum_radius(std::size_t m) {
    const int r = static_cast<int>(std::lround(4 * std::sqrt(static_cast<double>(m))));
    return std::clamp(r, 16, 512);
}

int spectrum_radius(int dim, std::size_t m, const SpectrumOptions& options) {
    if (dim < 2) throw Error("power spectrum: points need at least 2 coordinates");
    if (m == 0) throw Error("power spectrum: no points");
    if (options.radius < 0 || options.radius > kMaxSpectrumRadius)
        throw Error("power spectrum: radius " + std::to_string(options.radius) +
                    " is outside 0 (automatic) to " + std::to_string(kMaxSpectrumRadius));
    return options.radius > 0 ? options.radius : default_spectrum_radius(m);
}

PowerSpectrum power_spectrum(const PointSet& points, const SpectrumOptions& options) {
    const int radius = spectrum_radius(points.dim, points.size(), options);

    // exp(-2 pi i (kx x + ky y)) = (cx - i sx)(cy - i sy), so with kx, ky >= 0
    //   |S(kx, ky)|^2  = (CC - SS)^2 + (CS + SC)^2,   |S(-kx, ky)|^2 = (CC + SS)^2 + (SC - CS)^2,
    // and P(-k) = P(k) fills the lower half: one real product of the phasor tables gives it all.
    const std::vector<double> sums = phasor_products(points, radius);
    const std::size_t w = radius + 1, stride = 2 * w;
    PowerSpectrum out;
    out.radius = radius;
    out.points = points.size();
    out.power.assign(static_cast<std::size_t>(out.width()) * out.width(), 0.0);
    const double inv_m = 1.0 / static_cast<double>(points.size());
    auto set = [&](int kx, int ky, double p) {
        out.power[(ky + radius) * out.width() + (kx + radius)] = p;
        out.power[(-ky + radius) * out.width() + (-kx + radius)] = p;
    };
    for (std::size_t ky = 0; ky < w; ++ky) {
        for (std::size_t kx = 0; kx < w; ++kx) {
            const double cc = sums[ky * stride + kx], cs = sums[ky * stride + w + kx];
            const double sc = sums[(w + ky) * stride + kx], ss = sums[(w + ky) * stride + w + kx];
            const int ix = static_cast<int>(kx), iy = static_cast<int>(ky);
            set(ix, iy, ((cc - ss) * (cc - ss) + (cs + sc) * (cs + sc)) * inv_m);
            set(-ix, iy, ((cc + ss) * (cc + ss) + (sc - cs) * (sc - cs)) * inv_m);
        }
    }
    if (options.remove_dc) set(0, 0, 0.0);
    return out;
}

PowerSpectrum average_spectra(const std::vector<PowerSpectrum>& spectra) {
    if (spectra.empty()) throw Error("average_spectra: no spectra to average");
    PowerSpectrum mean = spectra.front();
    for (std::size_t s = 1; s < spectra.size(); ++s) {
        if (spectra[s].radius != mean.radius || spectra[s].points != mean.points)
            throw Error("average_spectra: realisation " + std::to_string(s) +
                        " has a different radius or point count than the first");
        for (std::size_t k = 0; k < mean.power.size(); ++k) mean.power[k] += spectra[s].power[k];
    }
    for (double& p : mean.power) p /= static_cast<double>(spectra.size());
    return mean;
}

RadialAverage radial_average(const PowerSpectrum& spectrum) {
    const int radius = spectrum.radius;
    std::vector<double> sum(radius + 1, 0.0), sum_sq(radius + 1, 0.0);
    std::vector<std::size_t> count(radius + 1, 0);
    for (int ky = -radius; ky <= radius; ++ky) {
        for (int kx = -radius; kx <= radius; ++kx) {
            const long ring = std::lround(std::hypot(kx, ky));
            if (ring < 1 || ring > radius) continue;
            const double p = spectrum.at(kx, ky);
            sum[ring] += p;
            sum_sq[ring] += p * p;
            ++count[ring];
        }
    }
    RadialAverage out;
    const double unit = std::sqrt(static_cast<double>(spectrum.points));
    for (int r = 1; r <= radius; ++r) {
        const double n = static_cast<double>(count[r]);
        const double mean = sum[r] / n;
        // Unbiased ring variance (Ulichney's anisotropy): 0 dB for one periodogram of white
        // noise, -10 log10(N) dB for the mean of N realisations.
        const double variance = std::max(0.0, (sum_sq[r] - n * mean * mean) / (n - 1));
        out.frequency.push_back(r / unit);
        out.power.push_back(mean);
        out.anisotropy_db.push_back(mean > 0 ? 10 * std::log10(variance / (mean * mean))
                                             : std::numeric_limits<double>::quiet_NaN());
    }
    return out;
}

double low_frequency_power(const PowerSpectrum& spectrum) {
    const double limit = 0.5 * std::sqrt(static_cast<double>(spectrum.points));
    const int radius = spectrum.radius;
    if (limit > radius + 0.5)
        throw Error("low-frequency power: the spectrum's radius " + std::to_string(radius) +
                    " does not reach 0.5 sqrt(m) = " + std::to_string(limit));
    std::vector<double> sum(radius + 1, 0.0);
    std::vector<std::size_t> count(radius + 1, 0);
    for (int ky = -radius; ky <= radius; ++ky) {
        for (int kx = -radius; kx <= radius; ++kx) {
            const double k = std::hypot(kx, ky);
            if (k == 0 || k >= limit) continue;
            const long ring = std::lround(k);
            sum[ring] += spectrum.at(kx, ky);
            ++count[ring];
        }
    }
    double total = 0;
    int rings = 0;
    for (int r = 1; r <= radius; ++r) {
        if (count[r] == 0) continue;
        total += sum[r] / static_cast<double>(count[r]);
        ++rings;
    }
    if (rings == 0)
        throw Error("low-frequency power: no grid frequency with 0 < |k| < 0.5 sqrt(m) (m = " +
                    std::to_string(spectrum.points) + ")");
    return total / rings;
}

}  // namespace fsot
