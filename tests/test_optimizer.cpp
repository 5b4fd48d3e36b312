#include <unistd.h>

#include <cmath>
#include <cstdlib>
#include <string>

#include "core/analysis/power_spectrum.h"
#include "core/error.h"
#include "core/image.h"
#include "core/optimizer.h"
#include "core/optimizer/cpu_test_hooks.h"
#include "core/presets.h"
#include "tests/catch.h"
#include "tests/uniform_test_scene.h"

using namespace fsot;
using fsot::test::uniform_test_scene;

namespace {

// The analysis module's "how blue" number (ring-mean power over 0 < |k| < 0.5 sqrt(m); white
// noise ~1) of points [begin, end).
double low_frequency_power(const PointSet& p, std::size_t begin, std::size_t end) {
    PointSet part(end - begin, p.dim);
    std::copy(p.point(begin), p.point(end), part.coords.begin());
    return fsot::low_frequency_power(power_spectrum(part));
}

}  // namespace

TEST_CASE("in 1D, n points converge to the quantiles (i + 0.5) / n") {
    Scene s = uniform_test_scene(64, 1);
    s.optimizer.projections = 4;
    s.optimizer.rule = StepRule::Sgd;
    auto opt = make_cpu_optimizer(s);
    opt->step(200);
    PointSet p = opt->points();
    std::vector<double> x(p.coords);
    std::sort(x.begin(), x.end());
    for (std::size_t i = 0; i < x.size(); ++i) CHECK(x[i] == Approx((i + 0.5) / 64).margin(1e-9));
}

TEST_CASE("same scene, seed and thread count give bit-identical points") {
    Scene s = make_preset("two-class");
    s.optimizer.threads = 2;
    s.optimizer.projections = 32;
    auto a = make_cpu_optimizer(s), b = make_cpu_optimizer(s);
    a->step(20);
    b->step(20);
    CHECK(a->points().coords == b->points().coords);
    s.optimizer.seed += 1;
    auto c = make_cpu_optimizer(s);
    c->step(20);
    CHECK(c->points().coords != a->points().coords);
}

// From kRoundsFrom (2^17) points the CPU optimizer adds every point's offsets in projection
// order, whatever the thread count (core/optimizer/cpu_optimizer.cpp): kept sets added by rank
// (the union) and by owner (a class of a tenth of the points, and pixel classes), an exact and
// a sampled target (3D uniform), the bounded rule and sgd.
TEST_CASE("the CPU optimizer's points of a large scene do not depend on the thread count") {
    Scene classes = uniform_test_scene(1 << 17);
    classes.classes.push_back(
        ClassSpec{"tenth", 1.0, ClassFunction::box(0, 0.1), TargetSpec::uniform()});
    classes.optimizer.projections = 8;
    Scene tile = make_preset("error-tile-64");
    tile.points.tile = 368;
    tile.points.count = 368 * 368;
    tile.optimizer.projections = 2048;
    tile.optimizer.rule = StepRule::Sgd;
    Scene sampled = uniform_test_scene(1 << 17, 3);  // sampled above kExactUniformMaxDim
    sampled.optimizer.projections = 4;
    for (Scene* s : {&classes, &tile, &sampled}) {
        s->validate();
        s->optimizer.threads = 1;
        auto one = make_cpu_optimizer(*s);
        one->step(2);
        for (int threads : {2, 3}) {
            s->optimizer.threads = threads;
            auto many = make_cpu_optimizer(*s);
            many->step(2);
            INFO(s->points.count << " points, " << s->classes.size() << " classes, " << threads
                                 << " threads");
            CHECK(many->points().coords == one->points().coords);
        }
    }
}

// A stratified sampled target of one component whose draws read no table (uniform, a one-pixel
// image) keeps no pool: the CPU optimizer computes its samples (Kronecker points) where a
// projection reads them, and from kSharedFrom (2^16) kept points in rounds all threads work such
// a projection together (core/optimizer/cpu_optimizer.cpp). cpu_testing::keep_target_pools() keeps
// the pool and the threads' rounds, as before: the points must be the same, bit for bit, on every
// path (the shared projection, a kept set too small to share, small scenes' sums per thread, one
// thread), bounded or toroidal, with either rule; independent draws keep their pool.
TEST_CASE("sampled targets drawn where read give the points of a stored pool") {
    const std::string flat = "/tmp/fsot_test_flat_" + std::to_string(::getpid()) + ".pgm";
    write_image_8bit(flat, 1, 1, 1, {255});
    Scene image = uniform_test_scene(1 << 17);
    image.classes[0].target = TargetSpec::image(flat);
    image.optimizer.projections = 6;
    Scene torus = image;
    torus.domain.boundary = Boundary::Toroidal;
    torus.optimizer.rule = StepRule::Sgd;
    Scene independent = image;
    independent.points.count = 5000;
    independent.optimizer.stratified_targets = false;
    Scene classes = uniform_test_scene(1 << 17, 3, Boundary::Toroidal);  // sampled above 2D
    classes.classes.push_back(
        ClassSpec{"tenth", 1.0, ClassFunction::box(0, 0.1), TargetSpec::uniform()});
    classes.optimizer.projections = 8;
    Scene small = uniform_test_scene(4096, 3);
    small.optimizer.offset_correction = false;
    Scene one = image;
    one.optimizer.threads = 1;
    for (Scene* s : {&image, &torus, &independent, &classes, &small, &one}) {
        s->validate();
        cpu_testing::keep_target_pools(true);
        auto pooled = make_cpu_optimizer(*s);
        pooled->step(2);
        cpu_testing::keep_target_pools(false);
        auto drawn = make_cpu_optimizer(*s);
        drawn->step(2);
        INFO(s->points.count << " points in " << s->domain.dim << "D, " << s->classes.size()
                             << " classes, " << s->optimizer.threads << " threads");
        CHECK(drawn->last_displacement() > 0);
        CHECK(drawn->points().coords == pooled->points().coords);
    }
    std::remove(flat.c_str());
}

TEST_CASE("a short two-class run makes each half and the union blue") {
    Scene s = make_preset("two-class");
    s.optimizer.threads = 2;
    auto opt = make_cpu_optimizer(s);
    PointSet start = opt->points();
    opt->step(200);
    PointSet end = opt->points();
    for (auto [lo, hi] : {std::pair<std::size_t, std::size_t>{0, 512}, {512, 1024}, {0, 1024}}) {
        double before = low_frequency_power(start, lo, hi),
               after = low_frequency_power(end, lo, hi);
        INFO("points " << lo << ".." << hi << ": " << before << " -> " << after);
        CHECK(before > 0.3);  // white noise: about 1
        CHECK(after < 0.05);  // blue: an order of magnitude and more below
    }
}

TEST_CASE("points stay inside the domain and finite, in every dimension and boundary") {
    for (int d : {1, 2, 3, 5, 8})
        for (Boundary b : {Boundary::Bounded, Boundary::Toroidal}) {
            Scene s = uniform_test_scene(300, d, b);
            s.optimizer.axis_probability = 0.3;
            s.optimizer.step_size = 4;
            auto opt = make_cpu_optimizer(s);
            opt->step(30);
            PointSet p = opt->points();
            bool inside = true;
            for (double x : p.coords) inside = inside && std::isfinite(x) && x >= 0 && x <= 1;
            INFO("d = " << d << ", " << to_string(b));
            CHECK(inside);
            CHECK(opt->last_displacement() > 0);
        }
}

TEST_CASE("live scene edits keep the points unless the count changes") {
    Scene s = make_preset("two-class");
    s.optimizer.projections = 8;
    auto opt = make_cpu_optimizer(s);
    opt->step(5);
    PointSet before = opt->points();
    s.classes[0].weight = 3;
    opt->set_scene(s);
    CHECK(opt->points().coords == before.coords);
    s.points.count = 100;
    opt->set_scene(s);
    CHECK(opt->points().size() == 100);
}

TEST_CASE("a refused live edit keeps the previous scene and points") {
    Scene s = make_preset("two-class");
    s.optimizer.projections = 8;
    auto opt = make_cpu_optimizer(s), reference = make_cpu_optimizer(s);
    opt->step(3);
    reference->step(3);
    Scene bad = s;
    bad.points.count = 500;
    bad.classes[1].target = TargetSpec::image("/nonexistent/fsot-test.png");
    CHECK_THROWS_AS(opt->set_scene(bad), Error);
    bad.classes[1].target = TargetSpec::uniform();
    bad.classes[0].weight = 0;
    bad.classes[1].weight = 0;
    CHECK_THROWS_AS(opt->set_scene(bad), Error);
    CHECK(opt->iteration() == 3);
    opt->step(2);
    reference->step(2);
    CHECK(opt->points().coords == reference->points().coords);
}

TEST_CASE("zero-weight classes are skipped; scenes with no usable class are refused") {
    Scene s = make_preset("two-class");
    s.classes[1].weight = 0;
    s.classes[1].target = TargetSpec::image("does-not-exist.png");  // never loaded
    auto opt = make_cpu_optimizer(s);
    opt->step(2);
    s.classes[0].function =
        ClassFunction::box(0.0006, 0.0009);  // between c_0 and c_1: no point of 1024
    CHECK_THROWS_AS(make_cpu_optimizer(s), Error);
}

TEST_CASE("Adam steps also converge in 1D") {
    Scene s = uniform_test_scene(32, 1);
    s.optimizer.rule = StepRule::Adam;
    s.optimizer.step_size = 0.002;
    auto opt = make_cpu_optimizer(s);
    opt->step(1500);
    std::vector<double> x = opt->points().coords;
    std::sort(x.begin(), x.end());
    for (std::size_t i = 0; i < x.size(); ++i) CHECK(x[i] == Approx((i + 0.5) / 32).margin(2e-3));
}
