#include "ui/points_panel.h"

#include <algorithm>
#include <cmath>
#include <string>

#include "ui/class_palette.h"
#include "ui/widgets.h"

namespace fsot::ui {
namespace {

// The toolbar's controls flow left to right and wrap on a narrow panel.
void toolbar(PointsViewState& state, const Scene& scene, const PointsViewInfo& info,
             LayoutProbe* probe) {
    const float font = ImGui::GetFontSize(), spacing = ImGui::GetStyle().ItemSpacing.x;
    FlowRow row;
    row.next(ImGui::CalcTextSize("Size").x + spacing + font * 6);
    ImGui::AlignTextToFramePadding();
    ImGui::TextColored(theme_vec4(ThemeColor::TextDim), "Size");
    ImGui::SameLine();
    ImGui::SetNextItemWidth(font * 6);
    ImGui::SliderFloat("##size", &state.size_factor, 0.25f, 3.0f, "%.2fx",
                       ImGuiSliderFlags_Logarithmic);
    probe_widget(probe, "points.size");
    if (ImGui::IsItemHovered())
        ImGui::SetTooltip("sprite size, times the automatic size (which follows the density)");
    row.next(checkbox_width("Tile 3x3"));
    if (ImGui::Checkbox("Tile 3x3", &state.tiled)) state.camera = PointViewCamera{};
    probe_widget(probe, "points.tile");
    if (ImGui::IsItemHovered()) ImGui::SetTooltip("preview the set tiled toroidally (T)");
    row.next(checkbox_width("Paper"));
    ImGui::BeginDisabled(!info.has_paper);
    ImGui::Checkbox("Paper", &state.paper);
    ImGui::EndDisabled();
    probe_widget(probe, "points.paper");
    if (ImGui::IsItemHovered(ImGuiHoveredFlags_AllowWhenDisabled))
        ImGui::SetTooltip(info.has_paper
                              ? "the stippling as printed: ink dots on white (lights on black) "
                                "over the image's rectangle, dots of the drawing's size"
                              : "for stippling scenes (open an image)");
    const bool paper = info.has_paper && state.paper;
    row.next(checkbox_width("Target underlay"));
    ImGui::BeginDisabled(!info.has_underlay || paper);
    ImGui::Checkbox("Target underlay", &state.underlay);
    ImGui::EndDisabled();
    probe_widget(probe, "points.underlay");
    row.next(button_width("Fit"));
    if (ImGui::Button("Fit")) state.camera = PointViewCamera{};
    probe_widget(probe, "points.fit");
    const std::string count = info.shown == info.total ? std::to_string(info.total) + " points"
                                                       : std::to_string(info.shown) + " of " +
                                                             std::to_string(info.total) + " points";
    const float tw = ImGui::CalcTextSize(count.c_str()).x;
    row.next(tw);
    ImGui::SetCursorPosX(
        std::max(ImGui::GetCursorPosX(), ImGui::GetWindowContentRegionMax().x - tw));
    ImGui::TextColored(theme_vec4(ThemeColor::TextDim), "%s", count.c_str());

    PointFilter& f = state.filter;
    f.class_visible.resize(scene.classes.size(), true);
    FlowRow classes;
    for (int t = 0; t < int(scene.classes.size()); ++t) {
        ImGui::PushID(t);
        Rgb c = class_color(scene.classes[t].name, t);
        ImGui::PushStyleColor(ImGuiCol_CheckMark, ImVec4(c.r, c.g, c.b, 1));
        bool visible = f.class_visible[t];
        classes.next(checkbox_width(scene.classes[t].name.c_str()));
        if (ImGui::Checkbox(scene.classes[t].name.c_str(), &visible)) f.class_visible[t] = visible;
        probe_widget(probe, "points.class." + std::to_string(t) + ".visible");
        ImGui::PopStyleColor();
        ImGui::PopID();
    }
    classes.next(checkbox_width("Only subclass"));
    ImGui::Checkbox("Only subclass", &f.only_subclass);
    probe_widget(probe, "points.only_subclass");
    if (ImGui::IsItemHovered()) ImGui::SetTooltip("show only the points with w_t(c_i) > z");
    if (f.only_subclass) {
        f.subclass_class = std::clamp(f.subclass_class, 0, int(scene.classes.size()) - 1);
        classes.next(font * 6);
        ImGui::SetNextItemWidth(font * 6);
        std::vector<std::string> names;
        for (const ClassSpec& c : scene.classes) names.push_back(c.name);
        combo("##subclass", &f.subclass_class, names, probe, "points.subclass_class");
        classes.next(font * 7);
        ImGui::SetNextItemWidth(std::max(font * 7, ImGui::GetContentRegionAvail().x));
        float z = float(f.subclass_threshold);
        if (ImGui::SliderFloat("##z", &z, 0.0f, 0.999f, "z = %.3f")) f.subclass_threshold = z;
        probe_widget(probe, "points.subclass_threshold");
    }
}

// Unit-square outline and, when tiled, the tile seams: a handful of lines over the image.
void overlay(ImDrawList* draw, ImVec2 origin, const ViewMapping& m, bool tiled) {
    auto px = [&](double x, double y) {
        return ImVec2(origin.x + float(m.to_pixel_x(x)), origin.y + float(m.to_pixel_y(y)));
    };
    if (tiled)
        for (int k = -1; k <= 2; ++k) {
            draw->AddLine(px(k, -1), px(k, 2), theme_u32(ThemeColor::Grid, 0.5f));
            draw->AddLine(px(-1, k), px(2, k), theme_u32(ThemeColor::Grid, 0.5f));
        }
    draw->AddRect(px(0, 1), px(1, 0), theme_u32(ThemeColor::Grid, 0.9f));
}

}  // namespace

float point_radius_px(const PointsViewState& state, const ViewMapping& mapping, std::size_t n) {
    double spacing = mapping.scale / std::sqrt(double(std::max<std::size_t>(n, 1)));
    return std::clamp(float(0.32 * spacing) * state.size_factor, 0.2f, 40.0f);
}

void points_panel(PointsViewState& state, const Scene& scene, const PointsViewInfo& info,
                  LayoutProbe* probe) {
    toolbar(state, scene, info, probe);
    ImVec2 size = ImGui::GetContentRegionAvail();
    size.x = std::max(size.x, 16.0f);
    size.y = std::max(size.y, 16.0f);
    state.view_width = int(size.x);
    state.view_height = int(size.y);
    const ImVec2 origin = ImGui::GetCursorScreenPos();
    ImGui::InvisibleButton("##view", size,
                           ImGuiButtonFlags_MouseButtonLeft | ImGuiButtonFlags_MouseButtonRight |
                               ImGuiButtonFlags_MouseButtonMiddle);
    ImDrawList* draw = ImGui::GetWindowDrawList();
    const ImVec2 corner(origin.x + size.x, origin.y + size.y);
    state.view_min = origin;
    state.view_max = corner;
    if (info.draw) {
        draw->AddCallback(info.draw, info.draw_data);
        draw->AddCallback(ImDrawCallback_ResetRenderState, nullptr);
    }
    probe_widget(probe, "points.view");
    const bool tiled = state.tiled && !(info.has_paper && state.paper);  // paper is one sheet
    const ImGuiIO& io = ImGui::GetIO();
    const double w = state.view_width, h = state.view_height;
    if (ImGui::IsItemActive() && (io.MouseDelta.x != 0 || io.MouseDelta.y != 0))
        pan_by(state.camera, io.MouseDelta.x, io.MouseDelta.y, w, h, tiled);
    if (ImGui::IsItemHovered()) {
        if (io.MouseWheel != 0)
            zoom_about(state.camera, io.MousePos.x - origin.x, io.MousePos.y - origin.y,
                       std::pow(1.15, double(io.MouseWheel)), w, h, tiled);
        if (ImGui::IsMouseDoubleClicked(ImGuiMouseButton_Left)) state.camera = PointViewCamera{};
    }
    draw->PushClipRect(origin, corner, true);
    if (!(info.has_paper && state.paper))
        overlay(draw, origin, map_view(state.camera, w, h, tiled), tiled);
    draw->PopClipRect();
    // The mouse hint shows while the mouse is over the view, so it never covers points in
    // screenshots.
    if (ImGui::IsItemHovered()) {
        const char* hint = "wheel: zoom   drag: pan   double-click: fit";
        draw->AddText(ImVec2(origin.x + 8, origin.y + size.y - ImGui::GetFontSize() - 6),
                      theme_u32(ThemeColor::TextDim, 0.8f), hint);
    }
}

}  // namespace fsot::ui
