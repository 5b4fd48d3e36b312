#include "ui/target_editor.h"

#include <imgui_stdlib.h>

#include "ui/widgets.h"

namespace fsot::ui {
namespace {

constexpr const char* kChannels =
    "Luminance\0Red\0Green\0Blue\0Alpha\0Cyan\0Magenta\0Yellow\0Black (K)\0";

// Channel, invert and gamma of an image target; returns true when one changed.
bool image_options(ClassPanelState& state, TargetSpec& t, float label_w) {
    bool changed = false;
    row_label("Channel", label_w);
    int channel = int(t.channel);
    if (ImGui::Combo("##channel", &channel, kChannels)) {
        t.channel = ImageChannel(channel);
        changed = true;
    }
    row_label("Gamma", label_w);
    float gamma = float(t.gamma);
    if (ImGui::SliderFloat("##gamma", &gamma, 0.1f, 8.0f, "%.2f", ImGuiSliderFlags_Logarithmic)) {
        t.gamma = gamma;
        changed = true;
    }
    if (ImGui::IsItemActivated()) ++state.gesture;
    ImGui::Dummy(ImVec2(label_w - ImGui::GetStyle().ItemSpacing.x, 0));
    ImGui::SameLine(label_w);
    changed |= ImGui::Checkbox("Invert (dark = dense, for stippling)", &t.invert);
    return changed;
}

void mixture_editor(ClassPanelState& state, const Scene& scene, int class_index,
                    CommandQueue& commands) {
    Scene edited = scene;
    TargetSpec& target = edited.classes[class_index].target;
    bool changed = false;
    int remove = -1;
    for (int k = 0; k < int(target.components.size()); ++k) {
        ImGui::PushID(k);
        auto& comp = target.components[k];
        ImGui::Separator();
        ImGui::AlignTextToFramePadding();
        ImGui::TextColored(theme_vec4(ThemeColor::TextDim), "Component %d", k + 1);
        ImGui::SameLine();
        ImGui::SetNextItemWidth(ImGui::GetFontSize() * 5);
        float w = float(comp.weight);
        if (ImGui::DragFloat("weight", &w, 0.01f, 0.0f, 100.0f, "%.2f",
                             ImGuiSliderFlags_AlwaysClamp)) {
            comp.weight = w;
            changed = true;
        }
        if (ImGui::IsItemActivated()) ++state.gesture;
        ImGui::SameLine();
        if (ImGui::SmallButton("remove")) remove = k;
        int kind = comp.target.kind == TargetKind::Image ? 1 : 0;
        ImGui::SetNextItemWidth(-1);
        if (ImGui::Combo("##kind", &kind, "Uniform\0Image\0")) {
            comp.target.kind = kind == 1 ? TargetKind::Image : TargetKind::Uniform;
            changed = true;
        }
        if (comp.target.kind == TargetKind::Image) {
            ImGui::SetNextItemWidth(-1);
            changed |=
                ImGui::InputTextWithHint("##path", "image path (Enter to apply)", &comp.target.path,
                                         ImGuiInputTextFlags_EnterReturnsTrue);
            changed |= image_options(state, comp.target, ImGui::GetFontSize() * 5);
        }
        ImGui::PopID();
    }
    if (remove >= 0 && target.components.size() > 1) {
        target.components.erase(target.components.begin() + remove);
        changed = true;
    }
    if (ImGui::Button("Add component")) {
        target.components.push_back({1.0, TargetSpec::uniform()});
        changed = true;
    }
    if (changed)
        commands.push(
            EditScene{edited, "mixture target", "mixture." + std::to_string(state.gesture)});
}

}  // namespace

void target_editor(ClassPanelState& state, const Scene& scene, int t, CommandQueue& commands,
                   PathPrompt& prompt) {
    const float label_w = ImGui::GetFontSize() * 5.5f;
    const TargetSpec& current = scene.classes[t].target;
    row_label("Target", label_w);
    int kind = int(current.kind);
    if (ImGui::Combo("##target", &kind, "Uniform\0Image channel\0Mixture\0") &&
        kind != int(current.kind)) {
        Scene edited = scene;
        TargetSpec& target = edited.classes[t].target;
        if (kind == int(TargetKind::Uniform)) {
            target = TargetSpec::uniform();
        } else if (kind == int(TargetKind::Mixture)) {
            TargetSpec mix;
            mix.kind = TargetKind::Mixture;
            mix.components.push_back(
                {1.0, current.kind == TargetKind::Image ? current : TargetSpec::uniform()});
            target = mix;
        } else {
            // An image target needs a path: ask for it; SetTargetImage switches the type.
            request_path(prompt, "Target image for class '" + scene.classes[t].name + "'",
                         state.image_path,
                         "PNG, JPEG, EXR, PGM/PPM, PFM; relative to the scene file's folder",
                         [t](const std::string& path) {
                             return Command(SetTargetImage{t, path});
                         });
        }
        if (kind != int(TargetKind::Image)) commands.push(EditScene{edited, "target type", ""});
    }
    if (current.kind == TargetKind::Image) {
        // Follow the scene (undo, drops, other edits) except while the user is typing.
        if (state.image_path_class != t || !state.image_path_editing) {
            state.image_path = current.path;
            state.image_path_class = t;
        }
        row_label("Image", label_w);
        if (ImGui::InputTextWithHint("##image", "path, or drop an image on the window",
                                     &state.image_path, ImGuiInputTextFlags_EnterReturnsTrue))
            commands.push(SetTargetImage{t, state.image_path});
        state.image_path_editing = ImGui::IsItemActive();
        Scene edited = scene;
        if (image_options(state, edited.classes[t].target, label_w))
            commands.push(
                EditScene{edited, "image target", "image." + std::to_string(state.gesture)});
    } else if (current.kind == TargetKind::Mixture) {
        mixture_editor(state, scene, t, commands);
    }
}

}  // namespace fsot::ui
