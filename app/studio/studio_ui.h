#pragma once
#include "app/studio/studio_context.h"

namespace fsot::studio {

// Builds this frame's UI: menu bar, the tiled panels, popups. Reads the context, pushes
// commands; changes nothing else but widget state.
void draw_ui(StudioContext& context);

}  // namespace fsot::studio
