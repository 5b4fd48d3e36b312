#pragma once
// One bin of a point-sampled target, as sampled_bins() (sampled_bins.h) computes all of them:
// the m bins of N >= m sorted samples y, bin j holding samples [j N / m, (j + 1) N / m), its
// mean, its edges at the midpoints between neighbouring bins' extreme samples (outer edges: the
// extreme samples), and gamma_j = ((y[N-1] - y[0]) / m) / (mean bin length over the window of
// bins around j that holds about 24 samples), bounded by max_gamma. Written once for host and
// device code; bins can be computed independently, in parallel. tests/test_sampled_bin.cpp
// checks it against sampled_bins() bit for bit.
#include <cmath>
#include <cstddef>

#include "host_device.h"
#include "projection.h"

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
    constexpr double kWindowSamples = 24;  // as sampled_bins()
    const std::size_t w = static_cast<std::size_t>(ceil(0.5 * kWindowSamples * double(m) / double(N)));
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
