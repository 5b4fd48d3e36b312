#pragma once
#include <cstddef>
#include <string>
#include <vector>

namespace fsot::studio {

// Frame timing: a moving average for the status bar, and, in benchmark mode, every frame's
// duration for percentiles.
class FrameStats {
  public:
    // `work_seconds`: the frame's own work (events, UI, drawing, swap); `interval_seconds`:
    // time since the previous frame began (includes any pacing sleep).
    void add(double work_seconds, double interval_seconds, bool record);
    double average_work_ms() const { return work_ema_ * 1000; }
    double frames_per_second() const { return interval_ema_ > 0 ? 1.0 / interval_ema_ : 0; }

    struct Summary {
        std::size_t frames = 0;
        double mean_ms = 0, p50_ms = 0, p95_ms = 0, max_ms = 0;  // frame work
        double mean_interval_ms = 0, fps = 0;                    // frame to frame
    };
    Summary summary() const;

    // Benchmark mode: where a frame's time goes (the GL parts end with glFinish, so that
    // each part carries its own rendering).
    enum Part { Events, BuildUi, DrawUi, Swap, PartCount };
    void add_part(Part part, double seconds) { part_seconds_[part] += seconds; }
    double part_mean_ms(Part part) const {
        return work_.empty() ? 0 : part_seconds_[part] / double(work_.size()) * 1000;
    }
    static const char* part_name(Part part);

  private:
    double part_seconds_[PartCount] = {};
    double work_ema_ = 0, interval_ema_ = 0;
    std::vector<double> work_, interval_;
};

}  // namespace fsot::studio
