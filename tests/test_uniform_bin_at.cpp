// uniform_bin_at() (the GPU's per-rank bins) against uniform_bins() (the CPU's): bit-identical.
#include <cmath>
#include <vector>

#include "core/optimizer/uniform_bin_at.h"
#include "core/philox.h"
#include "tests/catch.h"

using namespace fsot;

TEST_CASE("uniform_bin_at reproduces uniform_bins bin for bin") {
    Philox rng(7, 1, 2);
    int mismatches = 0, checked = 0;
    for (int trial = 0; trial < 200; ++trial) {
        const int d = 1 + trial % 5;
        double theta[kMaxDimension], norm = 0;
        for (int j = 0; j < d; ++j) {
            theta[j] = rng.uniform() - 0.5;
            if (trial % 7 == 0 && j == 1) theta[j] = 0;  // axis-like directions
            norm += theta[j] * theta[j];
        }
        if (norm == 0) {
            theta[0] = 1;
            norm = 1;
        }
        for (int j = 0; j < d; ++j) theta[j] /= std::sqrt(norm);
        const int m = 1 + static_cast<int>(rng.uniform() * (trial % 3 == 0 ? 20 : 3000));
        const double max_gamma = trial % 2 ? 16.0 : 1.0;
        ProjectedUniformCube cube(theta, d);
        std::vector<TargetBin> all(m);
        uniform_bins(cube, m, max_gamma, all.data());
        for (int j = 0; j < m; ++j) {
            TargetBin b = uniform_bin_at(cube, m, j, max_gamma);
            ++checked;
            if (b.mean != all[j].mean || b.gamma != all[j].gamma) ++mismatches;
        }
    }
    INFO(mismatches << " of " << checked << " bins differ");
    CHECK(mismatches == 0);
}
