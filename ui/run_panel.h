#pragma once
#include "core/scene.h"
#include "ui/commands.h"
#include "ui/run_status.h"

namespace fsot::ui {

struct RunPanelState {
    int gesture = 0;  // counts slider drags, one undo entry each
};

// Play, pause, single step, reset, reseed; the per-frame step budget; iteration count,
// iterations per second and the current error; the scene's optimizer settings.
void run_panel(RunPanelState& state, const RunStatus& status, const Scene& scene,
               CommandQueue& commands);

}  // namespace fsot::ui
