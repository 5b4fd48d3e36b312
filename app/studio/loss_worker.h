#pragma once
#include <chrono>
#include <condition_variable>
#include <cstdint>
#include <memory>
#include <mutex>
#include <string>
#include <thread>
#include <vector>

#include "app/studio/point_snapshot.h"
#include "core/analysis/projected_target.h"
#include "core/scene.h"

namespace fsot::studio {

struct LossSample {
    std::uint64_t iteration = 0;
    double seconds = 0;  // optimizer time of the points
    double loss = 0;
};

// The error the optimizer minimises, the multi-class sliced loss of paper eq. 7
// (core/analysis/scene_loss.h), measured on the latest points off the UI thread at most
// once per `interval`. Cheap enough for a live plot with few directions (64 by default);
// the class targets are rebuilt only when the scene changes. Pixel-coordinate scenes have
// no loss (one error message says so).
class LossWorker {
  public:
    explicit LossWorker(int directions = 64);
    ~LossWorker();
    LossWorker(const LossWorker&) = delete;
    LossWorker& operator=(const LossWorker&) = delete;

    void update(std::shared_ptr<const PointSnapshot> points, std::shared_ptr<const Scene> scene,
                std::uint64_t scene_revision);
    void set_interval(double seconds);
    // Results since the last call, oldest first.
    std::vector<LossSample> take_samples();
    std::string take_error();
    // Blocks (up to `timeout_seconds`) until the latest points have been measured.
    bool wait_current(double timeout_seconds);

  private:
    using Clock = std::chrono::steady_clock;
    bool current() const;  // with mutex_ held
    void run();

    const int directions_;
    mutable std::mutex mutex_;
    std::condition_variable wake_, done_;
    bool stop_ = false, busy_ = false;
    std::shared_ptr<const PointSnapshot> points_;
    std::shared_ptr<const Scene> scene_;
    std::uint64_t scene_revision_ = 0;
    double interval_ = 0.5;
    std::uint64_t measured_sequence_ = 0;
    Clock::time_point last_start_{};
    std::vector<LossSample> samples_;
    std::string error_;
    // Worker thread only: targets of `targets_revision_`.
    std::vector<ProjectedTarget> targets_;
    std::uint64_t targets_revision_ = 0;
    std::uint64_t failed_revision_ = 0;
    std::thread thread_;  // last: starts after every member above exists
};

}  // namespace fsot::studio
