#pragma once
// Sampling a flattened target (target_distribution.h) from plain arrays, written once for the
// CPU and the CUDA backend. It draws exactly what TargetDistribution::sample draws, in the same
// order: a component (one uniform, only when there are several), then for an image component the
// pixel and its jitter (three uniforms) and one uniform per further coordinate, for a uniform
// component one uniform per coordinate.
//
// Sample q of a projection can start its own generator at the right place of the projection's
// target stream (philox_at), so the samples can be drawn in parallel, when every sample
// consumes the same number of uniforms: `fixed_stride` says whether it does.
#include <cstdint>

#include "host_device.h"
#include "philox.h"

namespace fsot {

struct SamplerImage {
    int width = 0, height = 0;
    const double* cdf = nullptr;  // width * height inclusive prefix sums, last = 1; null: uniform
};

struct TargetSampler {
    int dim = 2;
    int components = 1;
    const double* component_cdf = nullptr;  // cumulative normalised weights, last = 1
    const SamplerImage* images = nullptr;   // one per component

    // Uniforms (doubles) that one sample drawn from component c consumes.
    FSOT_HOST_DEVICE int draws(int c) const {
        return (components > 1 ? 1 : 0) + (images[c].cdf ? 3 + (dim - 2) : dim);
    }
    // True when every sample consumes the same number of uniforms; then sample q starts at
    // uniform q * draws(0) of its stream.
    FSOT_HOST_DEVICE bool fixed_stride() const {
        for (int c = 1; c < components; ++c)
            if (draws(c) != draws(0)) return false;
        return true;
    }
    FSOT_HOST_DEVICE int max_draws() const {
        int m = 0;
        for (int c = 0; c < components; ++c) m = draws(c) > m ? draws(c) : m;
        return m;
    }

    FSOT_HOST_DEVICE void sample(Philox& rng, double* x) const {
        int c = 0;
        if (components > 1) {
            double u = rng.uniform();
            // first component whose cumulative weight exceeds u (std::upper_bound)
            int lo = 0, hi = components;
            while (lo < hi) {
                int mid = (lo + hi) / 2;
                if (component_cdf[mid] > u) hi = mid; else lo = mid + 1;
            }
            c = lo < components ? lo : components - 1;
        }
        int first = 0;
        const SamplerImage& img = images[c];
        if (img.cdf) {
            double u = rng.uniform(), jx = rng.uniform(), jy = rng.uniform();
            const int cells = img.width * img.height;
            int lo = 0, hi = cells;
            while (lo < hi) {
                int mid = lo + (hi - lo) / 2;
                if (img.cdf[mid] > u) hi = mid; else lo = mid + 1;
            }
            int i = lo < cells ? lo : cells - 1;
            int col = i % img.width, row = i / img.width;
            x[0] = (col + jx) / img.width;
            x[1] = 1.0 - (row + jy) / img.height;
            first = 2;
        }
        for (int j = first; j < dim; ++j) x[j] = rng.uniform();
    }
};

// A generator positioned at 32-bit word `word` of the stream (seed, hi, lo): it then draws what
// Philox(seed, hi, lo) draws after discarding `word` words.
FSOT_HOST_DEVICE inline Philox philox_at(std::uint64_t seed, std::uint64_t hi, std::uint64_t lo,
                                         std::uint64_t word) {
    Philox rng(seed, hi, lo);
    rng.ctr[0] = static_cast<std::uint32_t>(word >> 2);
    if (word & 3u) {
        rng.refill();
        rng.used = static_cast<int>(word & 3u);
    }
    return rng;
}

}  // namespace fsot
