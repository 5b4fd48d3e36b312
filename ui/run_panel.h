#pragma once
#include <string>

#include "core/scene.h"
#include "ui/commands.h"
#include "ui/layout_probe.h"
#include "ui/run_status.h"

namespace fsot::ui {

struct RunPanelState {
    int gesture = 0;             // counts slider drags, one undo entry each
    bool stop_at_target = true;  // pause at the scene's iteration count (else run on)
};

// "12 s", "3 min 20 s", "1 h 05 min": a duration for people.
std::string format_duration(double seconds);
// The convergence indicator's one-line text and its rule, for the panel and the status bar.
std::string convergence_text(const RunStatus& status);
const char* convergence_rule_text();

// Play, pause, single step, reset, reseed; the per-frame step budget; iteration count,
// iterations per second and the current error; the scene's optimizer settings.
void run_panel(RunPanelState& state, const RunStatus& status, const Scene& scene,
               CommandQueue& commands, LayoutProbe* probe);

}  // namespace fsot::ui
