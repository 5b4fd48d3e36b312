#include <cmath>
#include <random>

#include "core/analysis/discrepancy.h"
#include "core/analysis/sliced_wasserstein.h"
#include "tests/analysis_fixtures.h"
#include "tests/catch.h"

using namespace fsot;

namespace {

// Fraction of the points inside the wrapped interval from lo to hi (lo > hi wraps round 1).
bool in_wrapped(double x, double lo, double hi) {
    return lo <= hi ? (x >= lo && x < hi) : (x >= lo || x < hi);
}
double wrapped_length(double lo, double hi) { return lo <= hi ? hi - lo : 1 - lo + hi; }

// The box from a to the cube corner nearest to it, per coordinate.
bool in_centred(double x, double a) { return a < 0.5 ? x < a : x >= a; }
double centred_length(double a) { return a < 0.5 ? a : 1 - a; }

// Wrap-around discrepancy of 2D points from its definition: the mean squared local discrepancy
// over wrapped boxes, for each of the coordinate subsets {x}, {y}, {x, y}; Monte-Carlo over the
// box corners (the 4D integral), with a fixed seed.
double brute_wraparound_squared(const PointSet& p) {
    std::mt19937_64 rng(12);
    std::uniform_real_distribution<double> u(0, 1);
    const int samples = 2000000;
    double sum = 0;
    for (int s = 0; s < samples; ++s) {
        const double x0 = u(rng), x1 = u(rng), y0 = u(rng), y1 = u(rng);
        double in_x = 0, in_y = 0, in_xy = 0;
        for (std::size_t i = 0; i < p.size(); ++i) {
            const bool a = in_wrapped(p.at(i, 0), x0, x1), b = in_wrapped(p.at(i, 1), y0, y1);
            in_x += a;
            in_y += b;
            in_xy += a && b;
        }
        const double m = p.size(), lx = wrapped_length(x0, x1), ly = wrapped_length(y0, y1);
        sum += std::pow(in_x / m - lx, 2) + std::pow(in_y / m - ly, 2) +
               std::pow(in_xy / m - lx * ly, 2);
    }
    return sum / samples;
}

// Centred discrepancy of 2D points from its definition, by the midpoint rule on a fine grid.
double brute_centred_squared(const PointSet& p) {
    const int steps = 1000;
    const double m = p.size();
    double one_d = 0, two_d = 0;
    std::vector<char> inside_x(p.size());
    for (int i = 0; i < steps; ++i) {
        const double a = (i + 0.5) / steps;
        double count_x = 0, count_y = 0;
        for (std::size_t k = 0; k < p.size(); ++k) {
            count_x += in_centred(p.at(k, 0), a);
            count_y += in_centred(p.at(k, 1), a);
        }
        one_d += std::pow(count_x / m - centred_length(a), 2) +
                 std::pow(count_y / m - centred_length(a), 2);
        for (int j = 0; j < steps; ++j) {
            const double b = (j + 0.5) / steps;
            double count = 0;
            for (std::size_t k = 0; k < p.size(); ++k)
                count += in_centred(p.at(k, 0), a) && in_centred(p.at(k, 1), b);
            two_d += std::pow(count / m - centred_length(a) * centred_length(b), 2);
        }
    }
    return one_d / steps + two_d / (double(steps) * steps);
}

}  // namespace

TEST_CASE("a single point has the textbook discrepancies") {
    PointSet p(1, 1);
    p.at(0, 0) = 0.5;
    CHECK(std::pow(wraparound_l2_discrepancy(p), 2) == Approx(1.0 / 6));  // -4/3 + 3/2
    CHECK(std::pow(centred_l2_discrepancy(p), 2) == Approx(1.0 / 12));    // 13/12 - 2 + 1
}

TEST_CASE("discrepancies agree with their definitions on small sets") {
    const PointSet p = white_noise(6, 2, 31);
    CHECK(std::pow(centred_l2_discrepancy(p), 2) == Approx(brute_centred_squared(p)).epsilon(0.01));
    CHECK(std::pow(wraparound_l2_discrepancy(p), 2) ==
          Approx(brute_wraparound_squared(p)).epsilon(0.01));
}

TEST_CASE("wrap-around discrepancy is invariant under toroidal translation, centred is not") {
    const PointSet p = white_noise(40, 2, 8);
    PointSet shifted = p;
    for (double& x : shifted.coords) x = std::fmod(x + 0.37, 1.0);
    CHECK(wraparound_l2_discrepancy(shifted) ==
          Approx(wraparound_l2_discrepancy(p)).epsilon(1e-12));
    CHECK(std::abs(centred_l2_discrepancy(shifted) - centred_l2_discrepancy(p)) > 1e-4);
}

TEST_CASE("stratified sets have lower discrepancy than white noise") {
    const PointSet jittered = test::jittered_grid(16, 2), white = white_noise(256, 2, 2);
    CHECK(wraparound_l2_discrepancy(jittered) < 0.5 * wraparound_l2_discrepancy(white));
    CHECK(centred_l2_discrepancy(jittered) < 0.5 * centred_l2_discrepancy(white));
}

TEST_CASE("in 1D the centred discrepancy equals the W2 distance to the uniform measure") {
    // Both are integral (F_m - F)^2 in one dimension for the uniform F: two independent closed
    // forms (Hickernell's pair sum and the exact quantile bins) must give the same number.
    for (unsigned seed : {1u, 2u, 3u}) {
        const PointSet p = white_noise(50 * seed, 1, seed);
        CHECK(centred_l2_discrepancy(p) ==
              Approx(std::sqrt(sliced_wasserstein_squared(p, ProjectedTarget::uniform(1))))
                  .epsilon(1e-9));
    }
}
