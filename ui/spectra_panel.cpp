#include "ui/spectra_panel.h"

#include <algorithm>
#include <cinttypes>
#include <cstdio>

#include "ui/class_palette.h"
#include "ui/line_plot.h"
#include "ui/subclass_sizes.h"
#include "ui/widgets.h"

namespace fsot::ui {
namespace {

std::string class_name(const Scene& scene, int t) {
    return t >= 0 && t < int(scene.classes.size()) ? scene.classes[t].name
                                                   : "class " + std::to_string(t);
}

void section_body(const SpectrumSection& section, const Scene& scene, const SpectrumView& view,
                  PathPrompt& prompt, LayoutProbe* probe) {
    const float avail = ImGui::GetContentRegionAvail().x;
    const float side = std::min(avail * 0.44f, ImGui::GetFontSize() * 11.5f);
    const ImVec2 at = ImGui::GetCursorScreenPos();
    if (view.image && !view.image->empty()) {
        ImGui::Image(reinterpret_cast<ImTextureID>(static_cast<std::uintptr_t>(view.image->id())),
                     ImVec2(side, side));
    } else {
        ImGui::Dummy(ImVec2(side, side));
        ImGui::GetWindowDrawList()->AddRectFilled(at, ImVec2(at.x + side, at.y + side),
                                                  theme_u32(ThemeColor::Canvas), 4);
        const char* wait = view.error.empty() ? "computing..." : "no spectrum";
        ImVec2 ts = ImGui::CalcTextSize(wait);
        ImGui::GetWindowDrawList()->AddText(
            ImVec2(at.x + (side - ts.x) / 2, at.y + (side - ts.y) / 2),
            theme_u32(ThemeColor::TextDim), wait);
    }
    if (probe)
        probe->record("spectrum." + std::to_string(section.id) + ".image", at,
                      ImVec2(at.x + side, at.y + side));
    ImGui::SameLine();
    std::vector<PlotSeries> series;
    // The plot takes floats; a radial average is a few hundred values, cheap to convert.
    std::vector<float> fx, fy;
    if (view.radial) {
        fx.assign(view.radial->frequency.begin(), view.radial->frequency.end());
        fy.assign(view.radial->power.begin(), view.radial->power.end());
        Rgb c = section.subset.kind == SubsetSpec::Kind::Subclass
                    ? class_color(class_name(scene, section.subset.class_index),
                                  section.subset.class_index)
                    : theme_color(ThemeColor::Accent);
        series.push_back(
            {&fx, &fy, ImGui::ColorConvertFloat4ToU32(ImVec4(c.r, c.g, c.b, 1)), "radial"});
    }
    PlotAxes axes;
    axes.x_label = "f / sqrt(m)";
    axes.y_label = "power";
    axes.has_reference = true;
    axes.reference_y = 1.0f;
    axes.reference_label = "white noise";
    const ImVec2 plot_at = ImGui::GetCursorScreenPos();
    line_plot("##radial", series, axes, ImVec2(-1, side));
    if (probe)
        probe->record("spectrum." + std::to_string(section.id) + ".plot", plot_at,
                      ImGui::GetItemRectMax());

    if (!view.error.empty()) {
        ImGui::PushTextWrapPos(0);
        ImGui::TextColored(theme_vec4(ThemeColor::Error), "%s", view.error.c_str());
        ImGui::PopTextWrapPos();
    } else if (view.radial) {
        ImGui::Text("m = %zu", view.points);
        if (ImGui::IsItemHovered())
            ImGui::SetTooltip("points of iteration %" PRIu64 "; computed in %.0f ms",
                              view.iteration, view.compute_ms);
        ImGui::SameLine();
        ImGui::TextColored(theme_vec4(ThemeColor::TextDim), "  low-freq. power");
        ImGui::SameLine();
        ImGui::Text("%.4f", view.low_frequency_power);
        if (ImGui::IsItemHovered())
            ImGui::SetTooltip("mean radial power over 0 < |k| < 0.5 sqrt(m): lower is bluer");
    } else {
        ImGui::TextDisabled("waiting for the first result");
    }
    if (!view.radial) return;
    // The export buttons go to the right of the line, or under it when the line is full.
    const ImGuiStyle& style = ImGui::GetStyle();
    const float buttons = ImGui::CalcTextSize("PNG").x + ImGui::CalcTextSize("CSV").x +
                          4 * style.FramePadding.x + style.ItemSpacing.x;
    const float right = ImGui::GetWindowContentRegionMax().x - buttons;
    const float used = ImGui::GetItemRectMax().x - ImGui::GetWindowPos().x;
    if (used + style.ItemSpacing.x <= right)
        ImGui::SameLine(right);
    else
        ImGui::SetCursorPosX(right);
    const std::string slug = subset_slug(scene, section.subset);
    const int id = section.id;
    if (ImGui::SmallButton("PNG"))
        request_path(prompt,
                     "Export the spectrum image of '" + subset_title(scene, section.subset) + "'",
                     "out/spectrum_" + slug + ".png", "PNG, the periodogram on a log scale",
                     [id](const std::string& p) {
                         return Command(ExportSpectrum{id, p});
                     });
    ImGui::SameLine();
    if (ImGui::SmallButton("CSV"))
        request_path(prompt,
                     "Export the radial average of '" + subset_title(scene, section.subset) + "'",
                     "out/spectrum_" + slug + ".csv", "CSV: frequency, power, anisotropy (dB)",
                     [id](const std::string& p) {
                         return Command(ExportSpectrum{id, p});
                     });
}

void add_form(SpectraPanelState& state, const Scene& scene) {
    section_title("Add a spectrum");
    ImGui::SetNextItemWidth(ImGui::GetFontSize() * 7);
    ImGui::Combo("##addkind", &state.add_kind, "All points\0Class support\0Subclass\0");
    if (state.add_kind > 0) {
        state.add_class = std::clamp(state.add_class, 0, int(scene.classes.size()) - 1);
        ImGui::SameLine();
        ImGui::SetNextItemWidth(ImGui::GetFontSize() * 6);
        if (ImGui::BeginCombo("##addclass", class_name(scene, state.add_class).c_str())) {
            for (int t = 0; t < int(scene.classes.size()); ++t)
                if (ImGui::Selectable(class_name(scene, t).c_str(), t == state.add_class))
                    state.add_class = t;
            ImGui::EndCombo();
        }
    }
    if (state.add_kind == 2) {
        ImGui::SameLine();
        ImGui::SetNextItemWidth(ImGui::GetFontSize() * 6);
        ImGui::SliderFloat("##addz", &state.add_threshold, 0.0f, 0.999f, "z = %.3f");
    }
    ImGui::SameLine();
    if (ImGui::Button("Add")) {
        SpectrumSection s;
        s.id = state.next_id++;
        if (state.add_kind > 0) {
            s.subset.kind = SubsetSpec::Kind::Subclass;
            s.subset.class_index = state.add_class;
            s.subset.threshold = state.add_kind == 2 ? state.add_threshold : 0.0;
        }
        state.sections.push_back(s);
    }
}

}  // namespace

std::string subset_title(const Scene& scene, const SubsetSpec& s) {
    char buf[128];
    switch (s.kind) {
        case SubsetSpec::Kind::All:
            return "All points";
        case SubsetSpec::Kind::Subclass:
            if (s.threshold <= 0) return class_name(scene, s.class_index);
            std::snprintf(buf, sizeof buf, "%s, w > %.3g", class_name(scene, s.class_index).c_str(),
                          s.threshold);
            return buf;
        case SubsetSpec::Kind::IndexRange:
            std::snprintf(buf, sizeof buf, "points %zu to %zu", s.begin, s.end);
            return buf;
        case SubsetSpec::Kind::Prefix:
            std::snprintf(buf, sizeof buf, "first %zu points", s.end);
            return buf;
    }
    return "?";
}

std::string subset_slug(const Scene& scene, const SubsetSpec& s) {
    std::string out;
    for (char c : subset_title(scene, s)) {
        if ((c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') || c == '.')
            out += c;
        else if (!out.empty() && out.back() != '_')
            out += '_';
    }
    while (!out.empty() && out.back() == '_') out.pop_back();
    return out.empty() ? "subset" : out;
}

void reset_sections(SpectraPanelState& state, const Scene& scene) {
    state.sections.clear();
    SpectrumSection all;
    all.id = state.next_id++;
    state.sections.push_back(all);
    if (scene.classes.size() < 2) return;
    for (int t = 0; t < int(scene.classes.size()); ++t) {
        SpectrumSection s;
        s.id = state.next_id++;
        s.subset.kind = SubsetSpec::Kind::Subclass;
        s.subset.class_index = t;
        // The class's smallest (densest-weighted) subclass: its own points, not the union.
        std::vector<SubclassSize> sizes = subclass_sizes(scene, scene.classes[t].function);
        s.subset.threshold = sizes.empty() ? 0.0 : sizes.back().threshold;
        state.sections.push_back(s);
    }
}

void spectra_panel(SpectraPanelState& state, const Scene& scene,
                   const std::function<SpectrumView(int)>& view_of, PathPrompt& prompt,
                   LayoutProbe* probe) {
    for (auto& section : state.sections) {
        ImGui::PushID(section.id);
        std::string header = subset_title(scene, section.subset) + "###section";
        ImGui::SetNextItemOpen(true, ImGuiCond_Once);
        section.expanded = ImGui::CollapsingHeader(header.c_str(), &section.open);
        if (probe)
            probe->record("spectrum." + std::to_string(section.id) + ".header",
                          ImGui::GetItemRectMin(), ImGui::GetItemRectMax());
        if (section.expanded && section.open)
            section_body(section, scene, view_of(section.id), prompt, probe);
        ImGui::PopID();
    }
    state.sections.erase(std::remove_if(state.sections.begin(), state.sections.end(),
                                        [](auto& s) { return !s.open; }),
                         state.sections.end());
    add_form(state, scene);
    ImGui::SetNextItemWidth(ImGui::GetFontSize() * 7);
    ImGui::SliderFloat("Max frequency", &state.resolution, 0.5f, 3.0f, "%.2f sqrt(m)");
    help_marker(
        "Frequencies computed: |k| up to this many times sqrt(m) (1 is the frequency of a regular "
        "grid of m points). Higher costs more.");
    ImGui::SetNextItemWidth(ImGui::GetFontSize() * 7);
    ImGui::SliderFloat("Refresh every", &state.refresh_seconds, 0.1f, 2.0f, "%.2f s");
}

}  // namespace fsot::ui
