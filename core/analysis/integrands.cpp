#include "core/analysis/integrands.h"

#include <algorithm>
#include <cmath>

#include "core/normal_vector.h"
#include "core/numbers.h"
#include "core/optimizer/uniform_projection.h"
#include "core/philox.h"

namespace fsot {
namespace {

constexpr double kSigmaMin = 0.1, kSigmaMax = 0.4;

// Stream numbers of the two integrand families, apart from the other analysis streams.
constexpr std::uint64_t kGaussianStream = 10, kHeavisideStream = 11;

std::vector<double> random_direction(Philox& rng, int dim) {
    std::vector<double> v(dim);
    double norm = 0;
    do {
        norm = 0;
        normal_vector(rng, dim, v.data());
        for (double c : v) norm += c * c;
    } while (norm < 1e-20);
    for (double& c : v) c /= std::sqrt(norm);
    return v;
}

}  // namespace

double GaussianIntegrand::operator()(const double* x) const {
    double r2 = 0;
    for (std::size_t k = 0; k < centre.size(); ++k) r2 += (x[k] - centre[k]) * (x[k] - centre[k]);
    return std::exp(-r2 / (2 * sigma * sigma));
}

namespace {
// Separable: each coordinate contributes the integral of a 1D Gaussian of deviation s over [0, 1].
double gaussian_box_integral(const std::vector<double>& centre, double s) {
    const double scale = s * std::sqrt(2.0);
    double product = 1;
    for (double c : centre)
        product *= s * std::sqrt(kPi / 2) * (std::erf((1 - c) / scale) + std::erf(c / scale));
    return product;
}
}  // namespace

double GaussianIntegrand::integral() const { return gaussian_box_integral(centre, sigma); }

double GaussianIntegrand::variance() const {
    // f^2 is the Gaussian of deviation sigma / sqrt(2) about the same centre.
    const double mean = integral();
    return std::max(0.0, gaussian_box_integral(centre, sigma / std::sqrt(2.0)) - mean * mean);
}

GaussianIntegrand GaussianIntegrand::draw(int dim, std::uint64_t seed, std::uint64_t index) {
    Philox rng(seed, stream_id(Stream::Analysis, kGaussianStream), index);
    GaussianIntegrand f;
    f.centre.resize(dim);
    for (double& c : f.centre) c = rng.uniform();
    f.sigma = kSigmaMin + (kSigmaMax - kSigmaMin) * rng.uniform();
    return f;
}

double HeavisideIntegrand::operator()(const double* x) const {
    double s = 0;
    for (std::size_t k = 0; k < point.size(); ++k) s += (x[k] - point[k]) * normal[k];
    return s > 0 ? 1.0 : 0.0;
}

double HeavisideIntegrand::integral() const {
    double threshold = 0;
    for (std::size_t k = 0; k < point.size(); ++k) threshold += point[k] * normal[k];
    return 1 - ProjectedUniformCube(normal.data(), static_cast<int>(normal.size())).cdf(threshold);
}

double HeavisideIntegrand::variance() const {
    const double mean = integral();
    return mean * (1 - mean);
}

HeavisideIntegrand HeavisideIntegrand::draw(int dim, std::uint64_t seed, std::uint64_t index) {
    Philox rng(seed, stream_id(Stream::Analysis, kHeavisideStream), index);
    HeavisideIntegrand f;
    f.point.resize(dim);
    for (double& c : f.point) c = rng.uniform();
    f.normal = random_direction(rng, dim);
    return f;
}

}  // namespace fsot
