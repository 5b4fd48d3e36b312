#include <cmath>

#include "core/analysis/integrands.h"
#include "core/analysis/integration_error.h"
#include "tests/analysis_fixtures.h"
#include "tests/catch.h"

using namespace fsot;

namespace {

// Integral over the unit square by the midpoint rule on a fine grid.
template <class F>
double grid_integral(const F& f, int steps = 1000) {
    double sum = 0, x[2];
    for (int j = 0; j < steps; ++j)
        for (int i = 0; i < steps; ++i) {
            x[0] = (i + 0.5) / steps;
            x[1] = (j + 0.5) / steps;
            sum += f(x);
        }
    return sum / (double(steps) * steps);
}

}  // namespace

TEST_CASE("integrands' exact integrals match numerical integration") {
    for (std::uint64_t j = 0; j < 5; ++j) {
        const GaussianIntegrand g = GaussianIntegrand::draw(2, 3, j);
        CHECK(g.integral() == Approx(grid_integral(g)).epsilon(1e-5));
        const HeavisideIntegrand h = HeavisideIntegrand::draw(2, 3, j);
        CHECK(h.integral() == Approx(grid_integral(h)).margin(2e-3));
    }
    // The 1D Heaviside is a step: its integral is the length on the positive side.
    const HeavisideIntegrand h1 = HeavisideIntegrand::draw(1, 3, 0);
    CHECK(h1.integral() == Approx(h1.normal[0] > 0 ? 1 - h1.point[0] : h1.point[0]));
}

TEST_CASE("integration error is the mean squared error over the integrands") {
    const PointSet p = white_noise(30, 2, 5);
    const IntegrationOptions options{16, 99};
    double gaussian = 0, heaviside = 0;
    for (int j = 0; j < 16; ++j) {
        const GaussianIntegrand g = GaussianIntegrand::draw(2, 99, j);
        const HeavisideIntegrand h = HeavisideIntegrand::draw(2, 99, j);
        double sg = 0, sh = 0;
        for (std::size_t i = 0; i < p.size(); ++i) {
            sg += g(p.point(i));
            sh += h(p.point(i));
        }
        gaussian += std::pow(sg / 30 - grid_integral(g, 400), 2) / 16;
        heaviside += std::pow(sh / 30 - grid_integral(h, 400), 2) / 16;
    }
    const IntegrationError e = integration_error(p, options);
    CHECK(e.gaussian_mse == Approx(gaussian).epsilon(1e-3));
    CHECK(e.heaviside_mse == Approx(heaviside).epsilon(0.02));
}

TEST_CASE("white noise has the Monte-Carlo variance, jittered sampling less") {
    // E[MSE] of m uniform points = mean over integrands of Var f / m, with
    // Var f = integral(f^2) - integral(f)^2; f^2 is a Gaussian of sigma / sqrt 2, or f itself.
    const int m = 64, realisations = 200;
    const IntegrationOptions options{64, 7};
    double expect_g = 0, expect_h = 0;
    for (int j = 0; j < options.integrands; ++j) {
        GaussianIntegrand g = GaussianIntegrand::draw(2, options.seed, j);
        const double mean = g.integral();
        g.sigma /= std::sqrt(2.0);
        expect_g += (g.integral() - mean * mean) / m / options.integrands;
        const double h = HeavisideIntegrand::draw(2, options.seed, j).integral();
        expect_h += h * (1 - h) / m / options.integrands;
    }
    double white_g = 0, white_h = 0;
    for (int r = 0; r < realisations; ++r) {
        const IntegrationError e = integration_error(white_noise(m, 2, 500 + r), options);
        white_g += e.gaussian_mse / realisations;
        white_h += e.heaviside_mse / realisations;
    }
    CHECK(white_g == Approx(expect_g).epsilon(0.15));
    CHECK(white_h == Approx(expect_h).epsilon(0.15));
    const IntegrationError jittered = integration_error(test::jittered_grid(8, 1), options);
    CHECK(jittered.gaussian_mse < 0.2 * expect_g);
    CHECK(jittered.heaviside_mse < 0.5 * expect_h);
}

TEST_CASE("the progressive curve holds the error of every prefix") {
    const PointSet p = white_noise(50, 2, 6);
    const IntegrationOptions options{20, 4};
    const ProgressiveError curve = progressive_integration_error(p, options);
    REQUIRE(curve.gaussian_mse.size() == 50);
    for (std::size_t k : {1, 17, 50}) {
        PointSet prefix = p;
        prefix.coords.resize(k * 2);
        const IntegrationError e = integration_error(prefix, options);
        CHECK(curve.gaussian_mse[k - 1] == Approx(e.gaussian_mse).epsilon(1e-12));
        CHECK(curve.heaviside_mse[k - 1] == Approx(e.heaviside_mse).epsilon(1e-12));
    }
}
