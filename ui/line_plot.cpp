#include "ui/line_plot.h"

#include <algorithm>
#include <cfloat>
#include <cmath>
#include <cstdio>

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

// Ticks at 1, 2, 5 x 10^k covering [lo, hi] with about `target` intervals.
std::vector<double> linear_ticks(double lo, double hi, int target) {
    std::vector<double> ticks;
    double span = hi - lo;
    if (!(span > 0)) return ticks;
    double raw = span / target, mag = std::pow(10.0, std::floor(std::log10(raw)));
    double step = mag * (raw / mag < 1.5 ? 1 : raw / mag < 3.5 ? 2 : raw / mag < 7.5 ? 5 : 10);
    for (double t = std::ceil(lo / step) * step; t <= hi + step * 1e-9; t += step)
        ticks.push_back(std::abs(t) < step * 1e-9 ? 0.0 : t);
    return ticks;
}

void format_value(char* buf, std::size_t size, double v, bool log) {
    if (log) v = std::pow(10.0, v);
    double a = std::abs(v);
    if (a != 0 && (a < 1e-2 || a >= 1e5))
        std::snprintf(buf, size, "%.0e", v);
    else if (a >= 100 || v == std::round(v))
        std::snprintf(buf, size, "%.0f", v);
    else
        std::snprintf(buf, size, "%.2g", v);
}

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
    const float left = font * 3.0f, bottom = font * 1.5f, top = font * 0.5f, right = font * 0.6f;
    const ImVec2 p0(origin.x + left, origin.y + top),
        p1(origin.x + size.x - right, origin.y + size.y - bottom);
    draw->AddRectFilled(origin, ImVec2(origin.x + size.x, origin.y + size.y),
                        theme_u32(ThemeColor::Canvas), 4.0f);

    Range xr, yr;
    for (const auto& s : series)
        for (std::size_t i = 0; i < s.x->size() && i < s.y->size(); ++i) {
            double x = (*s.x)[i], y = (*s.y)[i];
            if ((axes.log_x && x <= 0) || (axes.log_y && y <= 0)) continue;
            xr.add(to_axis(x, axes.log_x));
            yr.add(to_axis(y, axes.log_y));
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
    if (xr.hi - xr.lo < 1e-12) {
        xr.lo -= 0.5;
        xr.hi += 0.5;
    }
    if (yr.hi - yr.lo < 1e-12) {
        yr.lo -= 0.5;
        yr.hi += 0.5;
    }
    const double pad = (yr.hi - yr.lo) * 0.06;
    yr.lo -= pad;
    yr.hi += pad;
    auto sx = [&](double v) { return float(p0.x + (v - xr.lo) / (xr.hi - xr.lo) * (p1.x - p0.x)); };
    auto sy = [&](double v) { return float(p1.y - (v - yr.lo) / (yr.hi - yr.lo) * (p1.y - p0.y)); };

    // Grid and tick labels; log axes tick at whole decades.
    const ImU32 grid = theme_u32(ThemeColor::Grid, 0.45f), label = theme_u32(ThemeColor::TextDim);
    char buf[32];
    auto ticks_for = [](const Range& r, bool log, int target) {
        if (!log) return linear_ticks(r.lo, r.hi, target);
        std::vector<double> t;
        if (r.hi - r.lo >= 2.0) {
            for (double d = std::ceil(r.lo); d <= r.hi;
                 d += std::max(1.0, std::floor((r.hi - r.lo) / target)))
                t.push_back(d);
            return t;
        }
        // Up to two decades: 1-2-5 steps, or 1-3, or decades, whichever fits (log10 values).
        const std::vector<std::vector<double>> steps = {{1, 2, 5}, {1, 3}, {1}};
        for (const auto& mantissas : steps) {
            t.clear();
            for (double decade = std::floor(r.lo); decade <= r.hi; decade += 1)
                for (double m : mantissas) {
                    double v = decade + std::log10(m);
                    if (v >= r.lo && v <= r.hi) t.push_back(v);
                }
            if (int(t.size()) <= target + 1) break;
        }
        return t;
    };
    const int x_ticks = std::max(2, int((p1.x - p0.x) / (font * 3.2f)));
    const int y_ticks = std::max(2, int((p1.y - p0.y) / (font * 2.2f)));
    for (double t : ticks_for(yr, axes.log_y, y_ticks)) {
        float y = sy(t);
        draw->AddLine(ImVec2(p0.x, y), ImVec2(p1.x, y), grid);
        format_value(buf, sizeof buf, t, axes.log_y);
        ImVec2 ts = ImGui::CalcTextSize(buf);
        draw->AddText(ImVec2(p0.x - ts.x - 4, y - ts.y / 2), label, buf);
    }
    for (double t : ticks_for(xr, axes.log_x, x_ticks)) {
        float x = sx(t);
        draw->AddLine(ImVec2(x, p0.y), ImVec2(x, p1.y), grid);
        format_value(buf, sizeof buf, t, axes.log_x);
        ImVec2 ts = ImGui::CalcTextSize(buf);
        draw->AddText(ImVec2(x - ts.x / 2, p1.y + 2), label, buf);
    }
    if (axes.x_label[0]) {
        ImVec2 ts = ImGui::CalcTextSize(axes.x_label);
        draw->AddText(ImVec2(p1.x - ts.x, p1.y - ts.y - 2), label, axes.x_label);
    }
    if (axes.y_label[0]) draw->AddText(ImVec2(p0.x + 4, p0.y + 2), label, axes.y_label);

    draw->PushClipRect(p0, p1, true);
    if (axes.has_reference) {
        float y = sy(to_axis(axes.reference_y, axes.log_y));
        const ImU32 ref = theme_u32(ThemeColor::Reference, 0.8f);
        for (float x = p0.x; x < p1.x; x += 8)
            draw->AddLine(ImVec2(x, y), ImVec2(std::min(x + 4, p1.x), y), ref);
        if (axes.reference_label[0]) {
            ImVec2 ts = ImGui::CalcTextSize(axes.reference_label);
            // Left of the plot: spectra rise there, so the label stays clear of the curve.
            draw->AddText(ImVec2(p0.x + 4, y - ts.y - 1), ref, axes.reference_label);
        }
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
            double ax = xr.lo + (mx - p0.x) / (p1.x - p0.x) * (xr.hi - xr.lo);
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
