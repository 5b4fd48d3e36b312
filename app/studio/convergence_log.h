#pragma once
#include <cstddef>
#include <cstdint>

#include "ui/convergence_panel.h"

namespace fsot::studio {

// Error against iterations and time, one sample per published snapshot. Long runs are
// thinned (every other sample dropped when full) so memory and drawing stay bounded while
// the whole run stays visible.
class ConvergenceLog {
  public:
    // A reset (the iteration count went down) starts a new log.
    void add(std::uint64_t iteration, double seconds, double step);
    void add_loss(std::uint64_t iteration, double seconds, double loss);
    void clear();
    const ui::ConvergenceSeries& series() const { return series_; }

  private:
    static constexpr std::size_t kCapacity = 4096;
    ui::ConvergenceSeries series_;
    std::uint64_t last_iteration_ = 0, last_loss_iteration_ = 0;
    std::size_t stride_ = 1, skipped_ = 0;
};

}  // namespace fsot::studio
