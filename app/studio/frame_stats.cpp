#include "app/studio/frame_stats.h"

#include <algorithm>
#include <numeric>

namespace fsot::studio {

void FrameStats::add(double work, double interval, bool record) {
    constexpr double a = 0.08;  // about the last dozen frames
    work_ema_ = work_ema_ > 0 ? (1 - a) * work_ema_ + a * work : work;
    if (interval > 0)
        interval_ema_ = interval_ema_ > 0 ? (1 - a) * interval_ema_ + a * interval : interval;
    if (record) {
        work_.push_back(work);
        interval_.push_back(interval);
    }
}

const char* FrameStats::part_name(Part part) {
    switch (part) {
    case Events: return "events";
    case BuildUi: return "build_ui";
    case DrawUi: return "draw_ui";
    case Swap: return "swap";
    default: return "?";
    }
}

FrameStats::Summary FrameStats::summary() const {
    Summary s;
    s.frames = work_.size();
    if (work_.empty()) return s;
    std::vector<double> sorted = work_;
    std::sort(sorted.begin(), sorted.end());
    auto pct = [&](double q) {
        return sorted[std::min(sorted.size() - 1,
                               std::size_t(q * double(sorted.size() - 1) + 0.5))];
    };
    s.mean_ms = std::accumulate(work_.begin(), work_.end(), 0.0) / double(work_.size()) * 1000;
    s.p50_ms = pct(0.5) * 1000;
    s.p95_ms = pct(0.95) * 1000;
    s.max_ms = sorted.back() * 1000;
    s.mean_interval_ms =
        std::accumulate(interval_.begin(), interval_.end(), 0.0) / double(interval_.size()) * 1000;
    s.fps = s.mean_interval_ms > 0 ? 1000.0 / s.mean_interval_ms : 0;
    return s;
}

}  // namespace fsot::studio
