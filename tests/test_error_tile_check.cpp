// The error-tile check (core/analysis/error_tile_check.h): the test integrands rendered with a
// tile and with white noise, as core/analysis/error_tile.h measures them, on a short real run.
#include <cmath>

#include "core/analysis/error_tile.h"
#include "core/analysis/error_tile_check.h"
#include "core/analysis/integrands.h"
#include "core/optimizer.h"
#include "core/presets.h"
#include "tests/catch.h"

using namespace fsot;

namespace {

// A 32 x 32 tile of the error-tile-64 preset's kernel.
Scene small_tile() {
    Scene s = make_preset("error-tile-64");
    s.points.tile = 32;
    s.points.count = 32 * 32;
    s.optimizer.projections = 32 * 32 / 2;
    s.optimizer.threads = 1;
    s.validate();
    return s;
}

double rms(const std::vector<double>& v) {
    double sum = 0;
    for (double x : v) sum += x * x;
    return std::sqrt(sum / double(v.size()));
}

}  // namespace

TEST_CASE(
    "error-tile check: the edge at 1 spp errs by +-1/2 per pixel; the images are error_tile.h's") {
    const Scene s = small_tile();
    const PointSet white = white_noise(s.points.count, 2, s.optimizer.seed);
    const PointSet tile = white_noise(s.points.count, 2, 99);
    const ErrorTileCheck c = error_tile_check(s, tile, white, TestIntegrand::Edge, 16);
    REQUIRE(c.tile.error.size() == 32u * 32u);
    // a line through the centre halves the square: each pixel's one sample is in (1/2) or out
    // (-1/2)
    for (double e : c.tile.error) CHECK(std::abs(std::abs(e) - 0.5) < 1e-12);
    CHECK(c.tile.perceived == perceived_error_image(s, c.tile.error));
    CHECK(c.tile.perceived_rms == Approx(rms(c.tile.perceived)));
    CHECK(c.white_noise.error == render_test_integrand(s, white, TestIntegrand::Edge).error);
    // the spectrum and measures over random integrands are error_tile_quality's, bit for bit
    ErrorTileOptions o;
    o.integrands = 16;
    const ErrorTileQuality q = error_tile_quality(s, tile, o);
    CHECK(c.quality.spectrum == q.spectrum);
    CHECK(c.quality.low_frequency_power == q.low_frequency_power);
    CHECK(c.quality.perceived_rms == q.perceived_rms);

    // the Gaussian bump: pixel (3, 5) holds f at its sample minus the integral
    const ErrorTileCheck g = error_tile_check(s, tile, white, TestIntegrand::Gaussian, 16);
    const double* x = tile.point(5 * 32 + 3);
    const double r2 = (x[0] - 0.5) * (x[0] - 0.5) + (x[1] - 0.5) * (x[1] - 0.5);
    GaussianIntegrand bump;
    bump.centre = {0.5, 0.5};
    bump.sigma = 0.25;
    CHECK(g.tile.error[5 * 32 + 3] == Approx(std::exp(-r2 / (2 * 0.25 * 0.25)) - bump.integral()));
}

TEST_CASE(
    "error-tile check: an optimised tile's error is blue and its perceived error far below white "
    "noise's") {
    Scene s = small_tile();
    const PointSet white = white_noise(s.points.count, 2, s.optimizer.seed);
    auto opt = make_cpu_optimizer(s);  // starts from the same white noise
    CHECK(opt->points().coords == white.coords);
    opt->step(300);
    for (TestIntegrand f : {TestIntegrand::Edge, TestIntegrand::Gaussian}) {
        INFO(to_string(f));
        const ErrorTileCheck c = error_tile_check(s, opt->points(), white, f, 64);
        CHECK(c.tile.perceived_rms < 0.6 * c.white_noise.perceived_rms);
        CHECK(c.quality.low_frequency_power < 0.25);  // white noise: 1
        CHECK(c.quality.perceived_rms < 0.7);
    }
    // white noise against itself: the same images, and its measures near white noise's 1
    const ErrorTileCheck w = error_tile_check(s, white, white, TestIntegrand::Edge, 64);
    CHECK(w.tile.perceived == w.white_noise.perceived);
    CHECK(w.quality.low_frequency_power == Approx(1.0).margin(0.3));
}

TEST_CASE("error-tile check: refuses scenes that are no error tile and points that do not fit") {
    const Scene s = make_preset("two-class");
    const PointSet p = white_noise(s.points.count, 2, 1);
    CHECK_THROWS_WITH(
        error_tile_check(s, p, p, TestIntegrand::Edge, 8),
        "error tile: the scene has no pixel coordinates (points.coordinate \"pixel\")");
    const Scene t = small_tile();
    CHECK_THROWS_WITH(error_tile_check(t, white_noise(10, 2, 1), white_noise(t.points.count, 2, 1),
                                       TestIntegrand::Edge, 8),
                      "error tile: 10 points of dimension 2, the scene has 1024 of dimension 2");
}
