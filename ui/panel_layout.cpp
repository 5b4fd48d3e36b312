#include "ui/panel_layout.h"

#include <algorithm>

namespace fsot::ui {

PanelLayout default_layout(ImVec2 pos, ImVec2 size, float optimizer_height) {
    const float font = ImGui::GetFontSize();
    const float status_h = font + 12;
    const float left_w = std::clamp(size.x * 0.25f, 330.0f, 420.0f);
    const float right_w = std::clamp(size.x * 0.27f, 340.0f, 460.0f);
    const float body_h = size.y - status_h;
    const float wanted = optimizer_height > 0 ? optimizer_height : font * 20.5f;
    const float optimizer_h = std::clamp(wanted, font * 8.0f, body_h * 0.62f);
    const float plots_h = std::clamp(body_h * 0.24f, 150.0f, 260.0f);
    const float mid_w = std::max(size.x - left_w - right_w, 200.0f);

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

}  // namespace fsot::ui
