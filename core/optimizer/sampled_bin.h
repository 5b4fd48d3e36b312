#pragma once
// Bins of a point-sampled target (paper appendix B): N >= m sorted projected samples y are cut
// into m bins of (nearly) equal count, bin j holding samples [j N / m, (j + 1) N / m); b_j is
// the mean of bin j's samples, its edges are the midpoints between neighbouring bins' extreme
// samples (the outer edges are the extreme samples), and gamma_j = ((y[N-1] - y[0]) / m) /
// (mean bin length over the window of bins around j that holds about 24 samples), bounded by
// max_gamma. A bin of zero length (repeated samples) gets max_gamma; a zero-density gap makes
// one long bin with a small gamma. Nothing here divides by zero. Written once for host and
// device code: each bin is computed on its own, so a GPU computes them in parallel.
#include <cmath>
#include <cstddef>

#include "core/host_device.h"
#include "core/optimizer/projection.h"

namespace fsot {

template <typename Samples>  // y[s] for s in [0, N): a pointer or an accessor
FSOT_HOST_DEVICE inline TargetBin sampled_bin(const Samples& y, std::size_t N, std::size_t m,
                                              std::size_t j, double max_gamma) {
    auto first = [&](std::size_t b) { return b * N / m; };
    auto edge = [&](std::size_t b) {
        if (b == 0) return static_cast<double>(y[0]);
        if (b == m) return static_cast<double>(y[N - 1]);
        std::size_t s = first(b);
        return 0.5 * (y[s - 1] + y[s]);
    };
    constexpr double kWindowSamples = 24;
    const std::size_t w =
        static_cast<std::size_t>(ceil(0.5 * kWindowSamples * double(m) / double(N)));
    const double avg = (y[N - 1] - y[0]) / m;
    const std::size_t lo = j > w ? j - w : 0, hi = j + w + 1 < m ? j + w + 1 : m;
    const double len = (edge(hi) - edge(lo)) / double(hi - lo);
    double sum = 0;
    const std::size_t a = first(j), b = first(j + 1);
    for (std::size_t s = a; s < b; ++s) sum += y[s];
    TargetBin bin;
    bin.mean = sum / double(b - a);
    bin.gamma = len > avg / max_gamma ? avg / len : max_gamma;
    return bin;
}

}  // namespace fsot
