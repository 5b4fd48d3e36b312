#pragma once
#include <vector>

#include "ui/layout_probe.h"

namespace fsot::ui {

// The running optimization's error: the sliced loss the optimizer minimises (measured a
// few times a second) and the RMS step of every published snapshot.
struct ConvergenceSeries {
    std::vector<float> iteration, seconds, step;            // RMS displacement per snapshot
    std::vector<float> loss_iteration, loss_seconds, loss;  // sliced loss (paper eq. 7)
};

struct ConvergencePanelState {
    bool log_x = false;
    int measure = 0;  // 0: sliced loss, 1: RMS step
};

// Error against iterations and against optimizer time, side by side. Without a loss (pixel
// classes) only the RMS step is offered.
void convergence_panel(ConvergencePanelState& state, const ConvergenceSeries& series,
                       bool loss_available, LayoutProbe* probe);

}  // namespace fsot::ui
