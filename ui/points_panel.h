#pragma once
#include <imgui.h>

#include <cstddef>

#include "core/scene.h"
#include "ui/layout_probe.h"
#include "ui/point_style.h"
#include "ui/view_mapping.h"

namespace fsot::ui {

struct PointsViewState {
    PointViewCamera camera;
    float size_factor = 1.0f;  // multiplies the automatic sprite radius
    bool tiled = false;        // 3x3 toroidal tiling preview
    bool underlay = true;      // the target density under the points
    bool paper = true;         // stipplings: ink dots on paper, as `fsot stipple` draws them
    PointFilter filter;

    // Written by the panel each frame for the app: where the view is (screen pixels).
    ImVec2 view_min, view_max;
    int view_width = 0, view_height = 0;
};

struct PointsViewInfo {
    // Draws the points into the view rectangle, called back from ImGui's renderer at the
    // right place in the panel's draw order (the GL state is restored after it).
    ImDrawCallback draw = nullptr;
    void* draw_data = nullptr;
    std::size_t shown = 0, total = 0;
    bool has_underlay = false;  // some class has an image target
    bool has_paper = false;     // the scene is a stippling: the paper view can show it
};

// Sprite radius in pixels: about a third of the mean spacing of n points at this zoom, so
// that points neither vanish nor merge, times the user's size factor. Below a pixel the
// renderer turns the rest of the size into opacity (density-adaptive sprites).
float point_radius_px(const PointsViewState& state, const ViewMapping& mapping, std::size_t n);

// The points view: toolbar (size, tiling, underlay, fit; per-class visibility, "only this
// subclass") above the rendered image; wheel zooms about the cursor, drag pans, double-click
// fits.
void points_panel(PointsViewState& state, const Scene& scene, const PointsViewInfo& info,
                  LayoutProbe* probe);

}  // namespace fsot::ui
