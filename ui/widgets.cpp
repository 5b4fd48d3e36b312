#include "ui/widgets.h"

#include <cmath>
#include <cstdio>

namespace fsot::ui {

void row_label(const char* label, float label_width) {
    ImGui::AlignTextToFramePadding();
    ImGui::TextColored(theme_vec4(ThemeColor::TextDim), "%s", label);
    ImGui::SameLine(label_width);
    ImGui::SetNextItemWidth(-1);
}

void help_marker(const char* text) {
    ImGui::SameLine();
    ImGui::TextDisabled("(?)");
    if (ImGui::IsItemHovered()) {
        ImGui::BeginTooltip();
        ImGui::PushTextWrapPos(ImGui::GetFontSize() * 28);
        ImGui::TextUnformatted(text);
        ImGui::PopTextWrapPos();
        ImGui::EndTooltip();
    }
}

void color_swatch(Rgb color, float size) {
    ImVec2 p = ImGui::GetCursorScreenPos();
    float pad = (ImGui::GetFrameHeight() - size) / 2;
    ImGui::GetWindowDrawList()->AddRectFilled(
        ImVec2(p.x, p.y + pad), ImVec2(p.x + size, p.y + pad + size),
        ImGui::ColorConvertFloat4ToU32(ImVec4(color.r, color.g, color.b, 1)), 3.0f);
    ImGui::Dummy(ImVec2(size, ImGui::GetFrameHeight()));
}

bool accent_button(const char* label, ImVec2 size) {
    ImVec4 a = theme_vec4(ThemeColor::Accent);
    ImGui::PushStyleColor(ImGuiCol_Button, ImVec4(a.x * 0.75f, a.y * 0.75f, a.z * 0.75f, 1));
    ImGui::PushStyleColor(ImGuiCol_ButtonHovered, ImVec4(a.x * 0.9f, a.y * 0.9f, a.z * 0.9f, 1));
    ImGui::PushStyleColor(ImGuiCol_ButtonActive, a);
    ImGui::PushStyleColor(ImGuiCol_Text, ImVec4(1, 1, 1, 1));
    bool pressed = ImGui::Button(label, size);
    ImGui::PopStyleColor(4);
    return pressed;
}

void section_title(const char* title) {
    ImGui::Spacing();
    ImGui::TextColored(theme_vec4(ThemeColor::TextDim), "%s", title);
    ImVec2 p = ImGui::GetCursorScreenPos();
    float w = ImGui::GetContentRegionAvail().x;
    ImGui::GetWindowDrawList()->AddLine(ImVec2(p.x, p.y - 2), ImVec2(p.x + w, p.y - 2),
                                        theme_u32(ThemeColor::Grid, 0.6f));
    ImGui::Spacing();
}

std::string compact_count(double v) {
    char buf[32];
    double a = std::abs(v);
    if (a >= 1e6)
        std::snprintf(buf, sizeof buf, "%.3gM", v / 1e6);
    else if (a >= 1e4)
        std::snprintf(buf, sizeof buf, "%.3gk", v / 1e3);
    else
        std::snprintf(buf, sizeof buf, "%.0f", v);
    return buf;
}

}  // namespace fsot::ui
