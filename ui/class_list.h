#pragma once
#include "core/scene.h"
#include "ui/class_panel.h"

namespace fsot::ui {

// The table of classes: colour, name, weight, remove; and an "Add class" button. Clicking a
// row selects the class for the editors below it.
void class_list(ClassPanelState& state, const Scene& scene, CommandQueue& commands);

}  // namespace fsot::ui
