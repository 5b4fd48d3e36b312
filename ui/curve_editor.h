#pragma once
#include <imgui.h>

#include <cstddef>
#include <string>

#include "core/class_function.h"
#include "ui/layout_probe.h"
#include "ui/theme.h"

namespace fsot::ui {

// What the curve widget remembers between frames (owned by the panel's state, never static).
struct CurveEditorState {
    int dragging = -1;               // handle under the mouse button, or -1
    int gesture = 0;                 // counts drags, so that each drag becomes one undo entry
    float grab_dx = 0, grab_dy = 0;  // handle minus mouse at the press: a click moves nothing
};

// Draws class function w(c) over the point-index axis and edits it: drag a handle (control
// point, or a box edge), double-click empty space to add a control point, right-click a
// point to remove it. Dragging near w = 0 or 1 snaps there, so the maximum can be made
// exactly 1. Returns true when `f` changed this frame (ImGui's convention).
//
// `probe`, when given, receives the screen rectangles "<probe_name>.area" and
// "<probe_name>.handle.<k>" for tests that drive the window.
bool curve_editor(const char* id, CurveEditorState& state, ClassFunction& f,
                  std::size_t point_count, ImVec2 size, Rgb color, LayoutProbe* probe = nullptr,
                  const std::string& probe_name = "");

}  // namespace fsot::ui
