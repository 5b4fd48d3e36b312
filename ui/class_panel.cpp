#include "ui/class_panel.h"

#include <algorithm>

#include "ui/class_list.h"
#include "ui/function_editor.h"
#include "ui/target_editor.h"
#include "ui/widgets.h"

namespace fsot::ui {
namespace {

// Point count and dimension: a new count re-initialises the points, so it applies on Enter.
void points_settings(ClassPanelState& state, const Scene& scene, CommandQueue& commands) {
    const float label_w = ImGui::GetFontSize() * 5.5f;
    if (scene.points.coordinate == ClassCoordinate::Pixel) {
        row_label("Points", label_w);
        ImGui::Text("%zu  (%d x %d pixels, %d per pixel)", scene.points.count, scene.points.tile,
                    scene.points.tile, scene.points.spp);
        return;
    }
    if (!ImGui::IsAnyItemActive() || state.count_edit <= 0)
        state.count_edit = int(scene.points.count);
    row_label("Points", label_w);
    const float w = ImGui::GetContentRegionAvail().x;
    ImGui::SetNextItemWidth(w * 0.55f);
    if (ImGui::InputInt("##count", &state.count_edit, 256, 4096,
                        ImGuiInputTextFlags_EnterReturnsTrue)) {
        Scene edited = scene;
        edited.points.count = std::size_t(std::max(1, state.count_edit));
        commands.push(EditScene{edited, "point count", ""});
    }
    if (ImGui::IsItemHovered())
        ImGui::SetTooltip("Enter applies; a new count restarts from white noise");
    ImGui::SameLine();
    int dim = scene.domain.dim;
    ImGui::SetNextItemWidth(-1);
    if (ImGui::SliderInt("##dim", &dim, 1, kMaxDimension, "%dD")) {
        Scene edited = scene;
        edited.domain.dim = dim;
        commands.push(EditScene{edited, "dimension", "dim." + std::to_string(state.gesture)});
    }
    if (ImGui::IsItemActivated()) ++state.gesture;
}

}  // namespace

void class_panel(ClassPanelState& state, const Scene& scene, CommandQueue& commands,
                 PathPrompt& prompt, LayoutProbe* probe) {
    state.selected = std::clamp(state.selected, 0, int(scene.classes.size()) - 1);
    points_settings(state, scene, commands);
    section_title("Classes");
    class_list(state, scene, commands);
    const int t = state.selected;
    section_title(("Class function: " + scene.classes[t].name).c_str());
    function_editor(state, scene, t, commands, probe);
    section_title("Target distribution");
    target_editor(state, scene, t, commands, prompt);
}

}  // namespace fsot::ui
