#pragma once
// Drawing a sampled target's pool on the CPU (CpuOptimizer::draw_target_pools; the CUDA
// backend draws one sample per thread). A sample inverts its image's CDF through the guide
// table: two dependent loads from tables of megabytes (12 bytes a pixel: a CMYK scene's four ink
// images hold 13 MB of them), and drawn one after the other they missed the caches in turn and
// took three quarters of a CMYK stippling run. So the draws go in batches: every draw's uniform
// and component first, with its guide entry prefetched; then the guide entries, with the CDF
// entries they point to prefetched; then the pixels and positions. The misses of a batch
// overlap; the samples are TargetSampler::sample's or sample_stratified's, bit for bit.
//
// A stratified target of one component whose draws read no table (uniform, or an image of one
// pixel: a sampled uniform target) is not stored: its sample q is the Kronecker point
// frac(shift + q alpha), which the CPU optimizer computes where a projection reads it
// (kronecker_pool_sample(), the same numbers), so that a million points do not hold 3 n d
// doubles of pool (docs/bench.md, "Memory"). Independent draws keep their pool: a Philox block
// a sample for every projection took 35% more CPU time than the pool at a million points.
#include <algorithm>
#include <cstddef>
#include <cstdint>

#include "core/optimizer/target_sampler.h"

namespace fsot {

// Samples q_begin .. q_end - 1 of class t's pool of N in an iteration into pool + q * dim.
inline void draw_target_pool(const TargetSampler& sampler, bool stratified, std::uint64_t seed,
                             std::uint64_t iteration, int t, std::size_t N, const double* shift,
                             std::size_t q_begin, std::size_t q_end, double* pool) {
    constexpr std::size_t kBatch = 16;
    Philox rng[kBatch];
    TargetSampler::Draw draw[kBatch];
    std::size_t from[kBatch];
    for (std::size_t q0 = q_begin; q0 < q_end; q0 += kBatch) {
        const std::size_t B = std::min(kBatch, q_end - q0);
        for (std::size_t b = 0; b < B; ++b) {
            rng[b] = pool_sample_rng(seed, iteration, t, q0 + b);
            draw[b] = sampler.begin(rng[b], stratified, q0 + b, N);
            const SamplerImage& img = sampler.images[draw[b].component];
            if (img.cdf) __builtin_prefetch(img.guide + TargetSampler::guide_index(img, draw[b].u));
        }
        for (std::size_t b = 0; b < B; ++b) {
            from[b] = sampler.guide_start(draw[b]);
            const SamplerImage& img = sampler.images[draw[b].component];
            if (img.cdf) __builtin_prefetch(img.cdf + from[b]);
        }
        for (std::size_t b = 0; b < B; ++b)
            sampler.finish(rng[b], stratified, q0 + b, shift, draw[b], from[b],
                           pool + (q0 + b) * sampler.dim);
    }
}

// Whether the target's draws read no table beyond a pixel (no cache miss): every component
// uniform or an image of one pixel.
inline bool draws_read_no_table(const TargetSampler& sampler) {
    for (int k = 0; k < sampler.components; ++k) {
        const SamplerImage& img = sampler.images[k];
        if (img.cdf && std::size_t(img.width) * std::size_t(img.height) > 1) return false;
    }
    return true;
}

// Stratified sample q of a target of one component and at most one pixel (the draw's uniform
// picks nothing): its Kronecker point k = frac(shift + q alpha), as TargetSampler::finish
// computes it, bit for bit; a one-pixel image puts it at ((0 + k0) / 1, (1 - 0 - k1) / 1).
// Coordinate j of it (q_index = q mod 2^26, as a double), and the whole point.
inline double kronecker_coordinate(const TargetSampler& sampler, const double* shift,
                                   double q_index, int j) {
    const double v = shift[j] + q_index * sampler.kronecker[j];
    const double k = v - double(static_cast<std::int64_t>(v));  // floor: v >= 0
    return j == 1 && sampler.images[0].cdf ? 1.0 - k : k;
}
inline double kronecker_index(std::size_t q) { return double(q % (std::size_t(1) << 26)); }
inline void kronecker_pool_sample(const TargetSampler& sampler, const double* shift, std::size_t q,
                                  double* x) {
    for (int j = 0; j < sampler.dim; ++j)
        x[j] = kronecker_coordinate(sampler, shift, kronecker_index(q), j);
}

// Whether sample q of the target's pool is kronecker_pool_sample()'s, its draw's uniform
// picking nothing: stratified draws, one component, at most one pixel.
inline bool pool_samples_are_kronecker(const TargetSampler& sampler, bool stratified) {
    return stratified && sampler.components == 1 && draws_read_no_table(sampler);
}

// Sample q of class t's pool of N in an iteration, into x (dim doubles): draw_target_pool's
// sample q, bit for bit. Where the draw's first uniform picks nothing (stratified, one
// component, at most one pixel: `fixed_pixel`) it is not drawn: the sample is the Kronecker point.
inline void draw_pool_sample(const TargetSampler& sampler, bool stratified, bool fixed_pixel,
                             std::uint64_t seed, std::uint64_t iteration, int t, std::size_t N,
                             const double* shift, std::size_t q, double* x) {
    if (stratified && fixed_pixel) return kronecker_pool_sample(sampler, shift, q, x);
    Philox rng = pool_sample_rng(seed, iteration, t, q);
    const TargetSampler::Draw draw = sampler.begin(rng, stratified, q, N);
    sampler.finish(rng, stratified, q, shift, draw, sampler.guide_start(draw), x);
}

}  // namespace fsot
