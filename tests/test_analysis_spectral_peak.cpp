#include <algorithm>
#include <cmath>
#include <random>

#include "core/analysis/power_spectrum.h"
#include "core/analysis/spectral_peak.h"
#include "core/error.h"
#include "core/numbers.h"
#include "tests/analysis_fixtures.h"
#include "tests/catch.h"

using namespace fsot;

namespace {

// The hexagonal lattice of m points per unit area, turned by `angle` (radians) about the
// square's centre, cut to the unit square: its peaks fall between the integer frequencies.
PointSet hexagonal_lattice(std::size_t m, double angle) {
    const double a = std::sqrt(2 / (std::sqrt(3.0) * m));  // the spacing
    const double c = std::cos(angle), s = std::sin(angle);
    std::vector<double> coords;
    const int reach = static_cast<int>(1 / a) + 2;
    for (int j = -reach; j <= reach; ++j)
        for (int i = -reach; i <= reach; ++i) {
            const double u = (i + 0.5 * j) * a, v = j * a * std::sqrt(3.0) / 2;
            const double x = 0.5 + c * u - s * v, y = 0.5 + s * u + c * v;
            if (x >= 0 && x < 1 && y >= 0 && y < 1) {
                coords.push_back(x);
                coords.push_back(y);
            }
        }
    PointSet p(coords.size() / 2, 2);
    p.coords = coords;
    return p;
}

// Dart throwing: uniform candidates, kept when no kept point lies within `radius` hexagonal
// spacings; a classic irregular blue-noise set (Poisson disk).
PointSet dart_throwing(std::size_t m, double radius, unsigned seed) {
    std::mt19937_64 rng(seed);
    std::uniform_real_distribution<double> u(0.0, 1.0);
    const double r = radius * std::sqrt(2 / (std::sqrt(3.0) * m));
    PointSet p(m, 2);
    std::size_t kept = 0;
    while (kept < m) {
        const double x = u(rng), y = u(rng);
        bool free = true;
        for (std::size_t i = 0; i < kept && free; ++i)
            free = std::hypot(p.at(i, 0) - x, p.at(i, 1) - y) >= r;
        if (!free) continue;
        p.at(kept, 0) = x;
        p.at(kept, 1) = y;
        ++kept;
    }
    return p;
}

double peak_of(const PointSet& p) { return spectral_peak(power_spectrum(p)); }

}  // namespace

// 1024 points at the default radius 128: about 25,000 independent frequencies above 16, so an
// irregular set's peak is near ln(25000) + 0.58 = 10.7.
TEST_CASE("spectral peak: lattices score high, white noise and blue noise near ln N") {
    const double white = peak_of(white_noise(1024, 2, 3));
    CHECK(white > 8);
    CHECK(white < 16);
    const double blue = peak_of(dart_throwing(1024, 0.75, 4));  // NN >= 0.75 hexagonal spacings
    CHECK(blue > 8);
    CHECK(blue < 16);
    CHECK(peak_of(test::jittered_grid(32, 5)) < 16);  // a point per cell: not a lattice
    CHECK(peak_of(test::perturbed_grid(32, 0.1, 6)) > 50);
    CHECK(peak_of(test::perturbed_grid(32, 0.2, 7)) > 20);
    const PointSet hexagonal = hexagonal_lattice(1024, 0.17);
    REQUIRE(hexagonal.size() > 1000);
    CHECK(peak_of(hexagonal) > 50);
}

TEST_CASE("spectral peak: a perfect grid puts its rings' power into its lattice frequencies") {
    // 16 x 16 points: P = m = 256 at the multiples of 16, 0 elsewhere. Off the axes, (16, 16)
    // and (16, 32) lie within the radius 40: 4 and 8 peaks in rings 23 and 36 of about 2 pi r
    // frequencies each; the measure is 256 over the smaller of those rings' means.
    const PowerSpectrum s = power_spectrum(test::regular_grid(16), {40, true});
    const RadialAverage rings = radial_average(s);
    const double expected = std::max(256 / rings.power[23 - 1], 256 / rings.power[36 - 1]);
    CHECK(spectral_peak(s) == Approx(expected).epsilon(1e-9));
    CHECK(spectral_peak(s) > 25);
}

TEST_CASE("spectral peak: averaging realisations lowers an irregular set's peak, not a lattice's") {
    std::vector<PowerSpectrum> white, lattice;
    for (unsigned seed = 0; seed < 8; ++seed) {
        white.push_back(power_spectrum(white_noise(1024, 2, 100 + seed)));
        lattice.push_back(power_spectrum(test::perturbed_grid(32, 0.1, 200 + seed)));
    }
    CHECK(spectral_peak(average_spectra(white)) < 4);
    CHECK(spectral_peak(average_spectra(lattice)) > 50);
}

TEST_CASE("spectral peak: a spectrum below the band is refused") {
    CHECK_THROWS_AS(spectral_peak(power_spectrum(white_noise(4, 2, 1), {8, true})), Error);
    CHECK_THROWS_AS(spectral_peak(power_spectrum(white_noise(1024, 2, 1), {15, true})), Error);
}
