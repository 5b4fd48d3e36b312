#pragma once
// Helpers for the GPU tests: skipping cleanly where no CUDA device (or no CUDA build) is, and
// the measures the CPU/GPU comparisons use.
#include <algorithm>
#include <cmath>
#include <complex>
#include <cstdio>
#include <string>
#include <vector>

#include "app/backend.h"
#include "core/point_set.h"
#include "core/scene.h"
#include "core/uniform_projection.h"
#include "tests/catch.h"

namespace fsot::test {

// True when the GPU tests can run; otherwise prints why they are skipped.
inline bool gpu_present() {
    std::string name;
    if (cuda_available(&name)) return true;
    std::printf("GPU test skipped: no CUDA device present or this build has no CUDA backend\n");
    return false;
}

}  // namespace fsot::test

// At the top of a GPU test: passes with a message where no GPU is.
#define FSOT_REQUIRE_GPU_OR_SKIP()                                                        \
    do {                                                                                  \
        if (!::fsot::test::gpu_present()) {                                               \
            WARN("skipped: no CUDA device present or this build has no CUDA backend");    \
            SUCCEED();                                                                    \
            return;                                                                       \
        }                                                                                 \
    } while (0)

namespace fsot::test {

inline Scene with_backend(Scene s, BackendChoice b) {
    s.optimizer.backend = b;
    return s;
}

// Largest coordinate difference; toroidal coordinates compare on the circle.
inline double max_difference(const PointSet& a, const PointSet& b, bool toroidal) {
    double worst = 0;
    for (std::size_t i = 0; i < a.coords.size(); ++i) {
        double d = std::fabs(a.coords[i] - b.coords[i]);
        if (toroidal) d = std::min(d, 1 - d);
        worst = std::max(worst, d);
    }
    return worst;
}

// Mean periodogram over rings 0 < round(|k|) < 0.5 sqrt(m) (the analysis API's low-frequency
// power) of the points with the given indices, summed directly.
inline double low_frequency_power(const PointSet& p, const std::vector<std::size_t>& idx) {
    const double m = double(idx.size()), limit = 0.5 * std::sqrt(m);
    const int R = static_cast<int>(std::ceil(limit));
    std::vector<double> ring_sum(R + 1, 0), ring_count(R + 1, 0);
    for (int ky = -R; ky <= R; ++ky)
        for (int kx = -R; kx <= R; ++kx) {
            int ring = static_cast<int>(std::lround(std::sqrt(double(kx * kx + ky * ky))));
            if (ring == 0 || ring >= limit) continue;
            std::complex<double> sum = 0;
            for (std::size_t i : idx)
                sum += std::polar(1.0, -2 * M_PI * (kx * p.at(i, 0) + ky * p.at(i, 1)));
            ring_sum[ring] += std::norm(sum) / m;
            ring_count[ring] += 1;
        }
    double total = 0;
    int rings = 0;
    for (int q = 1; q <= R; ++q)
        if (ring_count[q] > 0) { total += ring_sum[q] / ring_count[q]; ++rings; }
    return total / rings;
}

// Sliced 2-Wasserstein distance between the points and the uniform cube, up to the points'
// constant within-bin term: sqrt of the mean over fixed directions of (1/m) sum (p_(j) - b_j)^2,
// b_j the exact bin means of the projected cube.
inline double sliced_w2(const PointSet& p, const std::vector<std::size_t>& idx, int directions = 64) {
    const int d = p.dim;
    const std::size_t m = idx.size();
    double total = 0;
    std::vector<double> proj(m);
    for (int k = 0; k < directions; ++k) {
        double theta[8] = {};
        if (d == 1) theta[0] = 1;
        else {
            double norm = 0;
            for (int j = 0; j < d; ++j) {
                theta[j] = std::cos(1.7 * (k + 1) * (j + 1) + 0.3 * j) + (j == k % d ? 0.5 : 0.0);
                norm += theta[j] * theta[j];
            }
            for (int j = 0; j < d; ++j) theta[j] /= std::sqrt(norm);
        }
        for (std::size_t r = 0; r < m; ++r) {
            double v = 0;
            for (int j = 0; j < d; ++j) v += theta[j] * p.at(idx[r], j);
            proj[r] = v;
        }
        std::sort(proj.begin(), proj.end());
        ProjectedUniformCube cube(theta, d);
        double e_lo = cube.inverse_cdf(0), m_lo = cube.partial_moment(e_lo), sum = 0;
        for (std::size_t j = 0; j < m; ++j) {
            double e_hi = cube.inverse_cdf(double(j + 1) / double(m)), m_hi = cube.partial_moment(e_hi);
            double b = double(m) * (m_hi - m_lo);
            sum += (proj[j] - b) * (proj[j] - b);
            e_lo = e_hi;
            m_lo = m_hi;
        }
        total += sum / double(m);
    }
    return std::sqrt(total / directions);
}

inline std::vector<std::size_t> index_range(std::size_t lo, std::size_t hi) {
    std::vector<std::size_t> v;
    for (std::size_t i = lo; i < hi; ++i) v.push_back(i);
    return v;
}

}  // namespace fsot::test
