#include "ui/class_list.h"

#include <imgui_stdlib.h>

#include <algorithm>

#include "ui/class_palette.h"
#include "ui/widgets.h"

namespace fsot::ui {

void class_list(ClassPanelState& state, const Scene& scene, CommandQueue& commands,
                LayoutProbe* probe) {
    const ImGuiTableFlags flags =
        ImGuiTableFlags_RowBg | ImGuiTableFlags_BordersInnerH | ImGuiTableFlags_SizingFixedFit;
    int remove = -1;
    const int shown = shown_class(state, scene);
    if (ImGui::BeginTable("##classes", 4, flags)) {
        const float font = ImGui::GetFontSize();
        ImGui::TableSetupColumn("##color", ImGuiTableColumnFlags_WidthFixed, font * 1.1f);
        ImGui::TableSetupColumn("Name", ImGuiTableColumnFlags_WidthStretch);
        ImGui::TableSetupColumn("Weight", ImGuiTableColumnFlags_WidthFixed, font * 4.6f);
        ImGui::TableSetupColumn("##remove", ImGuiTableColumnFlags_WidthFixed,
                                ImGui::GetFrameHeight());
        for (int t = 0; t < int(scene.classes.size()); ++t) {
            const ClassSpec& c = scene.classes[t];
            ImGui::PushID(t);
            const std::string row = "classes.row." + std::to_string(t);
            ImGui::TableNextRow();
            if (t == shown)
                ImGui::TableSetBgColor(ImGuiTableBgTarget_RowBg0,
                                       theme_u32(ThemeColor::Accent, 0.18f));
            ImGui::TableSetColumnIndex(0);
            color_swatch(class_color(c.name, t), font * 0.8f);
            if (ImGui::IsItemClicked()) state.selected = t;
            probe_widget(probe, row + ".color");
            ImGui::TableSetColumnIndex(1);
            std::string name = c.name;
            ImGui::SetNextItemWidth(-1);
            if (ImGui::InputText("##name", &name)) {
                Scene edited = scene;
                edited.classes[t].name = name;
                commands.push(
                    EditScene{edited, "rename class", "rename." + std::to_string(state.gesture)});
            }
            if (ImGui::IsItemActivated()) {
                ++state.gesture;
                state.selected = t;
            }
            probe_widget(probe, row + ".name");
            ImGui::TableSetColumnIndex(2);
            float weight = float(c.weight);
            ImGui::SetNextItemWidth(-1);
            if (ImGui::DragFloat("##weight", &weight, 0.01f, 0.0f, 100.0f, "%.2f",
                                 ImGuiSliderFlags_AlwaysClamp)) {
                Scene edited = scene;
                edited.classes[t].weight = weight;
                commands.push(
                    EditScene{edited, "class weight", "weight." + std::to_string(state.gesture)});
            }
            if (ImGui::IsItemActivated()) {
                ++state.gesture;
                state.selected = t;
            }
            probe_widget(probe, row + ".weight");
            if (ImGui::IsItemHovered())
                ImGui::SetTooltip("kappa: how often this class is optimized (0 = never)");
            ImGui::TableSetColumnIndex(3);
            ImGui::BeginDisabled(scene.classes.size() <= 1);
            if (ImGui::Button("x", ImVec2(ImGui::GetFrameHeight(), 0))) remove = t;
            ImGui::EndDisabled();
            probe_widget(probe, row + ".remove");
            if (ImGui::IsItemHovered()) ImGui::SetTooltip("remove this class");
            ImGui::PopID();
        }
        ImGui::EndTable();
    }
    if (remove >= 0) {
        Scene edited = scene;
        edited.classes.erase(edited.classes.begin() + remove);
        commands.push(EditScene{edited, "remove class " + scene.classes[remove].name, ""});
        // The selection stays on the same class (or its neighbour when it was removed).
        if (shown > remove || shown >= int(edited.classes.size()))
            state.selected = std::max(0, shown - 1);
        else
            state.selected = shown;
    }
    const bool add = ImGui::Button("Add class");
    probe_widget(probe, "classes.add_class");
    if (add) {
        Scene edited = scene;
        ClassSpec c;
        c.name = "class " + std::to_string(scene.classes.size());
        c.function = scene.points.coordinate == ClassCoordinate::Pixel ? ClassFunction::pixel_box(0)
                                                                       : ClassFunction::box(0, 1);
        edited.classes.push_back(c);
        commands.push(EditScene{edited, "add class", ""});
        // Selected from the next frame, once the edit is applied: this frame's scene (which
        // the editors below read) does not have it yet, and the edit may be refused.
        state.selected = int(edited.classes.size()) - 1;
    }
}

}  // namespace fsot::ui
