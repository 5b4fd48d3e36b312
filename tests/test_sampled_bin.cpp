// sampled_bin() (the GPU's per-rank bins of a sampled target) against sampled_bins() (the
// CPU's): bit-identical.
#include <algorithm>
#include <vector>

#include "core/philox.h"
#include "core/sampled_bin.h"
#include "core/sampled_bins.h"
#include "tests/catch.h"

using namespace fsot;

TEST_CASE("sampled_bin reproduces sampled_bins bin for bin") {
    Philox rng(3, 4, 5);
    int mismatches = 0, checked = 0;
    for (int trial = 0; trial < 60; ++trial) {
        const std::size_t m = 1 + static_cast<std::size_t>(rng.uniform() * 2000);
        const std::size_t N = m + static_cast<std::size_t>(rng.uniform() * 5 * m);
        std::vector<double> y(N);
        for (double& v : y) v = trial % 5 == 0 ? double(int(rng.uniform() * 20)) / 20 : rng.uniform() * 1.3 - 0.2;
        std::sort(y.begin(), y.end());
        const double max_gamma = trial % 2 ? 16.0 : 1.0;
        std::vector<TargetBin> all(m);
        sampled_bins(y.data(), N, m, max_gamma, all.data());
        for (std::size_t j = 0; j < m; ++j) {
            TargetBin b = sampled_bin(y.data(), N, m, j, max_gamma);
            ++checked;
            if (b.mean != all[j].mean || b.gamma != all[j].gamma) ++mismatches;
        }
    }
    INFO(mismatches << " of " << checked << " bins differ");
    CHECK(mismatches == 0);
}
