#include "core/sampled_bins.h"

#include <algorithm>
#include <cmath>

namespace fsot {

void sampled_bins(const double* y, std::size_t N, std::size_t m, double max_gamma, TargetBin* bins) {
    auto first = [&](std::size_t j) { return j * N / m; };  // first sample of bin j
    auto edge = [&](std::size_t j) {
        if (j == 0) return y[0];
        if (j == m) return y[N - 1];
        std::size_t s = first(j);
        return 0.5 * (y[s - 1] + y[s]);
    };
    // The density estimate behind gamma uses a window of bins holding about kWindowSamples
    // samples: a bin of c = 3 samples alone gives lengths so noisy that gamma (up to
    // max_gamma) multiplies the step by noise, and the optimisation stalls or diverges.
    constexpr double kWindowSamples = 24;
    const std::size_t w = static_cast<std::size_t>(std::ceil(0.5 * kWindowSamples * double(m) / double(N)));
    const double avg = (y[N - 1] - y[0]) / m;
    for (std::size_t j = 0; j < m; ++j) {
        double sum = 0;
        std::size_t a = first(j), b = first(j + 1);
        for (std::size_t s = a; s < b; ++s) sum += y[s];
        bins[j].mean = sum / double(b - a);
        std::size_t lo = j > w ? j - w : 0, hi = std::min(m, j + w + 1);
        double len = (edge(hi) - edge(lo)) / double(hi - lo);
        bins[j].gamma = len > avg / max_gamma ? avg / len : max_gamma;
    }
}

}  // namespace fsot
