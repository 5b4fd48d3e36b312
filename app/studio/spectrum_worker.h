#pragma once
#include <cstdint>
#include <functional>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "app/studio/point_snapshot.h"
#include "app/studio/target_underlay.h"
#include "app/studio/throttled_thread.h"
#include "core/analysis/error_tile_check.h"
#include "core/analysis/power_spectrum.h"
#include "core/analysis/sliced_wasserstein.h"
#include "core/analysis/subset.h"
#include "core/scene.h"

namespace fsot::studio {

// A spectrum the UI wants kept current: one open, expanded section.
struct SpectrumJob {
    int id = 0;
    SubsetSpec subset;
    double resolution = 1.5;  // |k| up to resolution * sqrt(m)
    // An error tile's section (core/error_tile_scene.h): the test integrand's error images and
    // the tile's error spectrum instead of a spectrum of the points.
    std::optional<TestIntegrand> error_tile;
};

// Random integrands of each family behind an error tile's spectrum in the studio: as many as
// make 2^18 pixels of error images, 16 to 64 (`fsot analyze` takes 1024). The work is then
// about the same for T = 64 and 128 (each integrand's FFT grows as T^2 log T); 64 integrands keep
// each frequency's mean of a 64 x 64 tile within about 10 per cent, 16 of a 128 x 128 tile within
// 20, and the radial average and the low-frequency power, means over many frequencies, within a few
// (docs/studio.md "Error tiles").
int studio_error_tile_integrands(int tile);

// What a section of a class with a non-uniform target is measured against: the class's
// target for its m points (made once per scene revision: the target's 2^16 and more samples
// projected on each direction) and the density as a picture (dark = dense, the image's
// rectangle only).
struct TargetReference {
    std::uint64_t scene_revision = 0;
    int class_index = -1;
    std::size_t points = 0;
    std::shared_ptr<const SlicedDistanceReference> distance;
    int width = 0, height = 0;
    std::vector<std::uint8_t> rgba;
};

// SW2 in the studio: `fsot stipple --report`'s target (max(2^16, 16 m) stratified draws), on
// 64 directions (a quarter of the report's, so that 15 CMYK classes are measured again within
// seconds after an edit on two cores).
inline constexpr int kStudioDistanceDirections = 64;

struct SpectrumResult {
    int id = 0;
    std::uint64_t snapshot_sequence = 0, iteration = 0, scene_revision = 0;
    std::size_t points = 0;
    int width = 0;                   // the image is width x width
    std::vector<std::uint8_t> rgba;  // the periodogram on a log scale, row 0 = highest k_y
    RadialAverage radial;
    double low_frequency_power = 0;
    double seconds = 0;  // time to compute
    std::string error;   // set instead of the above when it failed
    // A class with a non-uniform target (an image): a spectrum means nothing there, so the
    // section measures the sliced W2 distance to the target instead (times sqrt(m), the
    // figure docs/stippling.md's goals use) and shows the density.
    bool distance = false;
    int target_class = -1;
    double sw2_sqrt_m = 0;
    std::shared_ptr<const TargetReference> reference;
    // An error tile's section: the test integrand rendered with the tile and with the
    // optimizer's white-noise start; width, rgba, radial and low_frequency_power then hold the
    // tile's error spectrum (frequencies in cycles per pixel), relative to white noise's.
    std::shared_ptr<const ErrorTileCheck> error_tile;
};

// The class whose target a section's points should follow when that target is not uniform
// (its own class; for all points, a class that holds every point), else -1.
int distance_class(const Scene& scene, const SubsetSpec& subset);

// Computes spectra off the UI thread on a throttled schedule (ThrottledThread): each job is
// recomputed when the points or the scene changed and at least `interval` has passed since it
// last started. Jobs the UI stops asking for (closed or collapsed sections) cost nothing. The
// UI keeps showing a job's previous result until the next one is ready.
class SpectrumWorker final : private ThrottledThread::Owner {
  public:
    SpectrumWorker();

    void update(std::vector<SpectrumJob> jobs, std::shared_ptr<const PointSnapshot> points,
                std::shared_ptr<const Scene> scene, std::uint64_t scene_revision);
    void set_interval(double seconds) { thread_.set_interval(seconds); }
    void on_publish(std::function<void()> callback) { thread_.on_publish(std::move(callback)); }
    std::shared_ptr<const SpectrumResult> result(int id) const;
    // Blocks (up to `timeout_seconds`) until every job has a result for the latest points
    // and scene; returns whether it got there. For headless screenshots and tests.
    bool wait_current(double timeout_seconds) { return thread_.wait_current(timeout_seconds); }
    std::uint64_t results_published() const { return thread_.published(); }

  private:
    bool current(const SpectrumJob& job) const;  // with the lock held
    std::vector<int> stale_keys() const override;
    ThrottledThread::Task prepare(int id) override;

    std::vector<SpectrumJob> jobs_;
    std::shared_ptr<const PointSnapshot> points_;
    std::shared_ptr<const Scene> scene_;
    std::uint64_t scene_revision_ = 0;
    std::map<int, std::shared_ptr<const SpectrumResult>> results_;
    std::map<int, SpectrumJob> last_job_;  // what each result was computed for
    mutable ThrottledThread thread_;       // last: its thread ends before the members above go
};

}  // namespace fsot::studio
