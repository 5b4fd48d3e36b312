#pragma once
#include <imgui.h>

#include "ui/layout_probe.h"

namespace fsot::ui {

struct PanelRect {
    ImVec2 pos, size;
};

// The studio's tiled layout for a work area (the window below the menu bar): controls on
// the left, the points view in the middle with the convergence plots under it, spectra on
// the right, a status bar along the bottom. The same in every run unless the user drags the
// seams between panels (the app remembers where, between runs).
struct PanelLayout {
    PanelRect optimizer, classes, points, convergence, spectra, status;
};

// Sizes the user chose by dragging a seam, in pixels; 0 = automatic (a share of the window;
// for the optimizer panel, the height of its content).
struct LayoutSizes {
    float left = 0, right = 0, plots = 0, optimizer = 0;
    bool operator==(const LayoutSizes& o) const {
        return left == o.left && right == o.right && plots == o.plots && optimizer == o.optimizer;
    }
    bool operator!=(const LayoutSizes& o) const { return !(*this == o); }
};

// `optimizer_fit`: what the optimizer panel's content needs (0: a default), so that it grows
// when its settings are expanded and the class editor takes the rest. Sizes are kept within
// limits that leave every panel usable, whatever the window.
PanelLayout default_layout(ImVec2 work_pos, ImVec2 work_size, float optimizer_fit = 0,
                           const LayoutSizes& sizes = {});

// Begins a tiled panel window at `rect` (not movable or resizable by ImGui itself). Its
// background is the framebuffer's clear colour (the style's WindowBg), not a fill.
bool begin_panel(const char* title, const PanelRect& rect, ImGuiWindowFlags extra_flags = 0);

// The seams between panels as splitters (ImGui 1.86 has no docking): drag one to resize
// the panels on either side, double-click it to make that size automatic again. Call after
// the panels, so that the splitters lie on top of them. Recorded as "layout.split_left",
// "layout.split_right", "layout.split_plots" and "layout.split_optimizer".
void layout_splitters(const PanelLayout& layout, LayoutSizes& sizes, LayoutProbe* probe);

}  // namespace fsot::ui
