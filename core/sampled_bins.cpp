#include "core/sampled_bins.h"

#include "core/sampled_bin.h"

namespace fsot {

void sampled_bins(const double* y, std::size_t N, std::size_t m, double max_gamma, TargetBin* bins) {
    for (std::size_t j = 0; j < m; ++j) bins[j] = sampled_bin(y, N, m, j, max_gamma);
}

}  // namespace fsot
