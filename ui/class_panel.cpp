#include "ui/class_panel.h"

#include <algorithm>

#include "ui/class_list.h"
#include "ui/function_editor.h"
#include "ui/target_editor.h"
#include "ui/widgets.h"

namespace fsot::ui {
namespace {

// Point count and dimension: a new count re-initialises the points, so it applies on Enter.
void points_settings(ClassPanelState& state, const Scene& scene, CommandQueue& commands,
                     LayoutProbe* probe) {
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
    probe_widget(probe, "classes.point_count");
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
    probe_widget(probe, "classes.dimension");
}

}  // namespace

int shown_class(const ClassPanelState& state, const Scene& scene) {
    return std::clamp(state.selected, 0, int(scene.classes.size()) - 1);
}

void class_panel(ClassPanelState& state, const Scene& scene, CommandQueue& commands,
                 FileRequests& files, LayoutProbe* probe) {
    points_settings(state, scene, commands, probe);
    section_title("Classes");
    class_list(state, scene, commands, probe);
    // The selection may name a class this frame's scene does not have (yet: Add class selects
    // the new class before the app applies the edit after the UI pass; or no more: an undo
    // took it away): the editors show one that exists.
    const int t = shown_class(state, scene);
    section_title(("Class function: " + scene.classes[t].name).c_str());
    function_editor(state, scene, t, commands, probe);
    section_title("Target distribution");
    target_editor(state, scene, t, commands, files, probe);
}

}  // namespace fsot::ui
