#include "ui/target_editor.h"

#include <imgui_stdlib.h>

#include "ui/widgets.h"

namespace fsot::ui {
namespace {

const std::vector<std::string> kChannels = {"Luminance", "Red",     "Green",  "Blue",     "Alpha",
                                            "Cyan",      "Magenta", "Yellow", "Black (K)"};

// Channel, invert and gamma of an image target; returns true when one changed. `name`
// prefixes the recorded widget names.
bool image_options(ClassPanelState& state, TargetSpec& t, float label_w, LayoutProbe* probe,
                   const std::string& name) {
    bool changed = false;
    row_label("Channel", label_w);
    int channel = int(t.channel);
    if (combo("##channel", &channel, kChannels, probe, name + ".channel")) {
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
    probe_widget(probe, name + ".gamma");
    ImGui::Dummy(ImVec2(label_w - ImGui::GetStyle().ItemSpacing.x, 0));
    ImGui::SameLine(label_w);
    changed |= ImGui::Checkbox("Invert (dark = dense, for stippling)", &t.invert);
    probe_widget(probe, name + ".invert");
    return changed;
}

void mixture_editor(ClassPanelState& state, const Scene& scene, int class_index,
                    CommandQueue& commands, LayoutProbe* probe) {
    Scene edited = scene;
    TargetSpec& target = edited.classes[class_index].target;
    bool changed = false;
    int remove = -1;
    for (int k = 0; k < int(target.components.size()); ++k) {
        ImGui::PushID(k);
        const std::string name = "target.component." + std::to_string(k);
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
        probe_widget(probe, name + ".weight");
        ImGui::SameLine();
        if (ImGui::SmallButton("remove")) remove = k;
        probe_widget(probe, name + ".remove");
        int kind = comp.target.kind == TargetKind::Image ? 1 : 0;
        ImGui::SetNextItemWidth(-1);
        if (combo("##kind", &kind, {"Uniform", "Image"}, probe, name + ".kind")) {
            comp.target.kind = kind == 1 ? TargetKind::Image : TargetKind::Uniform;
            changed = true;
        }
        if (comp.target.kind == TargetKind::Image) {
            ImGui::SetNextItemWidth(-1);
            changed |=
                ImGui::InputTextWithHint("##path", "image path (Enter to apply)", &comp.target.path,
                                         ImGuiInputTextFlags_EnterReturnsTrue);
            probe_widget(probe, name + ".path");
            changed |= image_options(state, comp.target, ImGui::GetFontSize() * 5, probe, name);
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
    probe_widget(probe, "target.add_component");
    if (changed)
        commands.push(
            EditScene{edited, "mixture target", "mixture." + std::to_string(state.gesture)});
}

}  // namespace

void target_editor(ClassPanelState& state, const Scene& scene, int t, CommandQueue& commands,
                   FileRequests& files, LayoutProbe* probe) {
    const float label_w = ImGui::GetFontSize() * 5.5f;
    const TargetSpec& current = scene.classes[t].target;
    row_label("Target", label_w);
    int kind = int(current.kind);
    if (combo("##target", &kind, {"Uniform", "Image channel", "Mixture"}, probe, "target.kind")) {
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
            files.ask(target_image_request(t, scene.classes[t].name));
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
        probe_widget(probe, "target.image");
        Scene edited = scene;
        if (image_options(state, edited.classes[t].target, label_w, probe, "target"))
            commands.push(
                EditScene{edited, "image target", "image." + std::to_string(state.gesture)});
    } else if (current.kind == TargetKind::Mixture) {
        mixture_editor(state, scene, t, commands, probe);
    }
}

}  // namespace fsot::ui
