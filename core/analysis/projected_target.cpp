#include "core/analysis/projected_target.h"

#include <algorithm>
#include <cmath>

#include "core/dimension.h"
#include "core/error.h"
#include "core/optimizer/uniform_projection.h"
#include "core/philox.h"

namespace fsot {
namespace {

// theta . X for X uniform on [0,1]^d: bin means from the exact partial moments,
// b_j = m (M(F^-1(j/m)) - M(F^-1((j-1)/m))).
ProjectedBins project_unit_cube(const double* theta, int dim, std::size_t m) {
    const ProjectedUniformCube cube(theta, dim);
    double mean = 0, variance = 0;
    for (int k = 0; k < dim; ++k) {
        mean += 0.5 * theta[k];
        variance += theta[k] * theta[k] / 12;
    }
    ProjectedBins out;
    out.second_moment = variance + mean * mean;
    out.bin_mean.resize(m);
    double previous = 0, quantile = 0, moment = 0;
    for (std::size_t j = 0; j < m; ++j) {
        cube.quantile_and_moment(static_cast<double>(j + 1) / static_cast<double>(m), quantile,
                                 moment);
        out.bin_mean[j] = (moment - previous) * static_cast<double>(m);
        previous = moment;
    }
    return out;
}

// Bin means of the empirical measure of sorted values t (each of mass 1/N): the quantile
// function is a step function, so its integral is piecewise linear between the knots i/N.
// One pass: the running sum of t reaches each bin's end in order.
ProjectedBins project_sorted_samples(const std::vector<double>& t, std::size_t m) {
    const std::size_t count = t.size();
    const double n = static_cast<double>(count);
    ProjectedBins out;
    out.bin_mean.resize(m);
    double prefix = 0, second = 0, previous = 0;  // prefix: the sum of t[0..i)
    std::size_t i = 0;
    for (std::size_t j = 0; j + 1 < m; ++j) {
        const double position = static_cast<double>(j + 1) / static_cast<double>(m) * n;
        const std::size_t end = std::min(count - 1, static_cast<std::size_t>(position));
        for (; i < end; ++i) {
            prefix += t[i];
            second += t[i] * t[i];
        }
        const double next = (prefix + (position - static_cast<double>(i)) * t[i]) / n;
        out.bin_mean[j] = (next - previous) * static_cast<double>(m);
        previous = next;
    }
    for (; i < count; ++i) {
        prefix += t[i];
        second += t[i] * t[i];
    }
    out.bin_mean[m - 1] = (prefix / n - previous) * static_cast<double>(m);
    out.second_moment = second / n;
    return out;
}

}  // namespace

ProjectedTarget ProjectedTarget::uniform(int dim) {
    if (dim < 1 || dim > kMaxDimension)
        throw Error("sliced Wasserstein: dimension must be 1 to " + std::to_string(kMaxDimension));
    ProjectedTarget t;
    t.dim_ = dim;
    return t;
}

ProjectedTarget ProjectedTarget::from_samples(PointSet samples) {
    if (samples.size() == 0) throw Error("sliced Wasserstein: the target has no samples");
    ProjectedTarget t;
    t.dim_ = samples.dim;
    t.samples_ = std::move(samples);
    return t;
}

ProjectedTarget ProjectedTarget::from_distribution(const TargetDistribution& target,
                                                   std::size_t samples, std::uint64_t seed) {
    if (target.uniform()) return uniform(target.dim());  // exact in every dimension: measured once
    // Stratified by mass (each pixel gets its share up to one sample, positions in pixels from
    // the R_d sequence), as the optimizer's target pools are: the empirical measure of N
    // independent draws is itself about 0.4 / sqrt(N) away in SW2, which at N = 2^18 is as
    // much as a good 4096-point stippling's distance (docs/stippling.md).
    PointSet drawn(samples, target.dim());
    const TargetSampler sampler = target.sampler();
    double shift[kMaxDimension];
    Philox shifts(seed, stream_id(Stream::Analysis, 1), ~0ull);
    for (int j = 0; j < target.dim(); ++j) shift[j] = shifts.uniform();
    for (std::size_t i = 0; i < samples; ++i) {
        Philox rng(seed, stream_id(Stream::Analysis, 1), i);
        sampler.sample_stratified(rng, i, samples, shift, drawn.point(i));
    }
    return from_samples(std::move(drawn));
}

ProjectedBins ProjectedTarget::project(const double* theta, std::size_t m) const {
    ProjectionScratch scratch;
    return project(theta, m, scratch);
}

ProjectedBins ProjectedTarget::project(const double* theta, std::size_t m,
                                       ProjectionScratch& scratch) const {
    if (m == 0) throw Error("sliced Wasserstein: no points");
    if (exact()) return project_unit_cube(theta, dim_, m);
    const std::size_t count = samples_.size();
    std::vector<double>& t = scratch.values;
    t.resize(count);
    scratch.keyed.resize(count);
    for (std::size_t i = 0; i < count; ++i) {
        double p = 0;
        for (int k = 0; k < dim_; ++k) p += theta[k] * samples_.at(i, k);
        t[i] = p;
    }
    // linear time, the same order as a comparison sort (2^16 draws: three quarters of `fsot
    // stipple --report`'s time was std::sort)
    radix_sort_values(t.data(), count, scratch.keyed.data());
    return project_sorted_samples(t, m);
}

}  // namespace fsot
