#include "ui/widgets.h"

#include <algorithm>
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

bool combo(const char* id, int* index, const std::vector<std::string>& items, LayoutProbe* probe,
           const std::string& name) {
    const int n = int(items.size());
    const char* preview = *index >= 0 && *index < n ? items[*index].c_str() : "";
    const bool open = ImGui::BeginCombo(id, preview);
    probe_widget(probe, name);
    if (!open) return false;
    bool changed = false;
    std::vector<std::string> slugs;
    for (int k = 0; k < n; ++k) {
        ImGui::PushID(k);
        if (ImGui::Selectable(items[k].c_str(), k == *index) && k != *index) {
            *index = k;
            changed = true;
        }
        // Entries of the same label (two classes of one name) stay apart by their index.
        std::string slug = probe_slug(items[k]);
        if (std::find(slugs.begin(), slugs.end(), slug) != slugs.end())
            slug += "_" + std::to_string(k);
        slugs.push_back(slug);
        probe_widget(probe, name + "." + slug);
        ImGui::PopID();
    }
    ImGui::EndCombo();
    return changed;
}

bool begin_menu(const char* label, LayoutProbe* probe, const std::string& name, WidgetKind kind) {
    const ImVec2 at = ImGui::GetCursorScreenPos();
    // A menu bar's header is its label; a submenu's is a whole row of its menu.
    const bool in_bar = kind == WidgetKind::Menu;
    const ImVec2 size(in_bar ? ImGui::CalcTextSize(label).x + ImGui::GetStyle().ItemSpacing.x
                             : ImGui::GetContentRegionAvail().x,
                      in_bar ? ImGui::GetFrameHeight() : ImGui::GetTextLineHeight());
    const bool open = ImGui::BeginMenu(label);
    if (probe) {
        // An open menu's last item is its popup window, so the header's rectangle is the
        // one it was drawn in.
        if (open)
            probe->record_widget(name, at, ImVec2(at.x + size.x, at.y + size.y), kind, false);
        else
            probe->record_widget(name, kind);
    }
    return open;
}

void FlowRow::next(float width) {
    if (!first_) {
        const float right = ImGui::GetItemRectMax().x + ImGui::GetStyle().ItemSpacing.x + width;
        const float edge = ImGui::GetWindowPos().x + ImGui::GetWindowContentRegionMax().x;
        if (right <= edge) ImGui::SameLine();
    }
    first_ = false;
}

float checkbox_width(const char* label) {
    return ImGui::GetFrameHeight() + ImGui::GetStyle().ItemInnerSpacing.x +
           ImGui::CalcTextSize(label, nullptr, true).x;
}

float button_width(const char* label) {
    return ImGui::CalcTextSize(label, nullptr, true).x + 2 * ImGui::GetStyle().FramePadding.x;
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
