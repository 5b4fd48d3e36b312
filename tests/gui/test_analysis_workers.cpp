#include <atomic>
#include <chrono>
#include <thread>

#include "app/studio/loss_worker.h"
#include "app/studio/spectrum_worker.h"
#include "app/studio/throttled_thread.h"
#include "core/analysis/power_spectrum.h"
#include "core/analysis/scene_loss.h"
#include "core/analysis/subset.h"
#include "core/error.h"
#include "core/presets.h"
#include "core/stipple_scene.h"
#include "tests/catch.h"

using namespace fsot;
using namespace fsot::studio;

namespace {

std::shared_ptr<const PointSnapshot> snapshot_of(const Scene& scene, std::uint64_t sequence,
                                                 unsigned seed) {
    auto s = std::make_shared<PointSnapshot>();
    s->points = white_noise(scene.points.count, scene.domain.dim, seed);
    s->sequence = sequence;
    s->iteration = sequence * 10;
    s->scene_revision = 1;
    return s;
}

}  // namespace

TEST_CASE("the spectrum worker computes what core/analysis computes, only for the jobs asked for") {
    auto scene = std::make_shared<const Scene>(make_preset("two-class"));
    SpectrumWorker worker;
    auto points = snapshot_of(*scene, 1, 3);
    // No jobs (every section closed or collapsed): nothing is computed.
    worker.update({}, points, scene, 1);
    REQUIRE(worker.wait_current(30));
    CHECK(worker.results_published() == 0);

    SpectrumJob all{1, SubsetSpec{}, 1.0, std::nullopt};
    SpectrumJob red{2, SubsetSpec::subclass(*scene, 0, 0.5), 1.0, std::nullopt};
    worker.update({all, red}, points, scene, 1);
    REQUIRE(worker.wait_current(30));
    CHECK(worker.results_published() == 2);
    auto r = worker.result(2);
    REQUIRE(r);
    CHECK(r->error.empty());
    CHECK(r->points == 512);
    CHECK(r->snapshot_sequence == 1);

    PointSet subset = gather(points->points, select_subset(*scene, red.subset));
    SpectrumOptions options;
    options.radius = r->width / 2;
    PowerSpectrum expected = power_spectrum(subset, options);
    CHECK(r->low_frequency_power == Approx(low_frequency_power(expected)));
    CHECK(r->rgba.size() == std::size_t(expected.width()) * expected.width() * 4);

    // Unchanged points: nothing to redo. New points: both again.
    worker.update({all, red}, points, scene, 1);
    REQUIRE(worker.wait_current(30));
    CHECK(worker.results_published() == 2);
    worker.update({all, red}, snapshot_of(*scene, 2, 4), scene, 1);
    REQUIRE(worker.wait_current(30));
    CHECK(worker.results_published() == 4);
    CHECK(worker.result(1)->snapshot_sequence == 2);
}

TEST_CASE("the spectrum worker throttles refreshes") {
    auto scene = std::make_shared<const Scene>(make_preset("two-class"));
    SpectrumWorker worker;
    worker.set_interval(10.0);
    SpectrumJob all{1, SubsetSpec{}, 1.0, std::nullopt};
    worker.update({all}, snapshot_of(*scene, 1, 3), scene, 1);
    for (int i = 0; i < 200 && worker.results_published() < 1; ++i)
        std::this_thread::sleep_for(std::chrono::milliseconds(10));
    CHECK(worker.results_published() == 1);
    worker.update({all}, snapshot_of(*scene, 2, 5), scene, 1);
    std::this_thread::sleep_for(std::chrono::milliseconds(300));
    CHECK(worker.results_published() == 1);  // not due for 10 s
}

TEST_CASE("a bad subset is an error result, not a crash") {
    auto scene = std::make_shared<const Scene>(make_preset("two-class"));
    SpectrumWorker worker;
    SubsetSpec none;
    none.kind = SubsetSpec::Kind::IndexRange;
    none.begin = 5;
    none.end = 6;
    worker.update({{7, none, 1.0, std::nullopt}}, snapshot_of(*scene, 1, 3), scene, 1);
    REQUIRE(worker.wait_current(30));
    REQUIRE(worker.result(7));
    CHECK_FALSE(worker.result(7)->error.empty());
}

TEST_CASE("sections of image targets measure SW2 x sqrt(m) to the target, not a spectrum") {
    auto scene = std::make_shared<const Scene>(make_preset("stipple"));
    const std::optional<StippleSettings> settings = stipple_settings_of(*scene);
    REQUIRE(settings);
    auto drawn = std::make_shared<PointSnapshot>();  // draws of the density: close to it
    drawn->points = initial_stipple_points(make_stipple_scene(*settings));
    drawn->sequence = 1;
    auto noise = snapshot_of(*scene, 2, 3);            // white noise over the square: far from it
    CHECK(distance_class(*scene, SubsetSpec{}) == 0);  // the one class holds every point
    CHECK(distance_class(make_preset("two-class"), SubsetSpec{}) == -1);  // uniform targets
    SpectrumWorker worker;
    worker.update({{1, SubsetSpec{}, 1.0, std::nullopt}}, drawn, scene, 1);
    REQUIRE(worker.wait_current(120));
    auto near = worker.result(1);
    REQUIRE(near);
    REQUIRE(near->error.empty());
    CHECK(near->distance);
    CHECK(near->rgba.empty());  // no spectrum was computed
    const double expected = std::sqrt(
        sliced_wasserstein_squared(drawn->points, class_target(*scene, 0, std::size_t(16) * 4096),
                                   {kStudioDistanceDirections, false}) *
        4096.0);
    CHECK(near->sw2_sqrt_m == Approx(expected).epsilon(1e-9));
    CHECK(near->sw2_sqrt_m < 0.2);
    REQUIRE(near->reference);
    CHECK(near->reference->width == 512);  // the density at the image's own size
    CHECK(near->reference->height == 512);
    worker.update({{1, SubsetSpec{}, 1.0, std::nullopt}}, noise, scene, 1);
    REQUIRE(worker.wait_current(120));
    auto far = worker.result(1);
    REQUIRE(far);
    CHECK(far->reference == near->reference);  // the same scene: the target is not made again
    CHECK(far->sw2_sqrt_m > 2 * near->sw2_sqrt_m);
}

TEST_CASE("the loss worker measures the sliced loss of new points, off the caller's thread") {
    auto scene = std::make_shared<const Scene>(make_preset("two-class"));
    LossWorker worker(32);
    worker.set_interval(0);
    worker.update(snapshot_of(*scene, 1, 3), scene, 1);
    REQUIRE(worker.wait_current(60));
    auto samples = worker.take_samples();
    REQUIRE(samples.size() == 1);
    CHECK(samples[0].iteration == 10);
    CHECK(samples[0].loss > 0);
    CHECK(worker.take_error().empty());
    worker.update(snapshot_of(*scene, 1, 3), scene, 1);  // same points: no new sample
    REQUIRE(worker.wait_current(60));
    CHECK(worker.take_samples().empty());
}

TEST_CASE("closing a worker cuts its computation short: the task sees the cancel flag") {
    // A task that ends only when told to stands for a large target's projections (minutes for
    // 15 image classes on a loaded machine: quitting the studio waited for them).
    struct Endless : ThrottledThread::Owner {
        bool ready = false;  // under the thread's lock
        const std::atomic<bool>* cancel = nullptr;
        std::atomic<bool> started{false};
        std::vector<int> stale_keys() const override {
            return ready ? std::vector<int>{0} : std::vector<int>{};
        }
        ThrottledThread::Task prepare(int) override {
            ready = false;
            return [this]() -> ThrottledThread::Publish {
                started = true;
                while (!cancel->load()) std::this_thread::sleep_for(std::chrono::milliseconds(1));
                throw Cancelled();
            };
        }
    } owner;
    {
        ThrottledThread thread(owner, 0, "fsot-test");
        {
            auto lock = thread.lock();
            owner.cancel = thread.cancel_flag();
            owner.ready = true;
        }
        thread.notify();
        while (!owner.started) std::this_thread::sleep_for(std::chrono::milliseconds(1));
    }  // returns: without the flag the task, and this test, would never end
    CHECK(owner.started);
}
