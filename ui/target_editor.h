#pragma once
#include "core/scene.h"
#include "ui/class_panel.h"

namespace fsot::ui {

// The selected class's target: uniform, one channel of an image (path, channel, invert,
// gamma) or a mixture of uniform and image components. An image path is applied with
// SetTargetImage, which loads the image first so that a bad file is reported and not kept.
void target_editor(ClassPanelState& state, const Scene& scene, int class_index,
                   CommandQueue& commands, FileRequests& files, LayoutProbe* probe);

}  // namespace fsot::ui
