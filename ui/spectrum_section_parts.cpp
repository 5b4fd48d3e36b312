#include "ui/spectrum_section_parts.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <vector>

#include "ui/commands.h"
#include "ui/line_plot.h"
#include "ui/widgets.h"

namespace fsot::ui {

void spectrum_image(const SpectrumView& view, float side, const std::string& name,
                    LayoutProbe* probe, const FrequencyAxis& axis) {
    ImDrawList* draw = ImGui::GetWindowDrawList();
    const float font = ImGui::GetFontSize();
    const ImU32 dim = theme_u32(ThemeColor::TextDim), grid = theme_u32(ThemeColor::Grid);
    const float axis_w = ImGui::CalcTextSize("-1.5").x + 4;  // the k_y labels
    const float bar_w = font * 0.6f, bar_gap = 4, bar_labels = ImGui::CalcTextSize("0.01").x + 3;
    const float top = font * 1.3f;  // the caption, level with the radial plot's axis name
    const ImVec2 origin = ImGui::GetCursorScreenPos();
    const ImVec2 a(origin.x + axis_w, origin.y + top), b(a.x + side, a.y + side);
    ImGui::Dummy(ImVec2(axis_w + side + bar_gap + bar_w + bar_labels, top + side + font * 1.4f));
    if (view.image && !view.image->empty()) {
        draw->AddImage(reinterpret_cast<ImTextureID>(static_cast<std::uintptr_t>(view.image->id())),
                       a, b);
    } else {
        draw->AddRectFilled(a, b, theme_u32(ThemeColor::Canvas), 4);
        const char* wait = view.error.empty() ? "computing..." : "no spectrum";
        const ImVec2 ts = ImGui::CalcTextSize(wait);
        draw->AddText(ImVec2(a.x + (side - ts.x) / 2, a.y + (side - ts.y) / 2), dim, wait);
    }
    if (probe) probe->record(name + ".image", a, b);
    // Frequency ticks (by default at whole and half multiples of sqrt(m), as many as fit).
    if (view.extent > 0) {
        const double e = view.extent;
        const double step = axis.step > 0 ? axis.step : e > 2.2 ? 1.0 : 0.5;
        const double label_step = axis.label_step > 0 ? axis.label_step : 1.0;
        for (double k = -std::floor(e / step) * step; k <= e + 1e-9; k += step) {
            const float f = float((k + e) / (2 * e));
            const float x = a.x + f * side, y = b.y - f * side;
            char buf[16];
            std::snprintf(buf, sizeof buf, "%g", k);
            const ImVec2 ts = ImGui::CalcTextSize(buf);
            draw->AddLine(ImVec2(x, b.y), ImVec2(x, b.y + 3), grid);
            draw->AddLine(ImVec2(a.x - 3, y), ImVec2(a.x, y), grid);
            const double labels = k / label_step;
            if (std::abs(labels - std::round(labels)) > 1e-9) continue;  // label whole ones
            draw->AddText(ImVec2(x - ts.x / 2, b.y + 3), dim, buf);
            draw->AddText(ImVec2(a.x - ts.x - 4, y - ts.y / 2), dim, buf);
        }
        draw->AddText(ImVec2(a.x, origin.y + 2), dim, axis.label);
    }
    // Colour bar: black (P <= 0.01) to white (P >= 10), on the image's log scale.
    const ImVec2 c0(b.x + bar_gap, a.y), c1(c0.x + bar_w, b.y);
    draw->AddRectFilledMultiColor(c0, c1, IM_COL32(255, 255, 255, 255),
                                  IM_COL32(255, 255, 255, 255), IM_COL32(0, 0, 0, 255),
                                  IM_COL32(0, 0, 0, 255));
    draw->AddRect(c0, c1, grid);
    for (double p : {0.01, 0.1, 1.0, 10.0}) {
        const float f = float((std::log10(p) + 2) / 3);
        const float y = c1.y - f * side;
        char buf[16];
        std::snprintf(buf, sizeof buf, "%g", p);
        const ImVec2 ts = ImGui::CalcTextSize(buf);
        draw->AddLine(ImVec2(c1.x, y), ImVec2(c1.x + 2, y), grid);
        draw->AddText(ImVec2(c1.x + 3, std::clamp(y - ts.y / 2, a.y - 2, b.y - ts.y + 2)),
                      p == 1.0 ? theme_u32(ThemeColor::Reference) : dim, buf);
    }
    if (probe) probe->record(name + ".colour_bar", c0, c1);
    if (ImGui::IsMouseHoveringRect(c0, c1))
        ImGui::SetTooltip("power P on a log scale (0.01 to 10); white noise, P = 1, in orange");
}

void radial_plot(const SpectrumView& view, const Rgb& colour, const char* x_label,
                 const char* y_label, bool log_power, float side, const std::string& name,
                 LayoutProbe* probe) {
    // The plot takes floats; a radial average is a few hundred values, cheap to convert.
    std::vector<float> fx, fy;
    std::vector<PlotSeries> series;
    if (view.radial) {
        fx.assign(view.radial->frequency.begin(), view.radial->frequency.end());
        fy.assign(view.radial->power.begin(), view.radial->power.end());
        series.push_back({&fx, &fy,
                          ImGui::ColorConvertFloat4ToU32(ImVec4(colour.r, colour.g, colour.b, 1)),
                          "radial"});
    }
    PlotAxes axes;
    axes.x_label = x_label;
    axes.y_label = y_label;
    axes.log_y = log_power;
    axes.has_reference = true;
    axes.reference_y = 1.0f;
    axes.reference_label = "white noise";
    axes.reference_short = "P = 1";
    const float font = ImGui::GetFontSize();
    const ImVec2 plot_at = ImGui::GetCursorScreenPos();
    line_plot(("##" + name + ".plot").c_str(), series, axes,
              ImVec2(-1, font * 1.3f + side + font * 1.4f));
    if (probe) probe->record(name + ".plot", plot_at, ImGui::GetItemRectMax());
}

void export_buttons(int section_id, const Scene& scene, const std::string& what,
                    const std::string& slug, const std::string& name, FileRequests& files,
                    LayoutProbe* probe) {
    const ImGuiStyle& style = ImGui::GetStyle();
    const float buttons = ImGui::CalcTextSize("PNG").x + ImGui::CalcTextSize("CSV").x +
                          4 * style.FramePadding.x + style.ItemSpacing.x;
    const float right = ImGui::GetWindowContentRegionMax().x - buttons;
    const float used = ImGui::GetItemRectMax().x - ImGui::GetWindowPos().x;
    if (used + style.ItemSpacing.x <= right)
        ImGui::SameLine(right);
    else
        ImGui::SetCursorPosX(right);
    const bool png = ImGui::SmallButton("PNG");
    probe_widget(probe, name + ".png");
    auto ask = [&](const char* file_what, const char* ext, const char* label) {
        FileRequest r;
        r.title = std::string("Export the ") + file_what + " of '" + what + "'";
        r.mode = FileRequest::Mode::Save;
        r.place = FileRequest::Place::Export;
        r.name =
            (scene.name.empty() ? "" : probe_slug(scene.name) + "-") + "spectrum-" + slug + ext;
        r.filter_label = label;
        r.extensions = {ext};
        r.make = [section_id](const std::string& p) {
            return Command(ExportSpectrum{section_id, p});
        };
        files.ask(r);
    };
    if (png) ask("spectrum image", ".png", "PNG, the periodogram on a log scale");
    ImGui::SameLine();
    const bool csv = ImGui::SmallButton("CSV");
    probe_widget(probe, name + ".csv");
    if (csv) ask("radial average", ".csv", "CSV: frequency, power, anisotropy (dB)");
}

}  // namespace fsot::ui
