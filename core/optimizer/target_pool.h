#pragma once
// Drawing a sampled target's pool on the CPU (CpuOptimizer::draw_target_pools; the CUDA
// backend draws one sample per thread). A sample inverts its image's CDF through the guide
// table: two dependent loads from tables of megabytes (12 bytes a pixel: a CMYK scene's four ink
// images hold 13 MB of them), and drawn one after the other they missed the caches in turn and
// took three quarters of a CMYK stippling run. So the draws go in batches: every draw's uniform
// and component first, with its guide entry prefetched; then the guide entries, with the CDF
// entries they point to prefetched; then the pixels and positions. The misses of a batch
// overlap; the samples are TargetSampler::sample's or sample_stratified's, bit for bit.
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

}  // namespace fsot
