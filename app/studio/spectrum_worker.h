#pragma once
#include <cstdint>
#include <functional>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "app/studio/point_snapshot.h"
#include "app/studio/throttled_thread.h"
#include "core/analysis/power_spectrum.h"
#include "core/analysis/subset.h"
#include "core/scene.h"

namespace fsot::studio {

// A spectrum the UI wants kept current: one open, expanded section.
struct SpectrumJob {
    int id = 0;
    SubsetSpec subset;
    double resolution = 1.5;  // |k| up to resolution * sqrt(m)
};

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
};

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
    std::map<int, double> last_resolution_;
    mutable ThrottledThread thread_;  // last: its thread ends before the members above go
};

}  // namespace fsot::studio
