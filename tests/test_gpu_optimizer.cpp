// The CUDA backend against the CPU backend. Where no CUDA device is present (CI) each test
// passes with a message saying it was skipped; on the GPU machine they run in full.
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstring>
#include <string>

#include "app/backend/backend.h"
#include "core/analysis/power_spectrum.h"
#include "core/analysis/scene_loss.h"
#include "core/analysis/sliced_wasserstein.h"
#include "core/analysis/subset.h"
#include "core/error.h"
#include "core/image.h"
#include "core/optimizer.h"
#include "core/presets.h"
#include "tests/catch.h"
#include "tests/cli_run.h"
#ifdef FSOT_HAVE_CUDA
#include "gpu/cuda_test_hooks.h"
#endif
#include "tests/gpu_test_support.h"
#include "tests/growth_check.h"
#include "tests/point_set_health.h"

using namespace fsot;
using namespace fsot::test;

namespace {

Scene one_class(std::size_t n, int dim, Boundary boundary = Boundary::Bounded, int K = 16) {
    Scene s;
    s.domain.dim = dim;
    s.domain.boundary = boundary;
    s.points.count = n;
    s.classes.push_back(ClassSpec{"all", 1.0, ClassFunction::box(0, 1), TargetSpec::uniform()});
    s.optimizer.projections = K;
    s.optimizer.threads = 4;
    s.optimizer.step_size = 1.0;
    return s;
}

// A 16 x 12 grey ramp with a dark band, written once as PGM.
std::string ramp_image() {
    static std::string path;
    if (!path.empty()) return path;
    path = "/tmp/fsot_gpu_test_ramp_" + std::to_string(::getpid()) + ".pgm";
    const int w = 16, h = 12;
    std::vector<unsigned char> px(w * h);
    for (int y = 0; y < h; ++y)
        for (int x = 0; x < w; ++x)
            px[y * w + x] = static_cast<unsigned char>(x == 5 ? 3 : 20 + 14 * x + 3 * y);
    write_image_8bit(path, w, h, 1, px);
    return path;
}

struct Case {
    std::string name;
    Scene scene;
};

// Scenes covering every tier and path the CUDA backend has.
std::vector<Case> comparison_scenes() {
    std::vector<Case> cases;
    cases.push_back({"1 class, 2D, 4096 points", one_class(4096, 2)});
    {
        Scene s = make_preset("two-class");
        s.optimizer.projections = 32;
        cases.push_back({"two-class preset", s});
    }
    {
        Scene s = make_preset("three-class");
        s.optimizer.projections = 32;
        cases.push_back({"three-class preset", s});
    }
    {
        Scene s = make_preset("two-class");
        s.optimizer.projections = 32;
        s.optimizer.rule = StepRule::Sgd;
        s.optimizer.step_size = 3;
        cases.push_back({"two-class, the old sgd rule", s});
    }
    {
        Scene s = make_preset("two-class");
        s.optimizer.projections = 32;
        s.optimizer.step_size = kMaxStepSize;  // the bound and the back-off at work
        cases.push_back({"two-class, bounded rule at step 100", s});
    }
    {
        Scene s = one_class(3000, 3, Boundary::Toroidal);
        s.optimizer.axis_probability = 0.3;
        cases.push_back({"3D toroidal, axis directions", s});
    }
    {
        Scene s = one_class(1000, 5);
        s.optimizer.rule = StepRule::Adam;
        s.optimizer.step_size = 0.01;
        cases.push_back({"5D Adam", s});
    }
    cases.push_back({"8D", one_class(500, 8)});
    cases.push_back({"1D", one_class(64, 1, Boundary::Bounded, 4)});
    {
        Scene s = one_class(2000, 2);
        s.classes[0].function = ClassFunction::smooth({{0, 1}, {0.6, 0.4}, {1, 0.05}});
        s.classes.push_back(
            ClassSpec{"lin", 2.0, ClassFunction::linear({{0, 0}, {1, 1}}), TargetSpec::uniform()});
        s.optimizer.offset_scale = OffsetScale::Unit;
        cases.push_back({"smooth and linear classes, unit scale", s});
    }
    {
        // its first iterations draw thresholds from the top 1/16 only (threshold_growth.h)
        Scene s = make_preset("progressive");
        s.optimizer.projections = 32;
        cases.push_back({"progressive preset, growing subclasses", s});
    }
    {
        Scene s = one_class(1500, 2);
        s.optimizer.offset_correction = false;
        cases.push_back({"no offset correction", s});
    }
    {
        Scene s;
        s.domain.boundary = Boundary::Toroidal;
        s.points.coordinate = ClassCoordinate::Pixel;
        s.points.tile = 8;
        s.points.spp = 2;
        s.points.count = 8 * 8 * 2;
        s.classes.push_back(
            ClassSpec{"pixels", 1.0, ClassFunction::pixel_gaussian(1.0), TargetSpec::uniform()});
        s.optimizer.projections = 64;
        cases.push_back({"pixel Gaussian classes", s});
    }
    {
        Scene s = one_class(1000, 2);
        s.classes[0].target = TargetSpec::image(ramp_image());
        cases.push_back({"image target (block tier)", s});
    }
    {
        Scene s = one_class(800, 3, Boundary::Toroidal);
        s.classes[0].target = TargetSpec::image(ramp_image(), ImageChannel::Luminance, true, 2.0);
        cases.push_back({"image target in 3D, toroidal", s});
    }
    {
        Scene s = one_class(1200, 2);
        TargetSpec mix;
        mix.kind = TargetKind::Mixture;
        mix.components.push_back({1.0, TargetSpec::image(ramp_image())});
        mix.components.push_back({3.0, TargetSpec::uniform()});
        s.classes[0].target = mix;
        s.optimizer.stratified_targets = false;
        cases.push_back({"mixture target, independent samples", s});
    }
    {
        // the small class's c is raised to 3000 / 100 (optimizer_setup.h, class_oversampling)
        Scene s = one_class(1000, 2);
        s.classes[0].target = TargetSpec::image(ramp_image());
        s.classes.push_back(
            ClassSpec{"small", 1.0, ClassFunction::box(0, 0.1),
                      TargetSpec::image(ramp_image(), ImageChannel::Luminance, true, 1.0)});
        s.optimizer.min_target_samples = 3000;
        cases.push_back({"image targets, a small class raised to min_target_samples", s});
    }
    cases.push_back({"8000 points (tier 3)", one_class(8000, 2, Boundary::Bounded, 8)});
    cases.push_back({"16000 points (tier 4)", one_class(16000, 2, Boundary::Bounded, 4)});
    cases.push_back({"20000 points (segmented sort)", one_class(20000, 2, Boundary::Bounded, 4)});
    {
        Scene s = one_class(6000, 2, Boundary::Bounded, 4);
        s.classes[0].target = TargetSpec::image(ramp_image());
        cases.push_back({"image target, 18000 samples (segmented sort)", s});
    }
    return cases;
}

}  // namespace

TEST_CASE("backend selection: auto falls back to the CPU, cuda fails clearly without a GPU") {
    Scene s = one_class(64, 2);
    std::string notice, name;
    const bool gpu = cuda_available(&name);
    auto opt = make_optimizer(with_backend(s, BackendChoice::Auto), &notice);
    INFO(notice);
    if (gpu) {
        CHECK(notice.find("CUDA") != std::string::npos);
        CHECK(opt->description().rfind("cuda", 0) == 0);
        auto c = make_optimizer(with_backend(s, BackendChoice::Cuda), &notice);
        CHECK(c->description().find(name) != std::string::npos);
    } else {
        CHECK(notice.find("CPU") != std::string::npos);
        CHECK(opt->description().rfind("cpu", 0) == 0);
        CHECK_THROWS_AS(make_optimizer(with_backend(s, BackendChoice::Cuda)), Error);
        std::printf("GPU test note: no CUDA device here; checked the CPU fallback only\n");
    }
}

// One, then three iterations of both backends from the same points agree.
static void check_first_iterations(const Case& c) {
    {
        INFO(c.name);
        auto cpu = make_cpu_optimizer(c.scene);
        auto gpu = make_optimizer(with_backend(c.scene, BackendChoice::Cuda));
        const bool torus = c.scene.domain.boundary == Boundary::Toroidal;
        // Agreement to rounding (1e-9), except: Adam divides by sqrt(v) + eps, which magnifies
        // the fixed-point rounding of tiny gradients (1e-6); and GPU sort keys resolve 2^-32 of
        // the projection range, so two points whose projections differ by less (about one pair
        // in 10^5 at 20000 points) may take each other's bins: allow 0.1% of coordinates to
        // differ, by at most a few bin widths.
        const double tol = c.scene.optimizer.rule == StepRule::Adam ? 1e-6 : 1e-9;
        REQUIRE(max_difference(cpu->points(), gpu->points(), torus) == 0.0);
        cpu->step(1);
        gpu->step(1);
        const double d1 = max_difference(cpu->points(), gpu->points(), torus);
        const double f1 = fraction_differing(cpu->points(), gpu->points(), torus, tol);
        CHECK(f1 <= 1e-3);
        CHECK(d1 < 1e-3);
        CHECK(gpu->last_displacement() == Approx(cpu->last_displacement()).epsilon(1e-4));
        cpu->step(2);
        gpu->step(2);
        const double d3 = max_difference(cpu->points(), gpu->points(), torus);
        // (after three iterations the last bits of device and host cos/log/pow, which set the
        // 8D directions and cube bins, have grown to a few 1e-9: allow ten times more)
        const double f3 = fraction_differing(cpu->points(), gpu->points(), torus, 10 * tol);
        CHECK(f3 <= 1e-3);
        CHECK(d3 < 1e-3);
        CHECK(gpu->iteration() == 3);
        std::printf(
            "gpu vs cpu, %-46s max difference after 1 iteration %.2e (%.4f%% > %.0e), after 3 %.2e "
            "(%.4f%%)\n",
            c.name.c_str(), d1, 100 * f1, tol, d3, 100 * f3);
    }
}

TEST_CASE("gpu: the first iterations match the CPU optimizer on every kind of scene", "[gpu]") {
    FSOT_REQUIRE_GPU_OR_SKIP();
    for (const Case& c : comparison_scenes()) check_first_iterations(c);
}

#ifdef FSOT_HAVE_CUDA
// Cards with less shared memory per block than a Hopper card use fewer block tiers; their larger
// projections take the large path (an A100 has 163 KiB, a Turing card 64 KiB).
TEST_CASE("gpu: with the shared memory of smaller cards the first iterations still match the CPU",
          "[gpu]") {
    FSOT_REQUIRE_GPU_OR_SKIP();
    for (int bytes : {166912, 65536, 16384}) {
        INFO("shared memory limit " << bytes << " bytes");
        cuda_testing::set_shared_memory_limit(bytes);
        for (const Case& c : comparison_scenes())
            if (c.name.find("tier") != std::string::npos ||
                c.name.find("image") != std::string::npos ||
                c.name.find("three-class") != std::string::npos)
                check_first_iterations(c);
    }
    cuda_testing::set_shared_memory_limit(0);
}
#endif

TEST_CASE("gpu: the same scene and seed give bit-identical points", "[gpu]") {
    FSOT_REQUIRE_GPU_OR_SKIP();
    for (Scene s : {make_preset("two-class"), one_class(20000, 2, Boundary::Bounded, 8)}) {
        s.optimizer.projections = std::min(s.optimizer.projections, 64);
        s = with_backend(s, BackendChoice::Cuda);
        auto a = make_optimizer(s), b = make_optimizer(s);
        a->step(20);
        b->step(20);
        CHECK(a->points().coords == b->points().coords);
        s.optimizer.seed += 1;
        auto c = make_optimizer(s);
        c->step(20);
        CHECK(c->points().coords != a->points().coords);
    }
}

TEST_CASE("gpu: points stay inside the domain and finite, in every dimension and boundary",
          "[gpu]") {
    FSOT_REQUIRE_GPU_OR_SKIP();
    for (int d : {1, 2, 3, 5, 8})
        for (Boundary b : {Boundary::Bounded, Boundary::Toroidal}) {
            Scene s = with_backend(one_class(300, d, b), BackendChoice::Cuda);
            s.optimizer.axis_probability = 0.3;
            s.optimizer.step_size = 4;
            auto opt = make_optimizer(s);
            opt->step(30);
            bool inside = true;
            for (double x : opt->points().coords)
                inside = inside && std::isfinite(x) && x >= 0 && x <= 1;
            INFO("d = " << d << ", " << to_string(b));
            CHECK(inside);
            CHECK(opt->last_displacement() > 0);
        }
}

TEST_CASE("gpu: in 1D, n points converge to the quantiles (i + 0.5) / n (bounded, SGD and Adam)",
          "[gpu]") {
    FSOT_REQUIRE_GPU_OR_SKIP();
    {
        // the bounded rule without momentum is a Newton step (test_step_rule.cpp)
        Scene s = with_backend(one_class(64, 1, Boundary::Bounded, 4), BackendChoice::Cuda);
        s.optimizer.momentum = 0;
        s.optimizer.anneal = 0;
        auto opt = make_optimizer(s);
        opt->step(20);
        std::vector<double> x = opt->points().coords;
        std::sort(x.begin(), x.end());
        for (std::size_t i = 0; i < x.size(); ++i)
            CHECK(x[i] == Approx((i + 0.5) / 64).margin(1e-9));
    }
    {
        Scene s = with_backend(one_class(64, 1, Boundary::Bounded, 4), BackendChoice::Cuda);
        s.optimizer.rule = StepRule::Sgd;
        auto opt = make_optimizer(s);
        opt->step(200);
        std::vector<double> x = opt->points().coords;
        std::sort(x.begin(), x.end());
        for (std::size_t i = 0; i < x.size(); ++i)
            CHECK(x[i] == Approx((i + 0.5) / 64).margin(1e-9));
    }
    {
        Scene s = with_backend(one_class(32, 1), BackendChoice::Cuda);
        s.optimizer.rule = StepRule::Adam;
        s.optimizer.step_size = 0.002;
        auto opt = make_optimizer(s);
        opt->step(1500);
        std::vector<double> x = opt->points().coords;
        std::sort(x.begin(), x.end());
        for (std::size_t i = 0; i < x.size(); ++i)
            CHECK(x[i] == Approx((i + 0.5) / 32).margin(2e-3));
    }
}

TEST_CASE("gpu: live scene edits keep the points unless the count changes", "[gpu]") {
    FSOT_REQUIRE_GPU_OR_SKIP();
    Scene s = with_backend(make_preset("two-class"), BackendChoice::Cuda);
    s.optimizer.projections = 8;
    auto opt = make_optimizer(s);
    opt->step(5);
    PointSet before = opt->points();
    s.classes[0].weight = 3;
    opt->set_scene(s);
    CHECK(opt->points().coords == before.coords);
    CHECK(opt->iteration() == 5);
    opt->step(3);
    CHECK(opt->iteration() == 8);
    s.points.count = 100;
    opt->set_scene(s);
    CHECK(opt->points().size() == 100);
    opt->reset(7);
    CHECK(opt->iteration() == 0);
    CHECK(opt->points().coords == white_noise(100, 2, 7).coords);
    CHECK_THROWS_AS(opt->set_points(PointSet(99, 2)), Error);
}

// The statistical comparison, by the analysis measures: independent long runs of the two
// backends (three seeds each) reach the same per-subset low-frequency power and SW2. Tolerance:
// the means agree within 25% (the seed-to-seed spread of either backend is about 10% here;
// measured agreement on an H100 was within 3%).
TEST_CASE("gpu: CPU and GPU runs reach the same per-class quality (low-frequency power, SW2)",
          "[gpu]") {
    FSOT_REQUIRE_GPU_OR_SKIP();
    for (const char* preset : {"two-class", "three-class"}) {
        Scene s = make_preset(preset);
        s.optimizer.projections = 64;
        s.optimizer.threads = 0;
        const int iterations = 400, seeds = 3;
        std::vector<std::vector<std::size_t>> subsets;
        for (const SubsetSpec& spec : default_subsets(s)) subsets.push_back(select_subset(s, spec));
        const ProjectedTarget cube = ProjectedTarget::uniform(2);
        std::vector<double> lfp[2], sw[2];
        for (int b = 0; b < 2; ++b) {
            lfp[b].assign(subsets.size(), 0);
            sw[b].assign(subsets.size(), 0);
            for (int seed = 0; seed < seeds; ++seed) {
                Scene t = with_backend(s, b == 0 ? BackendChoice::Cpu : BackendChoice::Cuda);
                t.optimizer.seed = 1000 + seed;
                auto opt = make_optimizer(t);
                opt->step(iterations);
                PointSet p = opt->points();
                for (std::size_t q = 0; q < subsets.size(); ++q) {
                    PointSet sub = gather(p, subsets[q]);
                    lfp[b][q] += low_frequency_power(power_spectrum(sub)) / seeds;
                    sw[b][q] += std::sqrt(sliced_wasserstein_squared(sub, cube)) / seeds;
                }
            }
        }
        for (std::size_t q = 0; q < subsets.size(); ++q) {
            INFO(preset << " subset " << q << " (" << subsets[q].size()
                        << " points): low-frequency power cpu " << lfp[0][q] << " gpu " << lfp[1][q]
                        << ", SW2 cpu " << sw[0][q] << " gpu " << sw[1][q]);
            std::printf(
                "%s subset %zu (%zu points): LFP cpu %.5f gpu %.5f, SW2 cpu %.3e gpu %.3e\n",
                preset, q, subsets[q].size(), lfp[0][q], lfp[1][q], sw[0][q], sw[1][q]);
            CHECK(lfp[1][q] == Approx(lfp[0][q]).epsilon(0.25));
            CHECK(sw[1][q] == Approx(sw[0][q]).epsilon(0.25));
        }
    }
}

// test_sampling_presets.cpp's growth case on the device (tests/growth_check.h).
TEST_CASE("gpu: subclass growth: a reduced progressive run reaches a lower ramp loss than without",
          "[gpu]") {
    FSOT_REQUIRE_GPU_OR_SKIP();
    double ratio_sum = 0;
    for (std::uint64_t seed = 1; seed <= test::kGrowthSeeds; ++seed) {
        const test::GrowthLosses l = test::growth_losses(seed, [](const Scene& s) {
            return make_optimizer(with_backend(s, BackendChoice::Cuda));
        });
        INFO("seed " << seed << ": loss without growth " << l.without << ", with " << l.with);
        CHECK(l.with < l.without);
        ratio_sum += l.with / l.without;
    }
    INFO("mean ratio with / without growth " << ratio_sum / test::kGrowthSeeds);
    CHECK(ratio_sum / test::kGrowthSeeds < test::kGrowthMeanRatio);
}

// The bounded rule on the device (test_step_rule.cpp has the CPU's version): two one-pixel dots
// end with the points on the dots at the default and the largest step, and two-class at the
// largest step stays healthy.
TEST_CASE("gpu: the bounded rule puts peaked targets' points on the target and never collapses",
          "[gpu]") {
    FSOT_REQUIRE_GPU_OR_SKIP();
    const int W = 128;
    const std::string path = "/tmp/fsot_gpu_test_dots_" + std::to_string(::getpid()) + ".pgm";
    std::vector<unsigned char> px(W * W, 0);
    px[32 * W + 32] = px[96 * W + 96] = 255;
    write_image_8bit(path, W, W, 1, px);
    for (double eta : {1.0, kMaxStepSize}) {
        Scene s = with_backend(one_class(512, 2, Boundary::Bounded, 32), BackendChoice::Cuda);
        s.classes[0].target = TargetSpec::image(path);
        s.optimizer.iterations = 128;
        s.optimizer.step_size = eta;
        auto opt = make_optimizer(s);
        opt->step(128);
        const PointSet p = opt->points();
        std::size_t near = 0;
        for (std::size_t i = 0; i < p.size(); ++i) {
            const int c = std::min(W - 1, int(p.at(i, 0) * W)),
                      r = std::min(W - 1, int((1 - p.at(i, 1)) * W));
            near += std::min(std::max(std::abs(c - 32), std::abs(r - 32)),
                             std::max(std::abs(c - 96), std::abs(r - 96))) <= 2;
        }
        const PointSetHealth h = point_set_health(p);
        INFO("step " << eta << ": " << near << " of 512 within 2 pixels of a dot; " << h);
        CHECK(h.at_corners == 0);
        CHECK(h.on_faces == 0);
        CHECK(near >= 507);
    }
    std::remove(path.c_str());
    Scene s = with_backend(make_preset("two-class"), BackendChoice::Cuda);
    s.optimizer.projections = 64;
    s.optimizer.iterations = 100;
    s.optimizer.step_size = kMaxStepSize;
    auto opt = make_optimizer(s);
    opt->step(100);
    const PointSet p = opt->points();
    INFO(point_set_health(p));
    CHECK(point_set_health(p).healthy(1));
    CHECK(low_frequency_power(power_spectrum(p)) < 0.2);
}

// `fsot run` times finished iterations: step() on the CUDA backend only queues graph launches,
// so a timing without finish() reads the enqueue time (microseconds), not the work. The run is
// long enough (262144 points, 192 iterations: about 0.3 s on an H100) that start-up costs stay
// far below the 10% tolerance.
TEST_CASE(
    "gpu: fsot run reports the time of finished work (within 10% of a synchronised measurement)",
    "[gpu]") {
    FSOT_REQUIRE_GPU_OR_SKIP();
    const std::size_t n = 262144;
    const int iterations = 192;
    Scene s = with_backend(make_preset("blue-noise"), BackendChoice::Cuda);
    s.points.count = n;
    double synchronised = 0;
    {
        auto opt = make_optimizer(s);
        opt->step(8);  // warm-up: module loading, first graph launches
        opt->finish();
        std::vector<double> t;
        for (int r = 0; r < 3; ++r) {
            opt->reset(s.optimizer.seed);
            const auto start = std::chrono::steady_clock::now();
            opt->step(iterations);
            opt->finish();
            t.push_back(
                std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count());
        }
        std::sort(t.begin(), t.end());
        synchronised = t[1];
    }
    const std::string out = "/tmp/fsot_gpu_timing_" + std::to_string(::getpid()) + ".bin";
    const CliResult r =
        run_cli("run --preset blue-noise --backend cuda --points " + std::to_string(n) +
                " --iterations " + std::to_string(iterations) + " -o " + out);
    std::remove(out.c_str());
    INFO(r.err);
    REQUIRE(r.status == 0);
    const std::size_t at = r.err.find(" projections in ");
    REQUIRE(at != std::string::npos);
    const double reported = std::stod(r.err.substr(at + std::strlen(" projections in ")));
    std::printf("fsot run --backend cuda: reported %.4f s, synchronised measurement %.4f s\n",
                reported, synchronised);
    CHECK(reported == Approx(synchronised).epsilon(0.10));
}

#ifdef FSOT_HAVE_CUDA
// set_scene is transactional: an edit that fails at any of its device steps (allocation, upload,
// graph capture) leaves the previous scene, points and graphs in place, bit for bit.
TEST_CASE("gpu: a set_scene that fails at any device step keeps the previous scene and points",
          "[gpu]") {
    FSOT_REQUIRE_GPU_OR_SKIP();
    Scene a = with_backend(make_preset("two-class"), BackendChoice::Cuda);
    a.optimizer.projections = 16;
    Scene same_count = a;  // kept points, new tables: an image target
    same_count.classes[0].target = TargetSpec::image(ramp_image());
    Scene new_count = same_count;  // new points too, and the large path
    new_count.points.count = 20000;
    for (const Scene& edit : {same_count, new_count}) {
        INFO("edit to " << edit.points.count << " points");
        { make_optimizer(a)->set_scene(edit); }
        const int steps = cuda_testing::set_scene_steps();
        REQUIRE(steps > 10);
        auto reference = make_optimizer(a), opt = make_optimizer(a);
        reference->step(3);
        opt->step(3);
        for (int k = 1; k <= steps; ++k) {
            cuda_testing::fail_set_scene_at(k);
            CHECK_THROWS_AS(opt->set_scene(edit), Error);
            CHECK(cuda_testing::set_scene_steps() == k);
        }
        cuda_testing::fail_set_scene_at(0);
        CHECK(opt->iteration() == 3);
        CHECK(opt->points().coords == reference->points().coords);
        reference->step(2);
        opt->step(2);
        CHECK(opt->points().coords == reference->points().coords);
        CHECK(opt->last_displacement() == reference->last_displacement());
        opt->set_scene(edit);
        CHECK(opt->points().size() == edit.points.count);
    }
}
#endif
