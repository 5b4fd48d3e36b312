#pragma once
#include "core/scene.h"
#include "ui/class_panel.h"

namespace fsot::ui {

// The selected class's function: its type, presets, the curve widget and the subclass sizes
// it makes. Edits are checked with the loader's validation before they are sent; refused ones
// stay as a draft in `state` with the reason shown.
void function_editor(ClassPanelState& state, const Scene& scene, int class_index,
                     CommandQueue& commands, LayoutProbe* probe);

}  // namespace fsot::ui
