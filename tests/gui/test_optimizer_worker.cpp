#include <atomic>

#include "app/studio/host_copy_policy.h"
#include "app/studio/optimizer_worker.h"
#include "core/error.h"
#include "core/presets.h"
#include "tests/catch.h"

using namespace fsot;
using fsot::studio::OptimizerWorker;

namespace {

// Counts calls; points move by a fixed amount per iteration so that tests can see steps.
class CountingOptimizer : public Optimizer {
  public:
    explicit CountingOptimizer(const Scene& s)
        : scene_(s), points_(white_noise(s.points.count, s.domain.dim, 1)) {}
    void set_scene(const Scene& s) override {
        ++scene_updates;
        if (s.points.count != scene_.points.count)
            points_ = white_noise(s.points.count, s.domain.dim, 2);
        scene_ = s;
    }
    void set_points(const PointSet& p) override { points_ = p; }
    void step(int n) override { iteration_ += std::uint64_t(n); }
    void finish() override {}
    PointSet points() const override { return points_; }
    std::uint64_t iteration() const override { return iteration_; }
    double last_displacement() const override { return 1.0 / double(iteration_ + 1); }
    void reset(std::uint64_t seed) override {
        iteration_ = 0;
        points_ = white_noise(scene_.points.count, scene_.domain.dim, seed);
    }
    std::string description() const override { return "counting"; }
    int scene_updates = 0;

  private:
    Scene scene_;
    PointSet points_;
    std::uint64_t iteration_ = 0;
};

studio::OptimizerFactory counting(std::atomic<int>* created = nullptr) {
    return [created](const Scene& s, std::string* notice) {
        if (created) ++*created;
        *notice = "made a counting optimizer";
        return std::unique_ptr<Optimizer>(new CountingOptimizer(s));
    };
}

std::shared_ptr<const Scene> scene_ptr(const Scene& s) { return std::make_shared<const Scene>(s); }

}  // namespace

TEST_CASE("the worker publishes snapshots of granted batches only while playing") {
    OptimizerWorker worker(counting());
    worker.set_fixed_iterations(5);
    worker.set_scene(scene_ptr(make_preset("two-class")), 1);
    worker.request_batch();  // paused: ignored
    worker.wait_idle();
    REQUIRE(worker.latest());
    CHECK(worker.latest()->iteration == 0);
    CHECK(worker.latest()->points.size() == 1024);
    CHECK(worker.status().description == "counting");
    auto messages = worker.take_messages();
    REQUIRE(messages.size() == 1);
    CHECK_FALSE(messages[0].error);

    worker.play();
    for (int i = 0; i < 3; ++i) {
        worker.request_batch();
        worker.wait_idle();
    }
    CHECK(worker.latest()->iteration == 15);
    worker.pause();
    worker.request_batch();
    worker.wait_idle();
    CHECK(worker.latest()->iteration == 15);
    worker.step(2);
    worker.wait_idle();
    CHECK(worker.latest()->iteration == 17);
    worker.reset(9);
    worker.wait_idle();
    CHECK(worker.latest()->iteration == 0);
}

TEST_CASE("a time budget bounds a batch") {
    OptimizerWorker worker(counting());
    worker.set_budget_ms(5);
    worker.set_scene(scene_ptr(make_preset("two-class")), 1);
    worker.play();
    worker.request_batch();
    worker.wait_idle();
    CHECK(worker.latest()->iteration > 0);
    CHECK(worker.latest()->optimize_seconds < 1.0);
}

TEST_CASE(
    "live scene edits reach the same optimizer, a new backend makes a new one keeping the points") {
    std::atomic<int> created{0};
    OptimizerWorker worker(counting(&created));
    Scene s = make_preset("two-class");
    worker.set_scene(scene_ptr(s), 1);
    worker.wait_idle();
    const PointSet before = worker.latest()->points;
    s.classes[0].weight = 2;
    worker.set_scene(scene_ptr(s), 2);
    worker.wait_idle();
    CHECK(created == 1);
    CHECK(worker.latest()->scene_revision == 2);
    CHECK(worker.latest()->points.coords == before.coords);

    s.optimizer.backend = BackendChoice::Cpu;
    worker.set_scene(scene_ptr(s), 3);
    worker.wait_idle();
    CHECK(created == 2);
    CHECK(worker.latest()->points.coords == before.coords);
}

TEST_CASE("optimizer failures become messages and the worker carries on") {
    bool fail = true;
    OptimizerWorker worker([&fail](const Scene& s, std::string*) -> std::unique_ptr<Optimizer> {
        if (fail) throw Error("no such backend here");
        return std::make_unique<CountingOptimizer>(s);
    });
    worker.set_scene(scene_ptr(make_preset("two-class")), 1);
    worker.wait_idle();
    auto messages = worker.take_messages();
    REQUIRE(messages.size() == 1);
    CHECK(messages[0].error);
    CHECK(messages[0].text == "no such backend here");
    CHECK_FALSE(worker.latest());
    CHECK_FALSE(worker.status().has_optimizer);

    fail = false;
    worker.set_scene(scene_ptr(make_preset("two-class")), 2);
    worker.wait_idle();
    REQUIRE(worker.latest());
    CHECK(worker.status().has_optimizer);
}

TEST_CASE("the real CPU optimizer runs on the worker and keeps points across a weight edit") {
    OptimizerWorker worker([](const Scene& s, std::string*) { return make_cpu_optimizer(s); });
    worker.set_fixed_iterations(4);
    Scene s = make_preset("two-class");
    s.points.count = 256;
    s.optimizer.projections = 16;
    worker.set_scene(scene_ptr(s), 1);
    worker.play();
    worker.request_batch();
    worker.wait_idle();
    REQUIRE(worker.latest());
    CHECK(worker.latest()->iteration == 4);
    const PointSet before = worker.latest()->points;
    worker.pause();
    s.classes[1].weight = 0.5;
    worker.set_scene(scene_ptr(s), 2);
    worker.wait_idle();
    CHECK(worker.latest()->points.coords == before.coords);
    CHECK(worker.latest()->iteration == 4);
    s.points.count = 300;  // a new count starts over
    worker.set_scene(scene_ptr(s), 3);
    worker.wait_idle();
    CHECK(worker.latest()->points.size() == 300);
}

TEST_CASE("with a device copy, the host copy is made for readers, at a bounded rate") {
    using fsot::studio::HostCopyPolicy;
    HostCopyPolicy policy(0.2);
    // No device copy (CPU backend): every snapshot carries host points.
    for (double t = 0; t < 1; t += 0.01) CHECK(policy.due(t, false, false, false));
    // A device copy and nobody reading: none.
    HostCopyPolicy quiet(0.2);
    for (double t = 0; t < 1; t += 0.01) CHECK_FALSE(quiet.due(t, true, false, false));
    // Readers at 100 snapshots a second: five copies a second.
    HostCopyPolicy reading(0.2);
    int copies = 0;
    for (int k = 0; k < 100; ++k) copies += reading.due(k * 0.01, true, true, false);
    CHECK(copies == 5);
    // The last points of a run that pauses always come to the host.
    CHECK(reading.due(1.0, true, false, true));
}
