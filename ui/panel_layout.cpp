#include "ui/panel_layout.h"

#include <algorithm>
#include <string>
#include <utility>

#include "ui/theme.h"

namespace fsot::ui {
namespace {

constexpr float kSplitterPx = 6;

float chosen(float size, float automatic, float lo, float hi) {
    return std::clamp(size > 0 ? size : automatic, lo, std::max(lo, hi));
}

// One seam: a thin window over it with an invisible button. `vertical` seams move along x.
// Returns the drag since the last frame (pixels), and sets `reset` on a double-click.
float splitter(const char* id, ImVec2 pos, ImVec2 size, bool vertical, bool* reset,
               LayoutProbe* probe, const char* name) {
    ImGui::SetNextWindowPos(pos, ImGuiCond_Always);
    ImGui::SetNextWindowSize(size, ImGuiCond_Always);
    ImGui::PushStyleVar(ImGuiStyleVar_WindowPadding, ImVec2(0, 0));
    ImGui::PushStyleVar(ImGuiStyleVar_WindowMinSize, ImVec2(1, 1));
    ImGui::PushStyleVar(ImGuiStyleVar_WindowBorderSize, 0);
    const ImGuiWindowFlags flags = ImGuiWindowFlags_NoDecoration | ImGuiWindowFlags_NoBackground |
                                   ImGuiWindowFlags_NoSavedSettings | ImGuiWindowFlags_NoMove |
                                   ImGuiWindowFlags_NoNav | ImGuiWindowFlags_NoFocusOnAppearing;
    float drag = 0;
    if (ImGui::Begin(id, nullptr, flags)) {
        ImGui::InvisibleButton("##seam", size);
        probe_widget(probe, name);
        const bool hot = ImGui::IsItemHovered() || ImGui::IsItemActive();
        if (hot)
            ImGui::SetMouseCursor(vertical ? ImGuiMouseCursor_ResizeEW : ImGuiMouseCursor_ResizeNS);
        if (ImGui::IsItemActive())
            drag = vertical ? ImGui::GetIO().MouseDelta.x : ImGui::GetIO().MouseDelta.y;
        if (ImGui::IsItemHovered() && ImGui::IsMouseDoubleClicked(ImGuiMouseButton_Left))
            *reset = true;
        if (hot) {
            const ImVec2 a = ImGui::GetItemRectMin(), b = ImGui::GetItemRectMax();
            const ImVec2 c((a.x + b.x) / 2, (a.y + b.y) / 2);
            ImGui::GetWindowDrawList()->AddLine(vertical ? ImVec2(c.x, a.y) : ImVec2(a.x, c.y),
                                                vertical ? ImVec2(c.x, b.y) : ImVec2(b.x, c.y),
                                                theme_u32(ThemeColor::Accent), 2.0f);
        }
    }
    ImGui::End();
    ImGui::PopStyleVar(3);
    return drag;
}

}  // namespace

PanelLayout default_layout(ImVec2 pos, ImVec2 size, float optimizer_fit, const LayoutSizes& s) {
    const float font = ImGui::GetFontSize();
    const float status_h = font + 12;
    const float body_h = size.y - status_h;
    // Each side keeps at least about 22 characters; the points view at least 12.
    const float side_min = font * 16, mid_min = font * 12;
    const float left_w = chosen(s.left, std::clamp(size.x * 0.25f, font * 22, font * 28), side_min,
                                size.x - side_min - mid_min);
    const float right_w = chosen(s.right, std::clamp(size.x * 0.27f, font * 22.7f, font * 30.7f),
                                 side_min, size.x - left_w - mid_min);
    const float fit = optimizer_fit > 0 ? optimizer_fit : font * 20.5f;
    const float optimizer_h =
        chosen(s.optimizer, std::min(fit, body_h * 0.62f), font * 6, body_h - font * 8);
    const float plots_h = chosen(s.plots, std::clamp(body_h * 0.24f, font * 10, font * 17.3f),
                                 font * 6, body_h - font * 8);
    const float mid_w = std::max(size.x - left_w - right_w, mid_min);

    PanelLayout l;
    l.optimizer = {pos, ImVec2(left_w, optimizer_h)};
    l.classes = {ImVec2(pos.x, pos.y + optimizer_h), ImVec2(left_w, body_h - optimizer_h)};
    l.points = {ImVec2(pos.x + left_w, pos.y), ImVec2(mid_w, body_h - plots_h)};
    l.convergence = {ImVec2(pos.x + left_w, pos.y + body_h - plots_h), ImVec2(mid_w, plots_h)};
    l.spectra = {ImVec2(pos.x + left_w + mid_w, pos.y), ImVec2(size.x - left_w - mid_w, body_h)};
    l.status = {ImVec2(pos.x, pos.y + body_h), ImVec2(size.x, status_h)};
    return l;
}

bool begin_panel(const char* title, const PanelRect& rect, ImGuiWindowFlags extra_flags) {
    ImGui::SetNextWindowPos(rect.pos, ImGuiCond_Always);
    ImGui::SetNextWindowSize(rect.size, ImGuiCond_Always);
    const ImGuiWindowFlags flags = ImGuiWindowFlags_NoMove | ImGuiWindowFlags_NoResize |
                                   ImGuiWindowFlags_NoCollapse | ImGuiWindowFlags_NoSavedSettings |
                                   ImGuiWindowFlags_NoBringToFrontOnFocus | extra_flags;
    // Tiled panels cover the window, so the frame's clear colour is their background: a
    // transparent WindowBg makes ImGui skip the fill (llvmpipe is fill-rate bound, and a
    // clear costs next to nothing). Only Begin draws the background.
    ImVec4 bg = ImGui::GetStyleColorVec4(ImGuiCol_WindowBg);
    bg.w = 0.0f;
    ImGui::PushStyleColor(ImGuiCol_WindowBg, bg);
    const bool open = ImGui::Begin(title, nullptr, flags);
    ImGui::PopStyleColor();
    return open;
}

void layout_splitters(const PanelLayout& l, LayoutSizes& sizes, LayoutProbe* probe) {
    const float h = kSplitterPx / 2;
    bool reset = false;
    // Left | middle
    float d = splitter("##split_left", ImVec2(l.points.pos.x - h, l.points.pos.y),
                       ImVec2(kSplitterPx, l.points.size.y + l.convergence.size.y), true, &reset,
                       probe, "layout.split_left");
    if (d != 0) sizes.left = l.optimizer.size.x + d;
    if (std::exchange(reset, false)) sizes.left = 0;
    // Middle | right
    d = splitter("##split_right", ImVec2(l.spectra.pos.x - h, l.spectra.pos.y),
                 ImVec2(kSplitterPx, l.spectra.size.y), true, &reset, probe, "layout.split_right");
    if (d != 0) sizes.right = l.spectra.size.x - d;
    if (std::exchange(reset, false)) sizes.right = 0;
    // Points view / convergence plots
    d = splitter("##split_plots", ImVec2(l.convergence.pos.x, l.convergence.pos.y - h),
                 ImVec2(l.convergence.size.x, kSplitterPx), false, &reset, probe,
                 "layout.split_plots");
    if (d != 0) sizes.plots = l.convergence.size.y - d;
    if (std::exchange(reset, false)) sizes.plots = 0;
    // Optimizer / classes
    d = splitter("##split_optimizer", ImVec2(l.classes.pos.x, l.classes.pos.y - h),
                 ImVec2(l.classes.size.x, kSplitterPx), false, &reset, probe,
                 "layout.split_optimizer");
    if (d != 0) sizes.optimizer = l.optimizer.size.y + d;
    if (std::exchange(reset, false)) sizes.optimizer = 0;
}

}  // namespace fsot::ui
