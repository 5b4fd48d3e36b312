#include "ui/line_plot.h"

#include <algorithm>
#include <cfloat>
#include <cmath>
#include <cstdio>

#include "ui/plot_ticks.h"
#include "ui/theme.h"

namespace fsot::ui {
namespace {

constexpr int kMaxDrawnPoints = 600;  // longer series are thinned to about this many vertices

struct Range {
    double lo = DBL_MAX, hi = -DBL_MAX;
    bool valid() const { return lo <= hi; }
    void add(double v) {
        if (!std::isfinite(v)) return;
        lo = std::min(lo, v);
        hi = std::max(hi, v);
    }
};

double to_axis(double v, bool log) { return log ? std::log10(std::max(v, 1e-30)) : v; }

}  // namespace

void line_plot(const char* id, const std::vector<PlotSeries>& series, const PlotAxes& axes,
               ImVec2 size) {
    ImGui::PushID(id);
    ImDrawList* draw = ImGui::GetWindowDrawList();
    const ImVec2 origin = ImGui::GetCursorScreenPos();
    if (size.x <= 0) size.x = ImGui::GetContentRegionAvail().x;
    ImGui::InvisibleButton("##plot", size);
    const bool hovered = ImGui::IsItemHovered();
    const float font = ImGui::GetFontSize();
    // Margins hold every label: the y axis's name and the legend above the frame, tick
    // labels left and below, the x axis's name at the right end of the tick row.
    const float left = font * 3.0f, bottom = font * 1.4f, top = font * 1.3f, right = font * 0.6f;
    const ImVec2 p0(origin.x + left, origin.y + top),
        p1(origin.x + size.x - right, origin.y + size.y - bottom);
    draw->AddRectFilled(origin, ImVec2(origin.x + size.x, origin.y + size.y),
                        theme_u32(ThemeColor::Canvas), 4.0f);

    Range xr, yr;
    bool x_non_negative = true, y_non_negative = true;
    for (const auto& s : series)
        for (std::size_t i = 0; i < s.x->size() && i < s.y->size(); ++i) {
            double x = (*s.x)[i], y = (*s.y)[i];
            if ((axes.log_x && x <= 0) || (axes.log_y && y <= 0)) continue;
            xr.add(to_axis(x, axes.log_x));
            yr.add(to_axis(y, axes.log_y));
            x_non_negative &= !(x < 0);
            y_non_negative &= !(y < 0);
        }
    const ImU32 label = theme_u32(ThemeColor::TextDim);
    // The y axis's name over its tick labels, the legend at the right.
    if (axes.y_label[0]) draw->AddText(ImVec2(origin.x + 4, origin.y + 2), label, axes.y_label);
    if (axes.has_reference && axes.reference_label[0]) {
        // Legend: a short dashed line and the reference's name, clear of the axis's name
        // (the short name, then no dash, on a narrow plot).
        const ImU32 ref = theme_u32(ThemeColor::Reference, 0.9f);
        const float free_from = origin.x + 4 + ImGui::CalcTextSize(axes.y_label).x + font * 0.6f;
        const float dash = font * 1.6f, y = origin.y + 2;
        for (const char* text : {axes.reference_label, axes.reference_short}) {
            const ImVec2 ts = ImGui::CalcTextSize(text);
            const float x = p1.x - ts.x;
            if (!text[0] || x < free_from) continue;
            draw->AddText(ImVec2(x, y), ref, text);
            if (x - dash >= free_from)
                for (float d = x - dash; d < x - font * 0.3f; d += 6)
                    draw->AddLine(ImVec2(d, y + ts.y / 2), ImVec2(d + 3, y + ts.y / 2), ref, 1.5f);
            break;
        }
    }
    if (axes.has_reference) yr.add(to_axis(axes.reference_y, axes.log_y));
    if (!xr.valid() || !yr.valid()) {
        const char* empty = "no data yet";
        ImVec2 ts = ImGui::CalcTextSize(empty);
        draw->AddText(ImVec2((p0.x + p1.x - ts.x) / 2, (p0.y + p1.y - ts.y) / 2),
                      theme_u32(ThemeColor::TextDim), empty);
        ImGui::PopID();
        return;
    }
    const AxisRange xa = axis_range(xr.lo, xr.hi, axes.log_x, axes.integer_x, x_non_negative);
    AxisRange ya = axis_range(yr.lo, yr.hi, axes.log_y, false, y_non_negative);
    const double pad = (ya.hi - ya.lo) * 0.06;
    ya = {ya.lo - (y_non_negative && !axes.log_y ? std::min(pad, std::max(0.0, ya.lo)) : pad),
          ya.hi + pad};
    auto sx = [&](double v) { return float(p0.x + (v - xa.lo) / (xa.hi - xa.lo) * (p1.x - p0.x)); };
    auto sy = [&](double v) { return float(p1.y - (v - ya.lo) / (ya.hi - ya.lo) * (p1.y - p0.y)); };

    // Grid and tick labels.
    const ImU32 grid = theme_u32(ThemeColor::Grid, 0.45f);
    const int x_ticks = std::max(2, int((p1.x - p0.x) / (font * 3.2f)));
    const int y_ticks = std::max(2, int((p1.y - p0.y) / (font * 2.2f)));
    for (const Tick& t : axis_ticks(ya, axes.log_y, false, y_ticks)) {
        const float y = sy(t.at);
        draw->AddLine(ImVec2(p0.x, y), ImVec2(p1.x, y), grid);
        const ImVec2 ts = ImGui::CalcTextSize(t.label.c_str());
        draw->AddText(ImVec2(p0.x - ts.x - 4, y - ts.y / 2), label, t.label.c_str());
    }
    // The x axis's name takes the right end of the tick row; ticks that would touch it (or
    // each other) are drawn without their label.
    const ImVec2 xl = ImGui::CalcTextSize(axes.x_label);
    const float name_x = p1.x - xl.x;
    if (axes.x_label[0]) draw->AddText(ImVec2(name_x, p1.y + 2), label, axes.x_label);
    float last_right = -FLT_MAX;
    for (const Tick& t : axis_ticks(xa, axes.log_x, axes.integer_x, x_ticks)) {
        const float x = sx(t.at);
        draw->AddLine(ImVec2(x, p0.y), ImVec2(x, p1.y), grid);
        const ImVec2 ts = ImGui::CalcTextSize(t.label.c_str());
        const float tx = std::max(x - ts.x / 2, origin.x);
        if (tx < last_right + 4 || (axes.x_label[0] && tx + ts.x > name_x - 6)) continue;
        draw->AddText(ImVec2(tx, p1.y + 2), label, t.label.c_str());
        last_right = tx + ts.x;
    }

    draw->PushClipRect(p0, p1, true);
    if (axes.has_reference) {
        float y = sy(to_axis(axes.reference_y, axes.log_y));
        const ImU32 ref = theme_u32(ThemeColor::Reference, 0.8f);
        for (float x = p0.x; x < p1.x; x += 8)
            draw->AddLine(ImVec2(x, y), ImVec2(std::min(x + 4, p1.x), y), ref);
    }
    std::vector<ImVec2> line;
    for (const auto& s : series) {
        const std::size_t n = std::min(s.x->size(), s.y->size());
        const std::size_t stride = std::max<std::size_t>(1, n / kMaxDrawnPoints);
        line.clear();
        for (std::size_t i = 0; i < n; i += stride) {
            double x = (*s.x)[i], y = (*s.y)[i];
            if ((axes.log_x && x <= 0) || (axes.log_y && y <= 0) || !std::isfinite(y)) continue;
            line.push_back(ImVec2(sx(to_axis(x, axes.log_x)), sy(to_axis(y, axes.log_y))));
        }
        if (line.size() >= 2) draw->AddPolyline(line.data(), int(line.size()), s.color, 0, 1.5f);
    }
    draw->PopClipRect();
    draw->AddRect(p0, p1, theme_u32(ThemeColor::Grid, 0.9f));

    // The values nearest the cursor's x, for each series.
    if (hovered && !series.empty()) {
        float mx = ImGui::GetIO().MousePos.x;
        if (mx >= p0.x && mx <= p1.x) {
            double ax = xa.lo + (mx - p0.x) / (p1.x - p0.x) * (xa.hi - xa.lo);
            double x = axes.log_x ? std::pow(10.0, ax) : ax;
            draw->AddLine(ImVec2(mx, p0.y), ImVec2(mx, p1.y), theme_u32(ThemeColor::TextDim, 0.6f));
            ImGui::BeginTooltip();
            for (const auto& s : series) {
                if (s.x->empty()) continue;
                auto it = std::lower_bound(s.x->begin(), s.x->end(), float(x));
                std::size_t i = std::min<std::size_t>(it - s.x->begin(), s.x->size() - 1);
                ImGui::TextColored(ImGui::ColorConvertU32ToFloat4(s.color), "%s", s.label.c_str());
                ImGui::SameLine();
                ImGui::Text("%s %.4g   %s %.4g", axes.x_label, (*s.x)[i], axes.y_label, (*s.y)[i]);
            }
            ImGui::EndTooltip();
        }
    }
    ImGui::PopID();
}

}  // namespace fsot::ui
