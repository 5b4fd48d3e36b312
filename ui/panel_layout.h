#pragma once
#include <imgui.h>

namespace fsot::ui {

struct PanelRect {
    ImVec2 pos, size;
};

// The studio's tiled layout for a work area (the window below the menu bar): controls on
// the left, the points view in the middle with the convergence plots under it, spectra on
// the right, a status bar along the bottom. Fixed, so that every run (and every test) finds
// each panel in the same place.
struct PanelLayout {
    PanelRect optimizer, classes, points, convergence, spectra, status;
};

// `optimizer_height`: what the optimizer panel's content needs (0: a default), so that it
// grows when its settings are expanded and the class editor takes the rest.
PanelLayout default_layout(ImVec2 work_pos, ImVec2 work_size, float optimizer_height = 0);

// Begins a tiled panel window at `rect` (not movable or resizable by the user). Its
// background is the framebuffer's clear colour (the style's WindowBg), not a fill.
bool begin_panel(const char* title, const PanelRect& rect, ImGuiWindowFlags extra_flags = 0);

}  // namespace fsot::ui
