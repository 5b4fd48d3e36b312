#include "core/analysis/projected_target.h"

#include <algorithm>
#include <cmath>

#include "core/error.h"
#include "core/philox.h"

namespace fsot {
namespace {

// Integral of F^-1 from 0 to u for S = a U1 + b U2 with 0 <= a <= b, b > 0 (a trapezoid
// density): F^-1(u) = sqrt(2abu) below a/(2b), a/2 + bu in the middle, and the mirror image
// (a + b) - F^-1(1 - u) above 1 - a/(2b).
double trapezoid_quantile_integral(double a, double b, double u) {
    const double knee = a / (2 * b);
    auto rising = [&](double v) { return (2.0 / 3.0) * std::sqrt(2 * a * b) * v * std::sqrt(v); };
    if (u <= knee) return rising(u);
    if (u <= 1 - knee) return rising(knee) + 0.5 * a * (u - knee) + 0.5 * b * (u * u - knee * knee);
    return 0.5 * (a + b) - (a + b) * (1 - u) + rising(1 - u);
}

// F(s) for S = a U1 + b U2 with 0 <= a <= b, b > 0: a ramp up to a, linear to b, a ramp down.
double trapezoid_cdf(double a, double b, double s) {
    if (s <= 0) return 0;
    if (s >= a + b) return 1;
    if (s <= a) return s * s / (2 * a * b);
    if (s <= b) return (s - 0.5 * a) / b;
    return 1 - (a + b - s) * (a + b - s) / (2 * a * b);
}

// |theta| components sorted (a <= b; a = 0 in 1D) and the offset sum of min(theta_k, 0), so that
// theta . X = offset + a U1 + b U2.
struct SquareProjection {
    double a = 0, b = 0, offset = 0;
};

SquareProjection square_projection(const double* theta, int dim) {
    if (dim > 2)
        throw Error("uniform projection: closed form only for dimension <= 2 (have " +
                    std::to_string(dim) + ")");
    SquareProjection p;
    p.a = std::abs(theta[0]);
    p.b = dim == 2 ? std::abs(theta[1]) : 0.0;
    if (p.a > p.b) std::swap(p.a, p.b);
    if (p.b == 0) throw Error("uniform projection: zero direction");
    for (int k = 0; k < dim; ++k) p.offset += std::min(theta[k], 0.0);
    return p;
}

// theta . X for X uniform on [0,1]^d with d <= 2, in closed form.
ProjectedBins project_unit_square(const double* theta, int dim, std::size_t m) {
    const SquareProjection p = square_projection(theta, dim);
    const double a = p.a, b = p.b;
    double mean = 0, variance = 0;
    for (int k = 0; k < dim; ++k) {
        mean += 0.5 * theta[k];
        variance += theta[k] * theta[k] / 12;
    }
    ProjectedBins out;
    out.second_moment = variance + mean * mean;
    out.bin_mean.resize(m);
    double previous = 0;
    for (std::size_t j = 0; j < m; ++j) {
        const double u = static_cast<double>(j + 1) / static_cast<double>(m);
        const double integral = j + 1 == m ? 0.5 * (a + b) : trapezoid_quantile_integral(a, b, u);
        out.bin_mean[j] = p.offset + (integral - previous) * static_cast<double>(m);
        previous = integral;
    }
    return out;
}

// Bin means of the empirical measure of sorted values t (each of mass 1/N): the quantile
// function is a step function, so its integral is piecewise linear between the knots i/N.
ProjectedBins project_sorted_samples(const std::vector<double>& t, std::size_t m) {
    const std::size_t count = t.size();
    const double n = static_cast<double>(count);
    std::vector<double> prefix(count + 1, 0.0);
    double second = 0;
    for (std::size_t i = 0; i < count; ++i) {
        prefix[i + 1] = prefix[i] + t[i];
        second += t[i] * t[i];
    }
    auto integral = [&](double u) {
        const double position = u * n;
        const std::size_t i = std::min(count - 1, static_cast<std::size_t>(position));
        return (prefix[i] + (position - static_cast<double>(i)) * t[i]) / n;
    };
    ProjectedBins out;
    out.second_moment = second / n;
    out.bin_mean.resize(m);
    double previous = 0;
    for (std::size_t j = 0; j < m; ++j) {
        const double next = j + 1 == m ? prefix[count] / n
                                       : integral(static_cast<double>(j + 1) / static_cast<double>(m));
        out.bin_mean[j] = (next - previous) * static_cast<double>(m);
        previous = next;
    }
    return out;
}

// Latin-hypercube samples of the unit cube: each coordinate hits each of the `count` strata
// once, so every axis-aligned projection is stratified.
PointSet stratified_cube_samples(int dim, std::size_t count) {
    PointSet samples(count, dim);
    Philox rng(0x5eed5a5ULL, stream_id(Stream::Analysis, 1), 0);
    std::vector<std::size_t> strata(count);
    for (int k = 0; k < dim; ++k) {
        for (std::size_t i = 0; i < count; ++i) strata[i] = i;
        for (std::size_t i = count; i > 1; --i)
            std::swap(strata[i - 1], strata[static_cast<std::size_t>(rng.uniform() * i)]);
        for (std::size_t i = 0; i < count; ++i)
            samples.at(i, k) = (static_cast<double>(strata[i]) + rng.uniform()) / static_cast<double>(count);
    }
    return samples;
}

}  // namespace

double uniform_projection_cdf(const double* theta, int dim, double s) {
    const SquareProjection p = square_projection(theta, dim);
    return trapezoid_cdf(p.a, p.b, s - p.offset);
}

ProjectedTarget ProjectedTarget::uniform(int dim) {
    if (dim < 1) throw Error("sliced Wasserstein: dimension must be >= 1");
    ProjectedTarget t;
    t.dim_ = dim;
    // Enough samples that the sampled quantiles are far finer than any bin of a point set.
    constexpr std::size_t kCubeSamples = 1 << 16;
    if (dim > 2) t.samples_ = stratified_cube_samples(dim, kCubeSamples);
    return t;
}

ProjectedTarget ProjectedTarget::from_samples(PointSet samples) {
    if (samples.size() == 0) throw Error("sliced Wasserstein: the target has no samples");
    ProjectedTarget t;
    t.dim_ = samples.dim;
    t.samples_ = std::move(samples);
    return t;
}

ProjectedBins ProjectedTarget::project(const double* theta, std::size_t m) const {
    if (m == 0) throw Error("sliced Wasserstein: no points");
    if (exact()) return project_unit_square(theta, dim_, m);
    std::vector<double> t(samples_.size());
    for (std::size_t i = 0; i < t.size(); ++i) {
        double p = 0;
        for (int k = 0; k < dim_; ++k) p += theta[k] * samples_.at(i, k);
        t[i] = p;
    }
    std::sort(t.begin(), t.end());
    return project_sorted_samples(t, m);
}

}  // namespace fsot
