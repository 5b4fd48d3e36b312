// The stress suite: extreme targets, counts, classes, steps, boundaries and dimensions.
// After every run each coordinate is finite and inside the domain and nothing piles up on the
// domain's corners or faces (tests/point_set_health.h). Cases that need the step rule which cannot
// collapse the set (the bounded rule, core/optimizer/point_step.h) are tagged [step-rule].
#include <unistd.h>

#include <cmath>
#include <cstdio>
#include <fstream>
#include <functional>
#include <utility>

#include "core/error.h"
#include "core/optimizer.h"
#include "tests/catch.h"
#include "tests/point_set_health.h"
#include "tests/uniform_test_scene.h"

using namespace fsot;
using fsot::test::uniform_test_scene;

namespace {

std::string temp_path(const std::string& name) {
    return "/tmp/fsot_stress_" + std::to_string(::getpid()) + "_" + name;
}

// A W x H grey PGM with value f(col, row) in [0, 1].
std::string write_pgm(const std::string& name, int W, int H,
                      const std::function<double(int, int)>& f) {
    const std::string path = temp_path(name + ".pgm");
    std::ofstream out(path, std::ios::binary);
    out << "P5\n" << W << " " << H << "\n255\n";
    for (int r = 0; r < H; ++r)
        for (int c = 0; c < W; ++c) out.put(static_cast<char>(std::lround(255 * f(c, r))));
    return path;
}

Scene image_scene(const std::string& path, std::size_t n) {
    Scene s = uniform_test_scene(n);
    s.classes[0].target = TargetSpec::image(path);
    return s;
}

PointSetHealth run_health(const Scene& scene, int iterations, const PointSet* init = nullptr) {
    scene.validate();
    auto opt = make_cpu_optimizer(scene);
    if (init) opt->set_points(*init);
    opt->step(iterations);
    return point_set_health(opt->points());
}

#define CHECK_HEALTHY(health)               \
    do {                                    \
        const PointSetHealth h_ = (health); \
        INFO(h_.describe());                \
        CHECK(h_.healthy());                \
    } while (0)

}  // namespace

TEST_CASE("the checker sees what it is for") {
    PointSet p(200, 2);
    for (std::size_t i = 0; i < p.size(); ++i) p.at(i, 0) = p.at(i, 1) = (i + 0.5) / 200;
    CHECK(point_set_health(p).healthy());
    p.at(3, 0) = 1.0;
    p.at(3, 1) = 1.0;
    CHECK(point_set_health(p).at_corners == 1);
    CHECK(!point_set_health(p).healthy());
    p.at(3, 1) = 0.5;
    p.at(4, 0) = 0.0;
    p.at(5, 0) = 0.0;
    p.at(5, 1) = 0.0 + p.at(4, 1);
    const PointSetHealth h = point_set_health(p);
    CHECK(h.on_faces == 3);
    CHECK(h.largest_pile == 2);
    CHECK(!h.healthy());  // 3 points on faces: more than 1% of 200
    p.at(6, 0) = NAN;
    p.at(7, 1) = 1.5;
    CHECK(point_set_health(p).non_finite == 1);
    CHECK(point_set_health(p).outside == 1);
}

TEST_CASE("stress: an all-black target is refused, not sampled") {
    const std::string black = write_pgm("black", 8, 8, [](int, int) { return 0.0; });
    CHECK_THROWS_WITH(make_cpu_optimizer(image_scene(black, 64)),
                      contains_text("has zero total density: nothing to sample"));
    std::remove(black.c_str());
}

TEST_CASE("stress: a 16k x 16k target is refused from its header, before any allocation") {
    const std::string path = temp_path("huge.pgm");
    std::ofstream(path, std::ios::binary) << "P5 16384 16384 255\n";
    CHECK_THROWS_WITH(make_cpu_optimizer(image_scene(path, 64)),
                      contains_text("is 16384 x 16384 pixels; the limit is 67108864 pixels"));
    std::remove(path.c_str());
}

TEST_CASE("stress: small and empty-celled image targets") {
    SECTION("one bright pixel") {
        const std::string path =
            write_pgm("pixel", 64, 64, [](int c, int r) { return c == 40 && r == 20 ? 1.0 : 0.0; });
        CHECK_HEALTHY(run_health(image_scene(path, 256), 64));
        std::remove(path.c_str());
    }
    SECTION("a 1 x 1 image") {
        const std::string path = write_pgm("one", 1, 1, [](int, int) { return 0.7; });
        CHECK_HEALTHY(run_health(image_scene(path, 256), 64));
        std::remove(path.c_str());
    }
    SECTION("a checkerboard with empty cells") {
        const std::string path =
            write_pgm("checker", 8, 8, [](int c, int r) { return (c + r) % 2 ? 1.0 : 0.0; });
        CHECK_HEALTHY(run_health(image_scene(path, 512), 64));
        std::remove(path.c_str());
    }
    SECTION("far more points than pixels") {
        const std::string path =
            write_pgm("tiny", 4, 4, [](int c, int r) { return (c + r) % 2 ? 1.0 : 0.25; });
        CHECK_HEALTHY(run_health(image_scene(path, 4096), 16));
        std::remove(path.c_str());
    }
}

TEST_CASE("stress: point counts from 1 to a million") {
    for (Boundary b : {Boundary::Bounded, Boundary::Toroidal})
        for (std::size_t n : {1, 2, 3}) {
            INFO(to_string(b) << ", n = " << n);
            CHECK_HEALTHY(run_health(uniform_test_scene(n, 2, b), 64));
        }
    Scene million = uniform_test_scene(1 << 20);
    million.optimizer.projections = 1;
    CHECK_HEALTHY(run_health(million, 1));
}

TEST_CASE("stress: 4096 classes, and subclasses of 0 or 1 point") {
    Scene s = uniform_test_scene(8192);
    s.classes.clear();
    for (int t = 0; t < 4096; ++t)
        s.classes.push_back(ClassSpec{"c" + std::to_string(t), 1.0,
                                      ClassFunction::box(t / 4096.0, (t + 1) / 4096.0),
                                      TargetSpec::uniform()});
    CHECK_HEALTHY(run_health(s, 8));

    Scene few = uniform_test_scene(64);
    // c_i = (i + 0.5) / 64: [0.001, 0.002) holds no point, [0.5, 0.51) holds one
    few.classes.push_back(
        ClassSpec{"none", 1.0, ClassFunction::box(0.001, 0.002), TargetSpec::uniform()});
    few.classes.push_back(
        ClassSpec{"one", 1.0, ClassFunction::box(0.5, 0.51), TargetSpec::uniform()});
    CHECK_HEALTHY(run_health(few, 64));
}

TEST_CASE("stress: one projection per iteration, and steps from 1e-6 up") {
    Scene one = uniform_test_scene(256);
    one.optimizer.projections = 1;
    CHECK_HEALTHY(run_health(one, 64));
    // bounded: larger steps in [step-rule] below; toroidal: up to the largest step
    for (auto [b, step] : {std::pair{Boundary::Bounded, 1e-6},
                           {Boundary::Bounded, 1.0},
                           {Boundary::Bounded, 3.0},
                           {Boundary::Toroidal, 1e-6},
                           {Boundary::Toroidal, 1.0},
                           {Boundary::Toroidal, 10.0},
                           {Boundary::Toroidal, kMaxStepSize}}) {
        Scene s = uniform_test_scene(256, 2, b);
        s.optimizer.step_size = step;
        INFO(to_string(b) << ", step " << step);
        CHECK_HEALTHY(run_health(s, 64));
    }
}

TEST_CASE("stress: points starting on the boundary, and toroidal wrap at 0 and 1") {
    // every point on a face or a corner; the domain's clamp (bounded) or wrap (toroidal) must not
    // keep them there
    PointSet start(256, 2);
    for (std::size_t i = 0; i < start.size(); ++i) {
        const double t = (i + 0.5) / start.size();
        start.at(i, 0) = i % 4 == 0 ? 0.0 : i % 4 == 1 ? 1.0 : t;
        start.at(i, 1) = i % 4 == 2 ? 0.0 : i % 4 == 3 ? 1.0 : t;
    }
    start.at(0, 0) = start.at(0, 1) = 0.0;
    start.at(1, 0) = start.at(1, 1) = 1.0;
    for (Boundary b : {Boundary::Bounded, Boundary::Toroidal}) {
        INFO(to_string(b));
        CHECK(!point_set_health(start).healthy());
        CHECK_HEALTHY(run_health(uniform_test_scene(256, 2, b), 64, &start));
    }
}

TEST_CASE("stress: dimensions 1 and 8") {
    for (Boundary b : {Boundary::Bounded, Boundary::Toroidal}) {
        INFO(to_string(b));
        CHECK_HEALTHY(run_health(uniform_test_scene(256, 1, b), 64));
    }
    // bounded 8D: [step-rule] below
    CHECK_HEALTHY(run_health(uniform_test_scene(256, 8, Boundary::Toroidal), 16));
}

// --- Cases for the step rule that cannot collapse the set --------------------------------------

TEST_CASE("stress: large steps keep a bounded set spread", "[step-rule]") {
    for (double step : {5.0, 10.0, kMaxStepSize}) {
        Scene s = uniform_test_scene(256, 2, Boundary::Bounded);
        s.optimizer.step_size = step;
        INFO("step " << step);
        CHECK_HEALTHY(run_health(s, 64));
    }
    Scene line = uniform_test_scene(256, 1, Boundary::Bounded);
    line.optimizer.step_size = 3;
    CHECK_HEALTHY(run_health(line, 64));
}

TEST_CASE("stress: a bounded 8D set keeps its points off the faces", "[step-rule]") {
    CHECK_HEALTHY(run_health(uniform_test_scene(256, 8, Boundary::Bounded), 16));
}

TEST_CASE("stress: two one-pixel dots gather their points, not a corner", "[step-rule]") {
    const std::string path = write_pgm("dots", 64, 64, [](int c, int r) {
        return (c == 16 && r == 16) || (c == 48 && r == 40) ? 1.0 : 0.0;
    });
    CHECK_HEALTHY(run_health(image_scene(path, 1024), 128));
    std::remove(path.c_str());
}

TEST_CASE("stress: gamma 200 on a smooth image keeps points off the corners", "[step-rule]") {
    const std::string path =
        write_pgm("ramp", 64, 64, [](int c, int r) { return (c + r) / 126.0; });
    Scene s = image_scene(path, 1024);
    s.classes[0].target.gamma = 200;
    CHECK_HEALTHY(run_health(s, 128));
    std::remove(path.c_str());
}
