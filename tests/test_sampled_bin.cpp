// sampled_bin() (core/optimizer/sampled_bin.h, the bins of a point-sampled target, paper appendix
// B) on samples whose bins are known: one sample a bin, evenly spaced samples (gamma 1), samples
// with twice the average density (gamma 2), a gap (one long bin, small gamma), repeated samples
// (max_gamma, nothing divided by zero).
#include <cmath>
#include <cstddef>
#include <vector>

#include "core/optimizer/sampled_bin.h"
#include "tests/catch.h"

using namespace fsot;

namespace {

std::vector<TargetBin> all_bins(const std::vector<double>& y, std::size_t m, double max_gamma) {
    std::vector<TargetBin> bins(m);
    for (std::size_t j = 0; j < m; ++j) bins[j] = sampled_bin(y.data(), y.size(), m, j, max_gamma);
    return bins;
}

}  // namespace

TEST_CASE("sampled_bin: one sample a bin gives the sample as the bin's mean") {
    std::vector<double> y;
    for (int s = 0; s < 50; ++s) y.push_back(0.1 * s * s);  // uneven spacing
    const std::vector<TargetBin> bins = all_bins(y, y.size(), 16.0);
    for (std::size_t j = 0; j < y.size(); ++j) CHECK(bins[j].mean == Approx(y[j]));
}

TEST_CASE("sampled_bin: evenly spaced samples give equal-count bins at their means with gamma 1") {
    const std::size_t m = 100, k = 3, N = k * m;
    const double h = 0.01;
    std::vector<double> y(N);
    for (std::size_t s = 0; s < N; ++s) y[s] = 0.2 + h * double(s);
    const std::vector<TargetBin> bins = all_bins(y, m, 16.0);
    for (std::size_t j = 0; j < m; ++j) {
        INFO("bin " << j);
        CHECK(bins[j].mean == Approx(0.2 + h * double(k * j + 1)));  // the middle of its 3 samples
        // the outer edges are the extreme samples (half a spacing in), so the end bins read a
        // little denser than the rest
        const bool interior = j >= 5 && j + 5 < m;
        CHECK(bins[j].gamma == Approx(1).margin(interior ? 0.005 : 0.05));
    }
}

TEST_CASE(
    "sampled_bin: a gap makes the bins beside it long (small gamma), dense parts read gamma 2") {
    // half the samples evenly in [0, 0.25], half in [0.75, 1]: twice the average density
    const std::size_t m = 64, N = 256;
    std::vector<double> y(N);
    for (std::size_t s = 0; s < N / 2; ++s) {
        y[s] = 0.25 * double(s) / double(N / 2 - 1);
        y[N / 2 + s] = 0.75 + y[s];
    }
    const std::vector<TargetBin> bins = all_bins(y, m, 16.0);
    for (std::size_t j = 0; j < m; ++j) {
        INFO("bin " << j);
        if (j == m / 2 - 1 || j == m / 2)
            CHECK(bins[j].gamma < 0.5);  // the bins that meet in the gap
        if ((j >= 6 && j + 6 < m / 2) || (j >= m / 2 + 6 && j + 6 < m))
            CHECK(bins[j].gamma == Approx(2).epsilon(0.03));
        CHECK(bins[j].mean >= y[j * N / m]);
        CHECK(bins[j].mean <= y[(j + 1) * N / m - 1]);
    }
    // max_gamma bounds gamma
    for (const TargetBin& b : all_bins(y, m, 1.5)) CHECK(b.gamma <= 1.5);
}

TEST_CASE(
    "sampled_bin: repeated samples give bins of zero length, gamma max_gamma and finite means") {
    for (std::size_t N : {std::size_t(7), std::size_t(96)}) {
        const std::vector<double> y(N, 0.375);
        for (std::size_t m : {std::size_t(1), std::size_t(7)}) {
            for (const TargetBin& b : all_bins(y, m, 16.0)) {
                CHECK(b.mean == 0.375);
                CHECK(b.gamma == 16.0);
            }
        }
    }
}
