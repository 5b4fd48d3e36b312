#include <algorithm>
#include <chrono>
#include <cmath>
#include <complex>
#include <random>

#include "core/analysis/matrix_product.h"
#include "core/analysis/power_spectrum.h"
#include "core/error.h"
#include "core/numbers.h"
#include "tests/analysis_fixtures.h"
#include "tests/catch.h"

using namespace fsot;

namespace {

// P(k) summed term by term, the definition the fast path must reproduce.
double direct_power(const PointSet& p, int kx, int ky) {
    std::complex<double> s = 0;
    for (std::size_t j = 0; j < p.size(); ++j) {
        const double angle = -2 * kPi * (kx * p.at(j, 0) + ky * p.at(j, 1));
        s += std::polar(1.0, angle);
    }
    return std::norm(s) / static_cast<double>(p.size());
}

PowerSpectrum white_noise_average(std::size_t m, int radius, int realisations) {
    std::vector<PowerSpectrum> spectra;
    for (int r = 0; r < realisations; ++r)
        spectra.push_back(power_spectrum(white_noise(m, 2, 1000 + r), {radius, true}));
    return average_spectra(spectra);
}

}  // namespace

TEST_CASE("power spectrum matches the term-by-term sum at every frequency, both signs") {
    const PointSet p = white_noise(37, 3, 7);
    const PowerSpectrum s = power_spectrum(p, {6, false});
    REQUIRE(s.width() == 13);
    REQUIRE(s.points == 37);
    for (int ky = -6; ky <= 6; ++ky)
        for (int kx = -6; kx <= 6; ++kx)
            CHECK(s.at(kx, ky) == Approx(direct_power(p, kx, ky)).margin(1e-9));
    CHECK(s.at(0, 0) == Approx(37.0));  // DC kept: |sum 1|^2 / m = m
}

TEST_CASE("power spectrum chunks long point sets without changing the result") {
    const PointSet p = white_noise(2500, 2, 11);  // more than one phasor-table chunk
    const PowerSpectrum s = power_spectrum(p, {3, true});
    CHECK(s.at(0, 0) == 0.0);
    for (int ky = -3; ky <= 3; ++ky)
        for (int kx = -3; kx <= 3; ++kx)
            if (kx || ky) CHECK(s.at(kx, ky) == Approx(direct_power(p, kx, ky)).epsilon(1e-9));
}

TEST_CASE("a regular grid has its peaks exactly at the lattice frequencies") {
    const int n = 16, m = n * n;
    const PowerSpectrum s = power_spectrum(test::regular_grid(n), {40, true});
    for (int ky = -40; ky <= 40; ++ky)
        for (int kx = -40; kx <= 40; ++kx) {
            const bool lattice = kx % n == 0 && ky % n == 0 && (kx || ky);
            if (lattice)
                CHECK(s.at(kx, ky) == Approx(m).epsilon(1e-9));
            else
                CHECK(s.at(kx, ky) < 1e-9);
        }
    // ... so its radial average peaks at ring n, which is frequency 1.0 in units of sqrt(m).
    const RadialAverage radial = radial_average(s);
    const auto peak =
        std::max_element(radial.power.begin(), radial.power.end()) - radial.power.begin();
    CHECK(radial.frequency[peak] == Approx(1.0));
    CHECK(low_frequency_power(s) < 1e-12);
}

TEST_CASE("white noise averages to 1 away from DC within the statistical error") {
    const int realisations = 10, radius = 32;
    const PowerSpectrum mean = white_noise_average(256, radius, realisations);
    const RadialAverage radial = radial_average(mean);
    REQUIRE(radial.power.size() == static_cast<std::size_t>(radius));
    double mean_anisotropy = 0;
    for (std::size_t r = 3; r < radial.power.size(); ++r) {
        // P(k) of white noise is exponential with mean and deviation 1; a ring holds about
        // pi r independent values (k and -k are equal), each averaged over the realisations.
        const double sigma = 1 / std::sqrt(realisations * kPi * (r + 1));
        CHECK(std::abs(radial.power[r] - 1) < 5 * sigma);
        mean_anisotropy += radial.anisotropy_db[r] / (radial.power.size() - 3);
    }
    // Ulichney's anisotropy: variance / mean^2 = 1 / N for the mean of N periodograms. One
    // ring's sample variance scatters by a dB or more, the mean over 29 rings by about 0.3.
    CHECK(mean_anisotropy == Approx(-10 * std::log10(realisations)).margin(1.0));
    CHECK(low_frequency_power(mean) == Approx(1.0).margin(0.1));
}

TEST_CASE("the power spectrum is invariant under toroidal translation") {
    const PointSet p = test::jittered_grid(20, 3);
    PointSet shifted = p;
    for (std::size_t i = 0; i < p.size(); ++i) {
        shifted.at(i, 0) = std::fmod(p.at(i, 0) + 0.3137, 1.0);
        shifted.at(i, 1) = std::fmod(p.at(i, 1) + 0.77, 1.0);
    }
    const PowerSpectrum a = power_spectrum(p, {30, true}), b = power_spectrum(shifted, {30, true});
    for (std::size_t k = 0; k < a.power.size(); ++k)
        CHECK(b.power[k] == Approx(a.power[k]).margin(1e-9));
}

TEST_CASE("low-frequency power separates white, jittered and regular sets") {
    std::vector<PowerSpectrum> jittered;
    for (unsigned seed = 0; seed < 10; ++seed)
        jittered.push_back(power_spectrum(test::jittered_grid(32, seed)));
    const double lfp = low_frequency_power(average_spectra(jittered));
    // Jittered sampling: P(k) = 1 - sinc^2(pi kx / 32) sinc^2(pi ky / 32) away from the lattice.
    CHECK(lfp > 0.15);
    CHECK(lfp < 0.3);
}

TEST_CASE("spectrum arguments and realisations are checked") {
    CHECK_THROWS_AS(power_spectrum(white_noise(10, 1, 1)), Error);
    CHECK_THROWS_AS(power_spectrum(PointSet(0, 2)), Error);
    // a radius outside 0..kMaxSpectrumRadius is refused, not taken for "automatic"
    CHECK_THROWS_AS(power_spectrum(white_noise(10, 2, 1), {-1, true}), Error);
    CHECK_THROWS_AS(power_spectrum(white_noise(10, 2, 1), {kMaxSpectrumRadius + 1, true}), Error);
    CHECK(power_spectrum(white_noise(10, 2, 1), {0, true}).radius == default_spectrum_radius(10));
    CHECK_THROWS_AS(average_spectra({}), Error);
    CHECK_THROWS_AS(average_spectra({power_spectrum(white_noise(10, 2, 1), {4, true}),
                                     power_spectrum(white_noise(10, 2, 2), {5, true})}),
                    Error);
    CHECK_THROWS_AS(low_frequency_power(power_spectrum(white_noise(4, 2, 1), {8, true})), Error);
    CHECK(default_spectrum_radius(4096) == 256);
    CHECK(default_spectrum_radius(4) == 16);
}

TEST_CASE("the BLAS and blocked matrix products agree") {
    const std::size_t depth = 300, rows = 37, cols = 70;
    std::mt19937 rng(5);
    std::uniform_real_distribution<double> u(-1, 1);
    std::vector<double> a(depth * rows), b(depth * cols), fast(rows * cols, 1.0),
        slow(rows * cols, 1.0);
    for (double& v : a) v = u(rng);
    for (double& v : b) v = u(rng);
    product_accumulate(a.data(), b.data(), fast.data(), depth, rows, cols);
    blocked_product_accumulate(a.data(), b.data(), slow.data(), depth, rows, cols);
    for (std::size_t r = 0; r < rows; r += 9)
        for (std::size_t c = 0; c < cols; c += 13) {
            double expect = 1.0;  // accumulates onto C
            for (std::size_t d = 0; d < depth; ++d) expect += a[d * rows + r] * b[d * cols + c];
            CHECK(slow[r * cols + c] == Approx(expect).epsilon(1e-12));
        }
    for (std::size_t k = 0; k < fast.size(); ++k) CHECK(fast[k] == Approx(slow[k]).epsilon(1e-12));
}

// Hidden (run by hand, see docs/analysis.md): a timing on a shared machine is no CI check.
TEST_CASE("a spectrum of 4096 points on 257 x 257 frequencies takes well under 100 ms",
          "[.][timing]") {
    const PointSet p = white_noise(4096, 2, 1);
    std::vector<double> ms;
    for (int rep = 0; rep < 7; ++rep) {
        const auto start = std::chrono::steady_clock::now();
        const PowerSpectrum s = power_spectrum(p, {128, true});
        ms.push_back(
            std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start)
                .count());
        REQUIRE(s.width() == 257);
    }
    std::sort(ms.begin(), ms.end());
    WARN("median " << ms[3] << " ms, best " << ms[0] << " ms ("
                   << (product_uses_blas() ? "OpenBLAS" : "blocked loops") << ")");
    CHECK(ms[3] < 100);
}
