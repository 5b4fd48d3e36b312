#pragma once
#include <cstdint>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "app/studio/point_snapshot.h"
#include "app/studio/throttled_thread.h"
#include "core/analysis/projected_target.h"
#include "core/analysis/scene_loss.h"
#include "core/scene.h"

namespace fsot::studio {

struct LossSample {
    std::uint64_t iteration = 0;
    double seconds = 0;  // optimizer time of the points
    double loss = 0;
};

// The error the optimizer minimises, the multi-class sliced loss of paper eq. 7
// (core/analysis/scene_loss.h), measured on the latest points off the UI thread at most
// once per `interval` (ThrottledThread). Cheap enough for a live plot with few directions
// (64 by default); the class targets and their projections (SceneLoss) are rebuilt only when
// the scene changes, and closing the studio cuts that short (the thread's cancel flag).
// Pixel-coordinate scenes have no loss (one error message says so).
class LossWorker final : private ThrottledThread::Owner {
  public:
    explicit LossWorker(int directions = 64);

    void update(std::shared_ptr<const PointSnapshot> points, std::shared_ptr<const Scene> scene,
                std::uint64_t scene_revision);
    void set_interval(double seconds) { thread_.set_interval(seconds); }
    void on_publish(std::function<void()> callback) { thread_.on_publish(std::move(callback)); }
    // Results since the last call, oldest first.
    std::vector<LossSample> take_samples();
    std::string take_error();
    // Blocks (up to `timeout_seconds`) until the latest points have been measured.
    bool wait_current(double timeout_seconds) { return thread_.wait_current(timeout_seconds); }

  private:
    std::vector<int> stale_keys() const override;
    ThrottledThread::Task prepare(int key) override;

    const int directions_;
    std::shared_ptr<const PointSnapshot> points_;
    std::shared_ptr<const Scene> scene_;
    std::uint64_t scene_revision_ = 0;
    std::uint64_t measured_sequence_ = 0;
    std::uint64_t failed_revision_ = 0;
    std::vector<LossSample> samples_;
    std::string error_;
    // Used by the task only (one runs at a time): the loss of scene `loss_revision_`.
    std::unique_ptr<SceneLoss> loss_;
    std::uint64_t loss_revision_ = 0;
    mutable ThrottledThread thread_;  // last: its thread ends before the members above go
};

}  // namespace fsot::studio
