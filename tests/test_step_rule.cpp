// The bounded step rule (core/optimizer/point_step.h): what it computes, that it never collapses
// the set whatever the step size, and that peaked targets end with the points on the target.
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <functional>

#include "core/analysis/face_rows.h"
#include "core/analysis/power_spectrum.h"
#include "core/analysis/spectral_peak.h"
#include "core/optimizer.h"
#include "core/optimizer/point_step.h"
#include "core/optimizer/threshold_growth.h"
#include "core/presets.h"
#include "tests/catch.h"
#include "tests/point_set_health.h"
#include "tests/uniform_test_scene.h"

using namespace fsot;
using namespace fsot::test;

namespace {

// A W x W greyscale PGM with value v(col, row) in 0..255 (row 0 at the top, at y = 1).
std::string write_pgm(const std::string& name, int W, const std::function<int(int, int)>& v) {
    std::string path = "/tmp/fsot_step_" + std::to_string(::getpid()) + "_" + name + ".pgm";
    std::ofstream out(path, std::ios::binary);
    out << "P5\n" << W << " " << W << "\n255\n";
    for (int r = 0; r < W; ++r)
        for (int c = 0; c < W; ++c) out.put(static_cast<char>(v(c, r)));
    return path;
}

Scene image_scene(const TargetSpec& target, std::size_t n) {
    Scene s = uniform_test_scene(n, 2);
    s.classes[0].target = target;
    s.optimizer.projections = 32;
    s.optimizer.iterations = 128;
    return s;
}

// Pixel (col, row) of a W x W image that x falls in.
std::pair<int, int> pixel_of(const double* x, int W) {
    const int c = std::min(W - 1, static_cast<int>(x[0] * W));
    const int r = std::min(W - 1, static_cast<int>((1 - x[1]) * W));
    return {c, r};
}

double union_lfp(const PointSet& p) { return low_frequency_power(power_spectrum(p)); }

}  // namespace

TEST_CASE("subclass growth: thresholds from the top 1/16 of their range, opening to all of it") {
    CHECK(threshold_share(0, 1000, 0.5) == Approx(kGrowthStart));
    CHECK(threshold_share(250, 1000, 0.5) == Approx(0.25));  // geometric: half-way is 1/4
    CHECK(threshold_share(500, 1000, 0.5) == 1.0);
    CHECK(threshold_share(5000, 1000, 0.5) == 1.0);  // the studio runs on
    CHECK(threshold_share(0, 1000, 0.0) == 1.0);     // off
    CHECK(threshold_share(0, 0, 0.5) == 1.0);
    for (double u : {0.0, 0.3, 0.999}) {
        INFO("u " << u);
        CHECK(grown_threshold(u, 1.0) == u);  // scenes without growth draw what they drew
        const double z = grown_threshold(u, 0.25);
        CHECK(z >= 0.75);
        CHECK(z < 1.0);
        CHECK(z == Approx(0.75 + 0.25 * u));
    }
}

TEST_CASE("anneal factor: 1, then down to kAnnealFloor over the last fraction, then flat") {
    CHECK(anneal_factor(0, 1000, 0.4) == 1.0);
    CHECK(anneal_factor(600, 1000, 0.4) == 1.0);
    CHECK(anneal_factor(800, 1000, 0.4) == Approx(std::sqrt(kAnnealFloor)));
    CHECK(anneal_factor(1000, 1000, 0.4) == Approx(kAnnealFloor));
    CHECK(anneal_factor(5000, 1000, 0.4) == Approx(kAnnealFloor));  // the studio runs on
    CHECK(anneal_factor(999, 1000, 0.0) == 1.0);
    CHECK(anneal_factor(7, 0, 0.4) == 1.0);
    double last = 2;
    for (int t = 0; t <= 100; ++t) {
        const double f = anneal_factor(t, 100, 0.5);
        CHECK(f <= last);
        last = f;
    }
}

TEST_CASE("bounded rule without momentum is a Newton step: 1D points land on their quantiles") {
    // In 1D every projection is the axis, so the normalised direction is b - x exactly: one step
    // of eta = 1 puts each point on its bin mean, except that the spacing bound lets it move at
    // most 4 / n per iteration from white noise.
    Scene s = uniform_test_scene(64, 1);
    s.optimizer.projections = 4;
    s.optimizer.momentum = 0;
    s.optimizer.anneal = 0;
    auto opt = make_cpu_optimizer(s);
    opt->step(20);
    std::vector<double> x = opt->points().coords;
    std::sort(x.begin(), x.end());
    for (std::size_t i = 0; i < x.size(); ++i) CHECK(x[i] == Approx((i + 0.5) / 64).margin(1e-12));
}

TEST_CASE("bounded rule: no point moves more than kSpacingBound spacings in one iteration") {
    Scene s = uniform_test_scene(1024, 2);
    s.optimizer.step_size = kMaxStepSize;
    auto opt = make_cpu_optimizer(s);
    const PointSet before = opt->points();
    opt->step(1);
    const PointSet after = opt->points();
    const double bound = kSpacingBound / std::sqrt(1024.0);  // every projection keeps all n points
    double largest = 0;
    for (std::size_t i = 0; i < before.size(); ++i)
        largest = std::max(largest, std::hypot(after.at(i, 0) - before.at(i, 0),
                                               after.at(i, 1) - before.at(i, 1)));
    CHECK(largest <= bound * (1 + 1e-12));
    CHECK(largest > 0.5 * bound);  // the bound was reached: a step of 100 asks for far more
}

TEST_CASE("bounded rule: step sizes from 1e-6 to the maximum never collapse the set") {
    for (Boundary b : {Boundary::Bounded, Boundary::Toroidal})
        for (double eta : {1e-6, 0.01, 1.0, 10.0, kMaxStepSize}) {
            Scene s = make_preset("two-class");
            s.domain.boundary = b;
            s.optimizer.projections = 64;
            s.optimizer.iterations = 100;
            s.optimizer.step_size = eta;
            auto opt = make_cpu_optimizer(s);
            const PointSet start = opt->points();
            opt->step(100);
            const PointSet p = opt->points();
            const PointSetHealth h = point_set_health(p);
            INFO(to_string(b) << ", step " << eta << ": " << h);
            CHECK(h.healthy(1));
            if (eta >= 1) {
                const double lfp = union_lfp(p);
                INFO("union low-frequency power " << lfp);
                // White noise: 1. These short runs (100 x 64) reach 0.03 at step 1; larger steps
                // cost quality in them (0.03 to 0.13 at 10 and 100) but leave the set spread.
                CHECK(lfp < 0.2);
            } else if (eta < 1e-3) {
                double moved = 0;
                for (std::size_t i = 0; i < p.coords.size(); ++i)
                    moved = std::max(moved, std::abs(p.coords[i] - start.coords[i]));
                CHECK(moved < 1e-3);
            }
        }
}

TEST_CASE(
    "bounded rule: the two-class preset stays irregular, with no lattice grown from the faces") {
    // Without the thermal jitter the preset's union froze into rows along every face and square
    // rings inside: spectral peak 33 (seeds 21 and 22: 29 and 43), where irregular sets read 11
    // to 16 (docs/algorithm.md "The bounded rule and the lattice"); with it 19 (15 and 21). The
    // jitter alone left rows along the faces (face_rows 35 to 56 on 3 seeds, irregular sets 1
    // to 4); the preset's axis projections (kFaceAxisProbability) spread them: 1 to 8.
    Scene s = make_preset("two-class");
    s.optimizer.threads = 2;
    auto opt = make_cpu_optimizer(s);
    opt->step(s.optimizer.iterations);
    const PointSet p = opt->points();
    const PowerSpectrum spectrum = power_spectrum(p);
    const double peak = spectral_peak(spectrum), lfp = low_frequency_power(spectrum);
    const double rows = face_rows(p);
    INFO("union: spectral peak " << peak << ", low-frequency power " << lfp << ", face rows "
                                 << rows);
    CHECK(peak < 25);
    CHECK(rows < 15);
    CHECK(lfp < 0.004);  // and still blue: 0.0029 (0.0023 as a lattice)
}

TEST_CASE("bounded rule: peaked targets end with the points on the target, not on corners") {
    const int W = 128;
    SECTION("two one-pixel dots") {
        auto dot = [](int c, int r) { return (c == 32 && r == 32) || (c == 96 && r == 96); };
        const std::string path =
            write_pgm("dots", W, [&](int c, int r) { return dot(c, r) ? 255 : 0; });
        for (double eta : {1.0, kMaxStepSize}) {
            Scene s = image_scene(TargetSpec::image(path), 512);
            s.optimizer.step_size = eta;
            auto opt = make_cpu_optimizer(s);
            opt->step(s.optimizer.iterations);
            const PointSet p = opt->points();
            std::size_t near = 0;
            for (std::size_t i = 0; i < p.size(); ++i) {
                auto [c, r] = pixel_of(p.point(i), W);
                near += std::min(std::max(std::abs(c - 32), std::abs(r - 32)),
                                 std::max(std::abs(c - 96), std::abs(r - 96))) <= 2;
            }
            const PointSetHealth h = point_set_health(p);
            INFO("step " << eta << ": " << near << " of 512 within 2 pixels of a dot; " << h);
            CHECK(h.at_corners == 0);
            CHECK(h.on_faces == 0);
            CHECK(near >= 507);  // (the old SGD rule: 965 of 1024 on the corners)
        }
        std::remove(path.c_str());
    }
    SECTION("one pixel") {
        const std::string path =
            write_pgm("pixel", W, [](int c, int r) { return c == 50 && r == 77 ? 255 : 0; });
        auto opt = make_cpu_optimizer(image_scene(TargetSpec::image(path), 256));
        opt->step(128);
        const PointSet p = opt->points();
        std::size_t on = 0;
        for (std::size_t i = 0; i < p.size(); ++i) {
            auto [c, r] = pixel_of(p.point(i), W);
            on += std::abs(c - 50) <= 1 && std::abs(r - 77) <= 1;
        }
        INFO(on << " of 256 within a pixel of the target pixel; " << point_set_health(p));
        CHECK(on == 256);
        CHECK(point_set_health(p).on_faces == 0);
        std::remove(path.c_str());
    }
    SECTION("gamma 200: the mass sits in the brightest pixels of a smooth image") {
        // v = 255 - 2 * Chebyshev distance from (40, 90): v^200 keeps almost all mass within a
        // few pixels of the peak ((245/255)^200 = 3e-4 of the peak's density).
        const std::string path = write_pgm("peak", W, [](int c, int r) {
            return std::max(0, 255 - 2 * std::max(std::abs(c - 40), std::abs(r - 90)));
        });
        auto opt = make_cpu_optimizer(
            image_scene(TargetSpec::image(path, ImageChannel::Luminance, false, 200), 1024));
        opt->step(128);
        const PointSet p = opt->points();
        std::size_t bright = 0;
        for (std::size_t i = 0; i < p.size(); ++i) {
            auto [c, r] = pixel_of(p.point(i), W);
            bright += 255 - 2 * std::max(std::abs(c - 40), std::abs(r - 90)) >= 245;
        }
        const PointSetHealth h = point_set_health(p);
        INFO(bright << " of 1024 in pixels of value >= 245; " << h);
        CHECK(h.healthy(1));
        CHECK(bright >= 1014);
        std::remove(path.c_str());
    }
}

TEST_CASE("the sgd rule stays selectable and is the old update: x + eta * mean offset") {
    // Two runs of one iteration, eta = 1 and eta = 0.5: SGD's displacement is linear in eta.
    Scene s = uniform_test_scene(256, 2);
    s.optimizer.rule = StepRule::Sgd;
    auto a = make_cpu_optimizer(s);
    const PointSet start = a->points();
    a->step(1);
    s.optimizer.step_size = 0.5;
    auto b = make_cpu_optimizer(s);
    b->step(1);
    const PointSet pa = a->points(), pb = b->points();
    for (std::size_t i = 0; i < start.coords.size(); ++i) {
        const double da = pa.coords[i] - start.coords[i], db = pb.coords[i] - start.coords[i];
        if (pa.coords[i] > 0 && pa.coords[i] < 1) CHECK(db == Approx(0.5 * da).margin(1e-15));
    }
}

TEST_CASE("bounded rule: the thermal jitter is in the whole set's spacing, not the point's") {
    // A point with no offsets moves by its jitter alone: a Gaussian of kThermalJitter times
    // n^(-1/d) at the full step, whatever the spacing h_i of its subsets (here 5 times larger,
    // as a small class's would be).
    Scene s = make_preset("two-class");
    const PointStepRule rule = point_step_rule(s);
    REQUIRE(rule.thermal_jitter);
    REQUIRE(rule.jitter_spacing == Approx(1.0 / 32));  // 1024 points in the square
    const double D[2] = {0, 0};
    double sum2 = 0;
    const int draws = 4000;
    for (int i = 0; i < draws; ++i) {
        double x[2] = {0.5, 0.5}, velocity[2] = {0, 0}, back_offs = 0;
        double adam_m[2] = {0, 0}, adam_v[2] = {0, 0};  // unused by the bounded rule
        PointState state;
        state.adam_m = adam_m;
        state.adam_v = adam_v;
        state.velocity = velocity;
        state.back_offs = &back_offs;
        state.weight = 1;
        state.spacing = 5.0 / 32;  // h_i: the weighted mean of the subsets' spacings
        state.index = static_cast<std::uint64_t>(i);
        sum2 += step_point(rule, 2, D, x, state);
    }
    const double rms = std::sqrt(sum2 / draws), expected = kThermalJitter / 32;
    INFO("rms displacement " << rms << ", expected " << expected);
    CHECK(rms == Approx(expected).epsilon(0.05));
}
