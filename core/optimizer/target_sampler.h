#pragma once
// Sampling a flattened target (target_distribution.h) from plain arrays, written once for host
// and device code: TargetDistribution::sampler() gives the CPU backend one, and the CUDA
// backend draws its target pools with one over device copies of the same arrays. Draws, in
// order: one uniform that picks the component and, rescaled within it, the pixel through the
// guide table; then, for independent samples, two 24-bit jitters inside the pixel and one
// uniform per further coordinate (uniform components: one uniform per coordinate), for
// stratified ones the R_d Kronecker point frac(shift + q alpha).
#include <cmath>
#include <cstddef>
#include <cstdint>

#include "core/dimension.h"
#include "core/host_device.h"
#include "core/philox.h"

namespace fsot {

struct SamplerImage {
    int width = 0, height = 0;
    const double* cdf = nullptr;           // width * height inclusive prefix sums; null: uniform
    const std::uint32_t* guide = nullptr;  // DensityImage::guide
    std::size_t guide_size = 0;
};

struct TargetSampler {
    int dim = 2;
    int components = 1;
    const double* component_cdf = nullptr;  // cumulative normalised weights, last = 1
    const SamplerImage* images = nullptr;   // one per component
    double kronecker[kMaxDimension] = {};   // R_d alphas (set_kronecker)

    // alpha_j = phi^-(j+1), phi the positive root of x^(d+1) = x + 1 (as TargetDistribution);
    // call on the host, so the host's pow gives the CPU's numbers.
    void set_kronecker() {
        double phi = 2;
        for (int it = 0; it < 64; ++it) phi = std::pow(1 + phi, 1.0 / (dim + 1));
        for (int j = 0; j < dim; ++j) kronecker[j] = std::pow(1 / phi, j + 1);
    }

    // The component for u in [0,1), with u rescaled to [0,1) within it.
    FSOT_HOST_DEVICE int pick(double& u) const {
        if (components == 1) return 0;
        int lo = 0, hi = components;  // first cumulative weight above u (std::upper_bound)
        while (lo < hi) {
            int mid = (lo + hi) / 2;
            if (component_cdf[mid] > u)
                hi = mid;
            else
                lo = mid + 1;
        }
        const int k = lo < components ? lo : components - 1;
        const double base = k ? component_cdf[k - 1] : 0.0, width = component_cdf[k] - base;
        const double below_one = 1.0 - 1.1102230246251565e-16;  // nextafter(1, 0)
        if (width > 0) {
            const double v = (u - base) / width;
            u = v < below_one ? v : below_one;
        } else {
            u = 0.0;
        }
        return k;
    }

    // The first pixel whose cdf exceeds u, found from `from` (a pixel at or before it): from
    // the guide table's entry for u (guide[guide_index]) that walks a step or two.
    FSOT_HOST_DEVICE static std::size_t guide_index(const SamplerImage& img, double u) {
        const std::size_t g = static_cast<std::size_t>(u * img.guide_size);
        return g < img.guide_size - 1 ? g : img.guide_size - 1;
    }
    FSOT_HOST_DEVICE static std::size_t pixel_of(const SamplerImage& img, double u,
                                                 std::size_t from) {
        const std::size_t cells = static_cast<std::size_t>(img.width) * img.height;
        while (from + 1 < cells && img.cdf[from] <= u) ++from;
        return from;
    }

    // Position (jx, jy) inside pixel i of an image. The image keeps its aspect ratio: pixels are
    // squares of side 1 / max(W, H), the image's bottom-left corner at the origin, so a landscape
    // image covers [0,1] x [0,H/W] and a portrait one [0,W/H] x [0,1] (x = col / max(W, H), as
    // in the paper's code); outside it the density is 0.
    FSOT_HOST_DEVICE static void pixel_point(const SamplerImage& img, std::size_t i, double jx,
                                             double jy, double* x) {
        const int col = static_cast<int>(i % img.width), row = static_cast<int>(i / img.width);
        const double extent = img.width > img.height ? img.width : img.height;
        x[0] = (col + jx) / extent;
        x[1] = (img.height - row - jy) / extent;
    }

    // A draw in two halves, so that a caller can fetch the pixel tables of many draws at once
    // (draw_target_pool) between them: begin() takes the uniform that picks the component and
    // the pixel, finish() the pixel (from `from`, a pixel at or before the answer) and the rest.
    // sample() and sample_stratified() are the two halves back to back.
    struct Draw {
        double u;  // within the component, rescaled
        int component;
    };
    FSOT_HOST_DEVICE Draw begin(Philox& rng, bool stratified, std::size_t q, std::size_t N) const {
        Draw d;
        d.u = stratified ? (double(q) + rng.uniform()) / double(N) : rng.uniform();
        d.component = pick(d.u);
        return d;
    }
    FSOT_HOST_DEVICE void finish(Philox& rng, bool stratified, std::size_t q, const double* shift,
                                 const Draw& d, std::size_t from, double* x) const {
        const SamplerImage& img = images[d.component];
        if (stratified) {  // positions follow frac(shift + q alpha)
            double k[kMaxDimension];
            for (int j = 0; j < dim; ++j) {
                const double v = shift[j] + double(q % (1u << 26)) * kronecker[j];
                k[j] = v - floor(v);
            }
            if (img.cdf) pixel_point(img, pixel_of(img, d.u, from), k[0], k[1], x);
            for (int j = img.cdf ? 2 : 0; j < dim; ++j) x[j] = k[j];
        } else {
            int first = 0;
            if (img.cdf) {
                const double jx = rng.uniformf(), jy = rng.uniformf();
                pixel_point(img, pixel_of(img, d.u, from), jx, jy, x);
                first = 2;
            }
            for (int j = first; j < dim; ++j) x[j] = rng.uniform();
        }
    }
    FSOT_HOST_DEVICE std::size_t guide_start(const Draw& d) const {
        const SamplerImage& img = images[d.component];
        return img.cdf ? img.guide[guide_index(img, d.u)] : 0;
    }

    FSOT_HOST_DEVICE void sample(Philox& rng, double* x) const {
        const Draw d = begin(rng, false, 0, 1);
        finish(rng, false, 0, nullptr, d, guide_start(d), x);
    }

    // Sample q of a stratified set of N: u = (q + xi) / N picks component and pixel.
    FSOT_HOST_DEVICE void sample_stratified(Philox& rng, std::size_t q, std::size_t N,
                                            const double* shift, double* x) const {
        const Draw d = begin(rng, true, q, N);
        finish(rng, true, q, shift, d, guide_start(d), x);
    }
};

// The generator of sample q of class t's target pool in an iteration (cpu_optimizer.cpp's
// draw_target_pools: every pool sample has its own counter).
FSOT_HOST_DEVICE inline Philox pool_sample_rng(std::uint64_t seed, std::uint64_t iteration, int t,
                                               std::uint64_t q) {
    return Philox(seed, stream_id(Stream::Target, iteration), (std::uint64_t(t) << 40) | q);
}

// The pool's random Kronecker shift: dim uniforms from the counter after the samples'.
FSOT_HOST_DEVICE inline void pool_shift(std::uint64_t seed, std::uint64_t iteration, int t, int dim,
                                        double* shift) {
    Philox rng(seed, stream_id(Stream::Target, iteration), (std::uint64_t(t) << 40) | (1ull << 39));
    for (int j = 0; j < dim; ++j) shift[j] = rng.uniform();
}

}  // namespace fsot
