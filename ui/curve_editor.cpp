#include "ui/curve_editor.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <vector>

#include "ui/curve_edit.h"

namespace fsot::ui {
namespace {

constexpr float kHandleRadius = 5.0f;
constexpr float kPickRadius = 10.0f;  // pixels within which the mouse grabs a handle
constexpr float kSnapPixels = 6.0f;   // w snaps to 0 or 1 this close to them
constexpr int kSmoothSamples = 160;

struct CurveFrame {
    ImVec2 p0, p1;  // plot area: c = 0 at p0.x, w = 1 at p0.y
    float x(double c) const { return p0.x + float(c) * (p1.x - p0.x); }
    float y(double w) const { return p1.y - float(w) * (p1.y - p0.y); }
    double c_of(float px) const { return (px - p0.x) / (p1.x - p0.x); }
    double w_of(float py) const { return (p1.y - py) / (p1.y - p0.y); }
};

// The function as a polyline from c = 0 to 1 (steps drawn as vertical risers).
std::vector<ImVec2> outline(const ClassFunction& f, const CurveFrame& fr) {
    std::vector<ImVec2> pts;
    auto step_to = [&](double c, double w) {
        if (!pts.empty()) pts.push_back(ImVec2(fr.x(c), pts.back().y));
        pts.push_back(ImVec2(fr.x(c), fr.y(w)));
    };
    switch (f.kind) {
    case ClassFunctionKind::Box:
        pts.push_back(ImVec2(fr.x(0), fr.y(0)));
        step_to(f.lo, 1);
        step_to(f.hi, 0);
        pts.push_back(ImVec2(fr.x(1), fr.y(0)));
        break;
    case ClassFunctionKind::Staircase:
        pts.push_back(ImVec2(fr.x(0), fr.y(0)));
        for (const auto& p : f.points) step_to(p.c, p.w);
        pts.push_back(ImVec2(fr.x(1), pts.back().y));
        break;
    case ClassFunctionKind::Linear:
        pts.push_back(ImVec2(fr.x(0), fr.y(f(0.0))));
        for (const auto& p : f.points) pts.push_back(ImVec2(fr.x(p.c), fr.y(p.w)));
        pts.push_back(ImVec2(fr.x(1), fr.y(f(1.0))));
        break;
    default:
        for (int k = 0; k <= kSmoothSamples; ++k) {
            double c = double(k) / kSmoothSamples;
            pts.push_back(ImVec2(fr.x(c), fr.y(f(std::min(c, 1.0 - 1e-12)))));
        }
    }
    return pts;
}

void draw_axes(ImDrawList* draw, const CurveFrame& fr, std::size_t n) {
    const ImU32 grid = theme_u32(ThemeColor::Grid, 0.5f), label = theme_u32(ThemeColor::TextDim);
    char buf[32];
    for (double w : {0.0, 0.25, 0.5, 0.75, 1.0}) {
        draw->AddLine(ImVec2(fr.p0.x, fr.y(w)), ImVec2(fr.p1.x, fr.y(w)), grid);
        if (w == 0.25 || w == 0.75) continue;
        std::snprintf(buf, sizeof buf, "%g", w);
        ImVec2 ts = ImGui::CalcTextSize(buf);
        draw->AddText(ImVec2(fr.p0.x - ts.x - 5, fr.y(w) - ts.y / 2), label, buf);
    }
    for (int k = 0; k <= 4; ++k) {
        double c = k / 4.0;
        draw->AddLine(ImVec2(fr.x(c), fr.p0.y), ImVec2(fr.x(c), fr.p1.y), grid);
        std::snprintf(buf, sizeof buf, "%zu", std::size_t(std::llround(c * double(n))));
        ImVec2 ts = ImGui::CalcTextSize(buf);
        float tx = std::clamp(fr.x(c) - ts.x / 2, fr.p0.x - 4, fr.p1.x - ts.x + 4);
        draw->AddText(ImVec2(tx, fr.p1.y + 3), label, buf);
    }
}

bool same_handles(const std::vector<CurveHandle>& a, const std::vector<CurveHandle>& b) {
    if (a.size() != b.size()) return false;
    for (std::size_t k = 0; k < a.size(); ++k)
        if (a[k].c != b[k].c || a[k].w != b[k].w) return false;
    return true;
}

}  // namespace

bool curve_editor(const char* id, CurveEditorState& state, ClassFunction& f,
                  std::size_t point_count, ImVec2 size, Rgb color, LayoutProbe* probe,
                  const std::string& probe_name) {
    ImGui::PushID(id);
    ImDrawList* draw = ImGui::GetWindowDrawList();
    const ImVec2 origin = ImGui::GetCursorScreenPos();
    if (size.x <= 0) size.x = ImGui::GetContentRegionAvail().x;
    const float font = ImGui::GetFontSize();
    CurveFrame fr;
    fr.p0 = ImVec2(origin.x + font * 2.2f, origin.y + font * 0.6f);
    fr.p1 = ImVec2(origin.x + size.x - font * 0.8f, origin.y + size.y - font * 1.5f);

    ImGui::InvisibleButton("##curve", size,
                           ImGuiButtonFlags_MouseButtonLeft | ImGuiButtonFlags_MouseButtonRight);
    const bool hovered = ImGui::IsItemHovered(), active = ImGui::IsItemActive();
    const ImVec2 mouse = ImGui::GetIO().MousePos;

    std::vector<CurveHandle> handles = curve_handles(f);
    int nearest = -1;
    float best = kPickRadius * kPickRadius;
    for (int k = 0; k < int(handles.size()); ++k) {
        float dx = fr.x(handles[k].c) - mouse.x, dy = fr.y(handles[k].w) - mouse.y;
        if (dx * dx + dy * dy <= best) {
            best = dx * dx + dy * dy;
            nearest = k;
        }
    }

    bool changed = false;
    if (ImGui::IsItemActivated() && ImGui::IsMouseClicked(ImGuiMouseButton_Left) && nearest >= 0) {
        state.dragging = nearest;
        state.grab_dx = fr.x(handles[nearest].c) - mouse.x;
        state.grab_dy = fr.y(handles[nearest].w) - mouse.y;
        ++state.gesture;
    }
    if (state.dragging >= 0 && (!active || !ImGui::IsMouseDown(ImGuiMouseButton_Left)))
        state.dragging = -1;
    if (state.dragging >= 0 && state.dragging < int(handles.size())) {
        const float hx = mouse.x + state.grab_dx, hy = mouse.y + state.grab_dy;
        double c = std::clamp(fr.c_of(hx), 0.0, 1.0);
        double w = std::clamp(fr.w_of(hy), 0.0, 1.0);
        if (hy <= fr.y(1) + kSnapPixels) w = 1.0;
        if (hy >= fr.y(0) - kSnapPixels) w = 0.0;
        const std::vector<CurveHandle> before = handles;
        move_handle(f, state.dragging, c,
                    before[state.dragging].moves_w ? w : before[state.dragging].w);
        handles = curve_handles(f);
        changed = !same_handles(before, handles);
    } else if (hovered && nearest < 0 && ImGui::IsMouseDoubleClicked(ImGuiMouseButton_Left)) {
        double c = std::clamp(fr.c_of(mouse.x), 0.0, 1.0),
               w = std::clamp(fr.w_of(mouse.y), 0.0, 1.0);
        if (insert_control_point(f, c, w) >= 0) {
            changed = true;
            ++state.gesture;
            handles = curve_handles(f);
        }
    } else if (hovered && nearest >= 0 && ImGui::IsMouseClicked(ImGuiMouseButton_Right)) {
        if (remove_control_point(f, nearest)) {
            changed = true;
            ++state.gesture;
            handles = curve_handles(f);
            nearest = -1;
        }
    }

    // Drawing: background, axes, area under the curve, the curve, the handles.
    draw->AddRectFilled(origin, ImVec2(origin.x + size.x, origin.y + size.y),
                        theme_u32(ThemeColor::Canvas), 4.0f);
    draw_axes(draw, fr, point_count);
    const ImU32 line = ImGui::ColorConvertFloat4ToU32(ImVec4(color.r, color.g, color.b, 1.0f));
    const ImU32 fill = ImGui::ColorConvertFloat4ToU32(ImVec4(color.r, color.g, color.b, 0.16f));
    std::vector<ImVec2> pts = outline(f, fr);
    for (std::size_t k = 0; k + 1 < pts.size(); ++k)
        if (pts[k + 1].x > pts[k].x)
            draw->AddQuadFilled(pts[k], pts[k + 1], ImVec2(pts[k + 1].x, fr.y(0)),
                                ImVec2(pts[k].x, fr.y(0)), fill);
    draw->AddPolyline(pts.data(), int(pts.size()), line, 0, 2.0f);
    draw->AddRect(fr.p0, fr.p1, theme_u32(ThemeColor::Grid, 0.9f));

    const int lit = state.dragging >= 0 ? state.dragging : (hovered ? nearest : -1);
    for (int k = 0; k < int(handles.size()); ++k) {
        ImVec2 p(fr.x(handles[k].c), fr.y(handles[k].w));
        bool on = k == lit;
        if (handles[k].moves_w) {
            draw->AddCircleFilled(p, kHandleRadius + (on ? 1.5f : 0.0f),
                                  on ? IM_COL32(255, 255, 255, 255) : line, 16);
            draw->AddCircle(p, kHandleRadius + (on ? 1.5f : 0.0f), IM_COL32(20, 20, 24, 255), 16,
                            1.5f);
        } else {
            ImVec2 a(p.x - 4, p.y - 9), b(p.x + 4, p.y + 9);
            draw->AddRectFilled(a, b, on ? IM_COL32(255, 255, 255, 255) : line, 2.0f);
            draw->AddRect(a, b, IM_COL32(20, 20, 24, 255), 2.0f, 0, 1.5f);
        }
        if (probe)
            probe->record_widget(probe_name + ".handle." + std::to_string(k),
                                 ImVec2(p.x - 3, p.y - 3), ImVec2(p.x + 3, p.y + 3),
                                 WidgetKind::Handle);
    }
    if (probe) probe->record(probe_name + ".area", fr.p0, fr.p1);

    if (lit >= 0 && lit < int(handles.size())) {
        const CurveHandle& h = handles[lit];
        ImGui::BeginTooltip();
        ImGui::Text("c = %.4f  (point %zu of %zu)", h.c, std::size_t(h.c * double(point_count)),
                    point_count);
        if (h.moves_w) ImGui::Text("w = %.4f", h.w);
        ImGui::TextDisabled(handles[lit].moves_w ? "drag to move, right-click to remove"
                                                 : "drag to move the edge");
        ImGui::EndTooltip();
    }
    ImGui::PopID();
    return changed;
}

}  // namespace fsot::ui
