#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <cmath>
#include <filesystem>

#include "core/analysis/scene_loss.h"
#include "core/analysis/sliced_wasserstein.h"
#include "core/error.h"
#include "core/image.h"
#include "tests/analysis_fixtures.h"
#include "tests/catch.h"

using namespace fsot;

namespace {

// Quantile of a U1 + b U2 (a, b >= 0) by bisection on its CDF, written from the convolution
// of two boxes rather than the closed-form quantile integral the library uses.
double trapezoid_quantile(double a, double b, double u) {
    auto cdf = [&](double s) {
        if (a == 0 || b == 0) return std::clamp(s / (a + b), 0.0, 1.0);
        // P(a U1 + b U2 <= s) = mean over U1 of clamp((s - a U1) / b, 0, 1), exactly
        // integrated over the pieces where the clamp is linear.
        const double lo = std::clamp((s - b) / a, 0.0, 1.0), hi = std::clamp(s / a, 0.0, 1.0);
        const double linear = (s * (hi - lo) - 0.5 * a * (hi * hi - lo * lo)) / b;
        return lo + linear;
    };
    double lo = 0, hi = a + b;
    for (int it = 0; it < 100; ++it) {
        const double mid = 0.5 * (lo + hi);
        (cdf(mid) < u ? lo : hi) = mid;
    }
    return 0.5 * (lo + hi);
}

// W2^2 between the sorted projections and theta . U[0,1]^2 by the midpoint rule over u.
double reference_w2_squared(const PointSet& p, const double* theta) {
    std::vector<double> proj;
    for (std::size_t i = 0; i < p.size(); ++i)
        proj.push_back(theta[0] * p.at(i, 0) + theta[1] * p.at(i, 1));
    std::sort(proj.begin(), proj.end());
    const double offset = std::min(theta[0], 0.0) + std::min(theta[1], 0.0);
    const std::size_t m = proj.size(), per_bin = 400, steps = m * per_bin;
    double sum = 0;
    for (std::size_t s = 0; s < steps; ++s) {
        const double u = (s + 0.5) / steps;
        const double q = offset + trapezoid_quantile(std::abs(theta[0]), std::abs(theta[1]), u);
        const double d = proj[s / per_bin] - q;
        sum += d * d;
    }
    return sum / steps;
}

}  // namespace

TEST_CASE("SW2 of points at the exact quantiles of the unit interval is the bin floor") {
    const std::size_t m = 100;
    PointSet p(m, 1);
    for (std::size_t j = 0; j < m; ++j) p.at(j, 0) = (j + 0.5) / m;
    const ProjectedTarget uniform = ProjectedTarget::uniform(1);
    // Only the spread of the uniform quantile within each bin remains: 1 / (12 m^2).
    CHECK(sliced_wasserstein_squared(p, uniform) == Approx(1.0 / (12.0 * m * m)).epsilon(1e-9));
    // Moving every point by delta adds delta^2.
    for (double& x : p.coords) x -= 0.003;
    CHECK(sliced_wasserstein_squared(p, uniform) ==
          Approx(1.0 / (12.0 * m * m) + 0.003 * 0.003).epsilon(1e-9));
}

TEST_CASE("SW2 of points all at the centre is the variance of the projected cube") {
    // Every unit direction projects the cube with variance sum theta_k^2 / 12 = 1 / 12.
    for (int dim : {1, 2, 3, 5}) {
        PointSet p(50, dim);
        for (double& x : p.coords) x = 0.5;
        for (int directions : {1, 7, 64})
            CHECK(
                sliced_wasserstein_squared(p, ProjectedTarget::uniform(dim), {directions, false}) ==
                Approx(1.0 / 12).epsilon(1e-9));
    }
}

TEST_CASE("SW2 matches a numerical W2 on each stratified direction") {
    const PointSet p = white_noise(12, 2, 77);
    const int count = 3;
    const std::vector<double> theta = stratified_directions(2, count);
    double reference = 0;
    for (int l = 0; l < count; ++l)
        reference += reference_w2_squared(p, theta.data() + 2 * l) / count;
    CHECK(sliced_wasserstein_squared(p, ProjectedTarget::uniform(2), {count, false}) ==
          Approx(reference).epsilon(1e-4));
}

TEST_CASE("SW2 to dense samples of the square approaches the exact distance") {
    const PointSet p = test::jittered_grid(16, 4);
    const double exact = sliced_wasserstein_squared(p, ProjectedTarget::uniform(2), {32, false});
    const double sampled = sliced_wasserstein_squared(
        p, ProjectedTarget::from_samples(test::jittered_grid(400, 9)), {32, false});
    CHECK(sampled == Approx(exact).epsilon(0.02));
    // Stratification lowers the distance: white noise is far from the target.
    CHECK(sliced_wasserstein_squared(white_noise(256, 2, 4), ProjectedTarget::uniform(2),
                                     {32, false}) > 3 * exact);
}

TEST_CASE("stratified directions are unit vectors over a half space") {
    for (int dim : {1, 2, 3, 5}) {
        const std::vector<double> theta = stratified_directions(dim, 40);
        for (int l = 0; l < 40; ++l) {
            double norm = 0;
            for (int k = 0; k < dim; ++k) norm += theta[l * dim + k] * theta[l * dim + k];
            CHECK(norm == Approx(1.0));
        }
    }
    CHECK_THROWS_AS(sliced_wasserstein_squared(white_noise(5, 3, 1), ProjectedTarget::uniform(2)),
                    Error);
}

TEST_CASE("the scene loss weighs each subclass by its z interval and kept fraction") {
    const Scene scene = test::two_halves_scene(1.0 / 3.0);
    PointSet centre(scene.points.count, 2);
    for (double& x : centre.coords) x = 0.5;
    const std::vector<ProjectedTarget> targets = {class_target(scene, 0), class_target(scene, 1)};
    // Each class: its own half for z in [1/3, 1) (mass 1/2), all points for z in [0, 1/3); every
    // subset at the centre has SW2^2 = 1/12. Loss = (2/3 * 1/2 + 1/3 * 1) / 12 = 1/18.
    CHECK(scene_sliced_loss(scene, centre, targets, {16, false}) ==
          Approx(1.0 / 18).epsilon(1e-12));
    CHECK_THROWS_AS(scene_sliced_loss(scene, PointSet(3, 2), targets), Error);
}

TEST_CASE("a scene loss made once measures each point set as a fresh one does") {
    const Scene scene = test::two_halves_scene(1.0 / 3.0);
    const std::vector<ProjectedTarget> targets = {class_target(scene, 0), class_target(scene, 1)};
    const SceneLoss loss(scene, targets, {16, false});
    for (std::uint64_t seed : {1, 2, 3}) {
        const PointSet points = white_noise(scene.points.count, 2, seed);
        CHECK(loss(points) ==
              Approx(scene_sliced_loss(scene, points, targets, {16, false})).epsilon(1e-12));
    }
    // The centre's loss (1/18, the case above) after the noise: nothing carried over.
    PointSet centre(scene.points.count, 2);
    for (double& x : centre.coords) x = 0.5;
    CHECK(loss(centre) == Approx(1.0 / 18).epsilon(1e-12));
    CHECK_THROWS_AS(loss(PointSet(3, 2)), Error);
}

TEST_CASE("a set cancel flag stops a sliced distance between directions") {
    std::atomic<bool> cancel{true};
    SlicedWassersteinOptions options;
    options.cancel = &cancel;
    CHECK_THROWS_AS(SlicedDistanceReference(ProjectedTarget::uniform(2), 16, options), Cancelled);
    cancel = false;
    const SlicedDistanceReference reference(ProjectedTarget::uniform(2), 16, options);
    const PointSet points = white_noise(16, 2, 1);
    const double d = reference.squared(points);
    CHECK(d > 0);
    cancel = true;
    CHECK_THROWS_AS(reference.squared(points), Cancelled);
}

TEST_CASE("SW2 to an image target measures the distance to the image's density") {
    // A 2 x 1 image whose left pixel holds all the density: the image covers [0,1] x [0,1/2]
    // (it keeps its aspect ratio), so the target is uniform on [0, 1/2) x [0, 1/2).
    const std::string dir = "/tmp/fsot_sw2_image_" + std::to_string(::getpid());
    std::filesystem::create_directories(dir);
    write_image_8bit(dir + "/half.pgm", 2, 1, 1, {255, 0});
    Scene scene;
    scene.base_dir = dir;
    scene.points.count = 256;
    ClassSpec ink;
    ink.name = "ink";
    ink.target = TargetSpec::image("half.pgm");
    scene.classes = {ink};
    scene.validate();
    const ProjectedTarget target = class_target(scene, 0, 1 << 16);
    PointSet left = test::jittered_grid(16, 5), right = left;
    for (std::size_t i = 0; i < left.size(); ++i) {
        left.at(i, 0) *= 0.5;
        left.at(i, 1) *= 0.5;
        right.at(i, 0) = 0.5 + 0.5 * right.at(i, 0);
        right.at(i, 1) *= 0.5;
    }
    const double near = sliced_wasserstein_squared(left, target, {32, false});
    const double far = sliced_wasserstein_squared(right, target, {32, false});
    CHECK(near < 1e-4);
    // Shifting by 1/2 along x moves every projection by theta_x / 2: mean theta_x^2 / 4 = 1/8.
    CHECK(far == Approx(0.125).epsilon(0.02));
    // One reference measures both sets as the one-off distance does; a set of another size is
    // refused rather than measured against the wrong bins.
    const SlicedDistanceReference reference(target, left.size(), {32, false});
    CHECK(reference.squared(left) == Approx(near).margin(1e-12));
    CHECK(reference.squared(right) == Approx(far).epsilon(1e-12));
    CHECK_THROWS_AS(reference.squared(test::jittered_grid(8, 5)), Error);
    std::filesystem::remove_all(dir);
}
