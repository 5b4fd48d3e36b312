#pragma once
#include <vector>

#include "app/studio/studio_context.h"
#include "app/studio/window.h"

namespace fsot::studio {

// Keyboard shortcuts (Help > Keys lists them) for this frame's key presses. None act while a
// text field has the keyboard or a popup is open.
void handle_shortcuts(StudioContext& context, const std::vector<Window::KeyPress>& presses);

}  // namespace fsot::studio
