#include "core/sampled_bins.h"

namespace fsot {

void sampled_bins(const double* y, std::size_t N, std::size_t m, double max_gamma, TargetBin* bins) {
    auto first = [&](std::size_t j) { return j * N / m; };  // first sample of bin j
    auto edge = [&](std::size_t j) {
        if (j == 0) return y[0];
        if (j == m) return y[N - 1];
        std::size_t s = first(j);
        return 0.5 * (y[s - 1] + y[s]);
    };
    const double avg = (y[N - 1] - y[0]) / m;
    double lo = edge(0);
    for (std::size_t j = 0; j < m; ++j) {
        double hi = edge(j + 1);
        double sum = 0;
        std::size_t a = first(j), b = first(j + 1);
        for (std::size_t s = a; s < b; ++s) sum += y[s];
        bins[j].mean = sum / double(b - a);
        double len = hi - lo;
        bins[j].gamma = len > avg / max_gamma ? avg / len : max_gamma;
        lo = hi;
    }
}

}  // namespace fsot
