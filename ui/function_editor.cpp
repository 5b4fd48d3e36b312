#include "ui/function_editor.h"

#include <cstdio>

#include "core/error.h"
#include "ui/class_palette.h"
#include "ui/curve_edit.h"
#include "ui/widgets.h"

namespace fsot::ui {
namespace {

constexpr ClassFunctionKind kIndexKinds[] = {ClassFunctionKind::Box, ClassFunctionKind::Staircase,
                                             ClassFunctionKind::Linear, ClassFunctionKind::Smooth};
const char* kind_label(ClassFunctionKind k) {
    switch (k) {
    case ClassFunctionKind::Box: return "Box";
    case ClassFunctionKind::Staircase: return "Staircase";
    case ClassFunctionKind::Linear: return "Linear";
    case ClassFunctionKind::Smooth: return "Smooth (monotone cubic)";
    default: return to_string(k);
    }
}

// Sends `f` as class t's new function if the loader's validation accepts it; otherwise keeps
// it as the draft with the reason.
void submit(ClassPanelState& state, const Scene& scene, int t, const ClassFunction& f,
            const char* what, const std::string& gesture, CommandQueue& commands) {
    try {
        f.validate("classes[" + std::to_string(t) + "].function");
    } catch (const Error& e) {
        state.has_draft = true;
        state.draft_class = t;
        state.draft = f;
        state.draft_error = e.what();
        return;
    }
    state.has_draft = false;
    Scene edited = scene;
    edited.classes[t].function = f;
    commands.push(EditScene{edited, what, gesture});
}

std::string sizes_key(const Scene& scene, const ClassFunction& f) {
    std::string key = std::to_string(scene.points.count) + ":" + to_string(f.kind) + ":" +
                      std::to_string(f.lo) + ":" + std::to_string(f.hi);
    char buf[64];
    for (const auto& p : f.points) {
        std::snprintf(buf, sizeof buf, ";%.17g,%.17g", p.c, p.w);
        key += buf;
    }
    return key;
}

void subclass_summary(ClassPanelState& state, const Scene& scene, const ClassFunction& f) {
    std::string key = sizes_key(scene, f);
    if (key != state.sizes_key) {
        state.sizes = subclass_sizes(scene, f);
        state.sizes_key = key;
    }
    if (state.sizes.empty()) return;
    ImGui::TextColored(theme_vec4(ThemeColor::TextDim), "Subclasses (points with w > z)");
    std::string line;
    char buf[64];
    for (const auto& s : state.sizes) {
        std::snprintf(buf, sizeof buf, "%sz=%.3g: %zu", line.empty() ? "" : "   ", s.threshold,
                      s.size);
        line += buf;
    }
    ImGui::PushTextWrapPos(0);
    ImGui::TextUnformatted(line.c_str());
    ImGui::PopTextWrapPos();
}

void pixel_kernel_editor(ClassPanelState& state, const Scene& scene, int t,
                         const ClassFunction& current, CommandQueue& commands, LayoutProbe* probe) {
    const float label_w = ImGui::GetFontSize() * 7.5f;
    ClassFunction f = current;
    bool changed = false;
    row_label("Kernel", label_w);
    ImGui::Text("%s", to_string(f.kind));
    if (f.kind != ClassFunctionKind::PixelBox) {
        row_label("Sigma (px)", label_w);
        float sigma = float(f.sigma);
        if (ImGui::DragFloat("##sigma", &sigma, 0.01f, 0.1f, 16.0f, "%.2f",
                             ImGuiSliderFlags_AlwaysClamp)) {
            f.sigma = sigma;
            changed = true;
        }
        if (ImGui::IsItemActivated()) ++state.gesture;
        probe_widget(probe, "function.sigma");
    }
    if (f.kind == ClassFunctionKind::PixelGaussianPerceptual) {
        row_label("Perceptual sigma", label_w);
        float ps = float(f.perceptual_sigma);
        if (ImGui::DragFloat("##psigma", &ps, 0.01f, 0.1f, 16.0f, "%.2f",
                             ImGuiSliderFlags_AlwaysClamp)) {
            f.perceptual_sigma = ps;
            changed = true;
        }
        if (ImGui::IsItemActivated()) ++state.gesture;
        probe_widget(probe, "function.perceptual_sigma");
    }
    row_label("Radius (px)", label_w);
    int radius = f.radius;
    if (ImGui::SliderInt("##radius", &radius, -1, 16, radius < 0 ? "automatic" : "%d")) {
        f.radius = radius;
        changed = true;
    }
    if (ImGui::IsItemActivated()) ++state.gesture;
    probe_widget(probe, "function.radius");
    if (changed)
        submit(state, scene, t, f, "pixel kernel", "kernel." + std::to_string(state.gesture),
               commands);
}

void presets_popup(ClassPanelState& state, const Scene& scene, int t, CommandQueue& commands,
                   LayoutProbe* probe) {
    if (ImGui::Button("Presets...")) ImGui::OpenPopup("##presets");
    probe_widget(probe, "function.presets");
    if (!ImGui::BeginPopup("##presets")) return;
    ImGui::SetNextItemWidth(ImGui::GetFontSize() * 6);
    ImGui::SliderInt("steps k", &state.preset_steps, 1, 16);
    probe_widget(probe, "function.presets.steps");
    ImGui::Separator();
    for (CurvePreset p : {CurvePreset::Constant, CurvePreset::RampUp, CurvePreset::RampDown,
                          CurvePreset::StaircaseEqual, CurvePreset::StaircasePowerOf2}) {
        if (ImGui::Selectable(to_string(p))) {
            ++state.gesture;
            submit(state, scene, t, make_curve_preset(p, state.preset_steps), "function preset", "",
                   commands);
        }
        probe_widget(probe, "function.presets." + probe_slug(to_string(p)));
    }
    ImGui::EndPopup();
}

}  // namespace

void function_editor(ClassPanelState& state, const Scene& scene, int t, CommandQueue& commands,
                     LayoutProbe* probe) {
    const ClassSpec& spec = scene.classes[t];
    if (state.has_draft && state.draft_class != t) state.has_draft = false;
    if (is_pixel_kernel(spec.function.kind)) {
        pixel_kernel_editor(state, scene, t, spec.function, commands, probe);
    } else {
        ClassFunction f = state.has_draft ? state.draft : spec.function;
        ImGui::SetNextItemWidth(ImGui::GetFontSize() * 11);
        std::vector<std::string> kinds;
        int kind = 0;
        for (ClassFunctionKind k : kIndexKinds) {
            if (k == f.kind) kind = int(kinds.size());
            kinds.push_back(kind_label(k));
        }
        if (combo("##kind", &kind, kinds, probe, "function.kind")) {
            ClassFunction g = f;
            convert_function(g, kIndexKinds[kind]);
            ++state.gesture;
            submit(state, scene, t, g, "function type", "", commands);
            f = g;
        }
        ImGui::SameLine();
        presets_popup(state, scene, t, commands, probe);

        const float height = ImGui::GetFontSize() * 9.5f;
        ClassFunction edited = f;
        if (curve_editor("##curve", state.curve, edited, scene.points.count, ImVec2(-1, height),
                         class_color(spec.name, t), probe, "curve." + std::to_string(t)))
            submit(state, scene, t, edited, "edit curve",
                   "curve." + std::to_string(state.curve.gesture), commands);
        ImGui::PushTextWrapPos(0);
        ImGui::TextDisabled(
            is_curve(f.kind)
                ? "Drag a point to move it; double-click to add one, right-click to remove one."
                : "Drag the box's edges.");
        ImGui::PopTextWrapPos();
        if (state.has_draft) {
            ImGui::PushTextWrapPos(0);
            ImGui::TextColored(theme_vec4(ThemeColor::Warning), "Not applied: %s",
                               state.draft_error.c_str());
            ImGui::PopTextWrapPos();
            if (ImGui::SmallButton("Normalise (max = 1)")) {
                ClassFunction g = state.draft;
                normalise_function(g);
                submit(state, scene, t, g, "normalise curve", "", commands);
            }
            probe_widget(probe, "function.normalise");
            ImGui::SameLine();
            if (ImGui::SmallButton("Revert")) state.has_draft = false;
            probe_widget(probe, "function.revert");
        }
        subclass_summary(state, scene, state.has_draft ? state.draft : spec.function);
    }
}

}  // namespace fsot::ui
