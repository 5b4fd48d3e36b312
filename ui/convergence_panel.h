#pragma once
#include <vector>

namespace fsot::ui {

// The running optimization's error (RMS step) per recorded snapshot.
struct ConvergenceSeries {
    std::vector<float> iteration, seconds, error;
};

struct ConvergencePanelState {
    bool log_x = false;
};

// Error against iterations and against optimizer time, side by side.
void convergence_panel(ConvergencePanelState& state, const ConvergenceSeries& series);

}  // namespace fsot::ui
