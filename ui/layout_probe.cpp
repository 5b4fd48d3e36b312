#include "ui/layout_probe.h"

#include <algorithm>
#include <cctype>

namespace fsot::ui {

const char* to_string(WidgetKind kind) {
    switch (kind) {
    case WidgetKind::Menu: return "menu";
    case WidgetKind::MenuItem: return "menu_item";
    case WidgetKind::Handle: return "handle";
    default: return "widget";
    }
}

void LayoutProbe::record(const std::string& name, ImVec2 min, ImVec2 max) {
    if (!rects_.emplace(name, Rect{min.x, min.y, max.x, max.y}).second) duplicates_.push_back(name);
}

void LayoutProbe::record_widget(const std::string& name, WidgetKind kind) {
    record_widget(name, ImGui::GetItemRectMin(), ImGui::GetItemRectMax(), kind);
}

void LayoutProbe::record_widget(const std::string& name, ImVec2 min, ImVec2 max, WidgetKind kind,
                                bool clip) {
    ImVec2 lo = min, hi = max;
    if (clip) {
        ImDrawList* draw = ImGui::GetWindowDrawList();
        const ImVec2 clip_min = draw->GetClipRectMin(), clip_max = draw->GetClipRectMax();
        lo = ImVec2(std::max(min.x, clip_min.x), std::max(min.y, clip_min.y));
        hi = ImVec2(std::min(max.x, clip_max.x), std::min(max.y, clip_max.y));
    }
    // Less than a few pixels showing: a click there could land on a neighbour.
    if (hi.x - lo.x < 3 || hi.y - lo.y < 3) return;
    if (!widgets_.emplace(name, kind).second) {
        duplicates_.push_back(name);
        return;
    }
    rects_[name] = {lo.x, lo.y, hi.x, hi.y};
}

void LayoutProbe::clear() {
    rects_.clear();
    widgets_.clear();
    duplicates_.clear();
}

std::string probe_slug(const std::string& label) {
    std::string out;
    for (unsigned char c : label) {
        if (std::isalnum(c))
            out += char(std::tolower(c));
        else if (!out.empty() && out.back() != '_')
            out += '_';
    }
    while (!out.empty() && out.back() == '_') out.pop_back();
    return out.empty() ? "item" : out;
}

}  // namespace fsot::ui
