#pragma once
#include "core/scene.h"
#include "ui/class_panel.h"

namespace fsot::ui {

// The table of classes: colour, name, weight, remove; and an "Add class" button. Clicking a
// row selects the class for the editors below it.
// `state.selected` may name a class the scene does not have yet (one just added): readers
// clamp it to the scene's classes.
void class_list(ClassPanelState& state, const Scene& scene, CommandQueue& commands,
                LayoutProbe* probe);

}  // namespace fsot::ui
