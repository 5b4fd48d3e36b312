#include "ui/spectra_panel.h"

#include <algorithm>
#include <cinttypes>
#include <cmath>
#include <cstdio>
#include <functional>

#include "core/error_tile_scene.h"
#include "ui/class_palette.h"
#include "ui/error_tile_section.h"
#include "ui/line_plot.h"
#include "ui/spectrum_section_parts.h"
#include "ui/subclass_sizes.h"
#include "ui/widgets.h"

namespace fsot::ui {
namespace {

std::string class_name(const Scene& scene, int t) {
    return t >= 0 && t < int(scene.classes.size()) ? scene.classes[t].name
                                                   : "class " + std::to_string(t);
}

// A class that follows an image: the density stippled (dark = dense, at the image's aspect)
// and the sliced W2 distance of its points to it over the iterations, with the goal.
void distance_body(const SpectrumSection& section, const Scene& scene, const SpectrumView& view,
                   const std::string& name, LayoutProbe* probe) {
    const float avail = ImGui::GetContentRegionAvail().x;
    const float font = ImGui::GetFontSize();
    const float side = std::min(avail * 0.33f, font * 10.0f);
    const float top = font * 1.3f;
    ImDrawList* draw = ImGui::GetWindowDrawList();
    const ImVec2 origin = ImGui::GetCursorScreenPos();
    ImGui::Dummy(ImVec2(side, top + side + font * 1.4f));
    draw->AddText(ImVec2(origin.x, origin.y + 2), theme_u32(ThemeColor::TextDim),
                  "density stippled");
    if (view.density && !view.density->empty()) {
        // the image's aspect within a side x side box, centred
        const float aspect = float(view.density->width()) / float(view.density->height());
        const float w = aspect >= 1 ? side : side * aspect, h = aspect >= 1 ? side / aspect : side;
        const ImVec2 a(origin.x + (side - w) / 2, origin.y + top + (side - h) / 2);
        const ImVec2 b(a.x + w, a.y + h);
        draw->AddImage(
            reinterpret_cast<ImTextureID>(static_cast<std::uintptr_t>(view.density->id())), a, b);
        draw->AddRect(a, b, theme_u32(ThemeColor::Grid));
        if (probe) probe->record(name + ".density", a, b);
        if (ImGui::IsMouseHoveringRect(a, b))
            ImGui::SetTooltip("the density this class's points follow (its target), dark = dense");
    }
    ImGui::SameLine();
    std::vector<PlotSeries> series;
    if (view.history_iteration && view.history_iteration->size() > 0) {
        Rgb c = section.subset.kind == SubsetSpec::Kind::Subclass
                    ? class_color(class_name(scene, section.subset.class_index),
                                  section.subset.class_index)
                    : theme_color(ThemeColor::Accent);
        series.push_back({view.history_iteration, view.history_sw2,
                          ImGui::ColorConvertFloat4ToU32(ImVec4(c.r, c.g, c.b, 1)), "SW2"});
    }
    PlotAxes axes;
    axes.x_label = "iteration";
    axes.y_label = "SW2 x sqrt(m)";
    axes.integer_x = true;
    axes.log_y = true;
    axes.has_reference = true;
    axes.reference_y = float(kStippleAccuracyGoal);
    axes.reference_label = "goal 0.08";
    axes.reference_short = "0.08";
    const ImVec2 plot_at = ImGui::GetCursorScreenPos();
    line_plot("##distance", series, axes, ImVec2(-1, top + side + font * 1.4f));
    if (probe) probe->record(name + ".plot", plot_at, ImGui::GetItemRectMax());
    ImGui::Text("m = %zu", view.points);
    ImGui::SameLine();
    ImGui::TextColored(theme_vec4(ThemeColor::TextDim), "  SW2 x sqrt(m) to the target");
    ImGui::SameLine();
    const bool met = view.sw2_sqrt_m <= kStippleAccuracyGoal;
    ImGui::TextColored(theme_vec4(met ? ThemeColor::Success : ThemeColor::Warning), "%.4f",
                       view.sw2_sqrt_m);
    if (ImGui::IsItemHovered())
        ImGui::SetTooltip(
            "sliced Wasserstein distance of these points to their class's target "
            "(64 directions, 2^16 or more draws of the target), times sqrt(m): the "
            "goal is at most 0.08; independent draws from the density give about "
            "0.4. Points of iteration %" PRIu64 "; computed in %.0f ms",
            view.iteration, view.compute_ms);
}

// `name`: the section's probe name, "spectrum.<position in the panel>" (positions, unlike
// ids, are the same in every run).
void section_body(SpectrumSection& section, const Scene& scene, const SpectrumView& view,
                  const std::string& name, bool log_power, FileRequests& files,
                  LayoutProbe* probe) {
    if (section.error_tile) {
        error_tile_body(section, scene, view, name, log_power, files, probe);
        return;
    }
    if (view.distance) {
        distance_body(section, scene, view, name, probe);
        return;
    }
    const float avail = ImGui::GetContentRegionAvail().x;
    const float font = ImGui::GetFontSize();
    const float side = std::min(avail * 0.33f, font * 10.0f);
    spectrum_image(view, side, name, probe);
    ImGui::SameLine();
    const Rgb colour =
        section.subset.kind == SubsetSpec::Kind::Subclass
            ? class_color(class_name(scene, section.subset.class_index), section.subset.class_index)
            : theme_color(ThemeColor::Accent);
    radial_plot(view, colour, "|k| / sqrt(m)", "power", log_power, side, name, probe);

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
    export_buttons(section.id, scene, subset_title(scene, section.subset),
                   subset_slug(scene, section.subset), name, files, probe);
}

void add_form(SpectraPanelState& state, const Scene& scene, LayoutProbe* probe) {
    section_title("Add a spectrum");
    ImGui::SetNextItemWidth(ImGui::GetFontSize() * 7);
    // Error tiles can have their error images back once their section is closed.
    std::vector<std::string> kinds = {"All points", "Class support", "Subclass"};
    if (is_error_tile(scene)) kinds.push_back("Error images");
    if (state.add_kind >= int(kinds.size())) state.add_kind = 0;  // the scene is no tile now
    combo("##addkind", &state.add_kind, kinds, probe, "spectra.add_kind");
    if (state.add_kind == 1 || state.add_kind == 2) {
        state.add_class = std::clamp(state.add_class, 0, int(scene.classes.size()) - 1);
        ImGui::SameLine();
        ImGui::SetNextItemWidth(ImGui::GetFontSize() * 6);
        std::vector<std::string> names;
        for (int t = 0; t < int(scene.classes.size()); ++t) names.push_back(class_name(scene, t));
        combo("##addclass", &state.add_class, names, probe, "spectra.add_class");
    }
    if (state.add_kind == 2) {
        ImGui::SameLine();
        ImGui::SetNextItemWidth(ImGui::GetFontSize() * 6);
        ImGui::SliderFloat("##addz", &state.add_threshold, 0.0f, 0.999f, "z = %.3f");
        probe_widget(probe, "spectra.add_threshold");
    }
    ImGui::SameLine();
    const bool add = ImGui::Button("Add");
    probe_widget(probe, "spectra.add");
    if (add) {
        SpectrumSection s;
        s.id = state.next_id++;
        s.error_tile = state.add_kind == 3;
        if (state.add_kind == 1 || state.add_kind == 2) {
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
    case SubsetSpec::Kind::All: return "All points";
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

std::string section_title_of(const Scene& scene, const SpectrumSection& section) {
    return section.error_tile ? "Error images" : subset_title(scene, section.subset);
}

std::string section_slug_of(const Scene& scene, const SpectrumSection& section) {
    return section.error_tile ? "error_images" : subset_slug(scene, section.subset);
}

namespace {

// A single class whose function makes nested subclasses (progressive sets: a staircase, a
// ramp) is judged by them, not by its union alone: up to three of its subclasses smaller than
// the whole set, the smallest (following edits of the function), the largest and the one
// nearest their geometric mean.
void add_nested_subclasses(SpectraPanelState& state, const Scene& scene) {
    std::vector<SubclassSize> smaller;
    for (const SubclassSize& s : subclass_sizes(scene, scene.classes[0].function))
        if (s.size > 0 && s.size < scene.points.count) smaller.push_back(s);
    if (smaller.empty()) return;
    std::vector<std::size_t> picked{smaller.size() - 1};  // the smallest
    if (smaller.size() >= 3) {
        const double lo = std::log(double(smaller.back().size)),
                     hi = std::log(double(smaller.front().size));
        for (double f : {0.5, 1.0}) {
            const double want = lo + f * (hi - lo);
            std::size_t best = 0;
            for (std::size_t k = 1; k < smaller.size(); ++k)
                if (std::abs(std::log(double(smaller[k].size)) - want) <
                    std::abs(std::log(double(smaller[best].size)) - want))
                    best = k;
            if (std::find(picked.begin(), picked.end(), best) == picked.end())
                picked.push_back(best);
        }
    } else if (smaller.size() == 2) {
        picked.push_back(0);
    }
    std::sort(picked.begin(), picked.end(), std::greater<>());  // smallest subclass first
    for (std::size_t k : picked) {
        SpectrumSection s;
        s.id = state.next_id++;
        s.subset.kind = SubsetSpec::Kind::Subclass;
        s.subset.class_index = 0;
        s.subset.threshold = smaller[k].threshold;
        s.follow_densest = k == smaller.size() - 1;
        state.sections.push_back(s);
    }
}

}  // namespace

void reset_sections(SpectraPanelState& state, const Scene& scene) {
    state.sections.clear();
    SpectrumSection all;
    all.id = state.next_id++;
    all.error_tile = is_error_tile(scene);
    state.sections.push_back(all);
    if (all.error_tile) return;
    if (scene.classes.size() == 1) {
        add_nested_subclasses(state, scene);
        return;
    }
    for (int t = 0; t < int(scene.classes.size()); ++t) {
        SpectrumSection s;
        s.id = state.next_id++;
        s.subset.kind = SubsetSpec::Kind::Subclass;
        s.subset.class_index = t;
        // The class's smallest (densest-weighted) subclass: its own points, not the union.
        s.follow_densest = true;
        state.sections.push_back(s);
    }
    follow_thresholds(state, scene);
}

void follow_thresholds(SpectraPanelState& state, const Scene& scene) {
    for (SpectrumSection& s : state.sections) {
        const int t = s.subset.class_index;
        if (!s.follow_densest || t < 0 || t >= int(scene.classes.size())) continue;
        // The class's smallest (densest-weighted) subclass: its own points, not the union.
        std::vector<SubclassSize> sizes = subclass_sizes(scene, scene.classes[t].function);
        s.subset.threshold = sizes.empty() ? 0.0 : sizes.back().threshold;
    }
}

void spectra_panel(SpectraPanelState& state, const Scene& scene,
                   const std::function<SpectrumView(int)>& view_of, FileRequests& files,
                   LayoutProbe* probe) {
    for (std::size_t k = 0; k < state.sections.size(); ++k) {
        SpectrumSection& section = state.sections[k];
        const std::string name = "spectrum." + std::to_string(k);
        ImGui::PushID(section.id);
        std::string header = section_title_of(scene, section) + "###section";
        ImGui::SetNextItemOpen(true, ImGuiCond_Once);
        section.expanded = ImGui::CollapsingHeader(header.c_str(), &section.open);
        if (probe) {
            const ImVec2 min = ImGui::GetItemRectMin(), max = ImGui::GetItemRectMax();
            // The header's close button sits at its right end (ImGui draws it there, one
            // font size wide, inside the frame padding).
            const float pad = ImGui::GetStyle().FramePadding.x, font = ImGui::GetFontSize();
            const float close_x = std::max(min.x, max.x - pad * 2 - font);
            probe->record_widget(name + ".header", min, ImVec2(close_x - 2, max.y),
                                 WidgetKind::Widget);
            probe->record_widget(name + ".close", ImVec2(close_x, min.y),
                                 ImVec2(close_x + font, max.y), WidgetKind::Widget);
        }
        if (section.expanded && section.open)
            section_body(section, scene, view_of(section.id), name, state.log_power, files, probe);
        ImGui::PopID();
    }
    state.sections.erase(std::remove_if(state.sections.begin(), state.sections.end(),
                                        [](auto& s) { return !s.open; }),
                         state.sections.end());
    add_form(state, scene, probe);
    ImGui::SetNextItemWidth(ImGui::GetFontSize() * 7);
    ImGui::SliderFloat("Max frequency", &state.resolution, 0.5f, 3.0f, "%.2f sqrt(m)");
    probe_widget(probe, "spectra.max_frequency");
    help_marker(
        "Frequencies computed: |k| up to this many times sqrt(m) (1 is the frequency of a regular "
        "grid of m points). Higher costs more.");
    ImGui::SetNextItemWidth(ImGui::GetFontSize() * 7);
    ImGui::SliderFloat("Refresh every", &state.refresh_seconds, 0.1f, 2.0f, "%.2f s");
    probe_widget(probe, "spectra.refresh");
    ImGui::Checkbox("Log power axis", &state.log_power);
    probe_widget(probe, "spectra.log_power");
    if (ImGui::IsItemHovered()) ImGui::SetTooltip("radial averages on a log power axis");
}

}  // namespace fsot::ui
