#include "ui/menu_bar.h"

#include <imgui.h>

#include <cmath>

#include "ui/theme.h"
#include "ui/widgets.h"

namespace fsot::ui {
namespace {

struct Key {
    const char* keys;
    const char* action;
};
constexpr Key kKeys[] = {
    {"Space", "play / pause"},
    {"S", "one iteration (when paused)"},
    {"R", "reset to white noise"},
    {"T", "toggle the 3x3 tiling preview"},
    {"F", "fit the points view"},
    {"Ctrl+Z / Ctrl+Y", "undo / redo a scene edit"},
    {"Ctrl+N", "a new scene"},
    {"Ctrl+O", "open a scene, or an image to stipple"},
    {"Ctrl+S, Ctrl+Shift+S", "save the scene, save it as"},
    {"Ctrl+E", "export the points"},
    {"F12", "save a screenshot (in the export folder)"},
    {"F1", "this window"},
    {"Ctrl+Q", "quit"},
    {"Mouse wheel", "zoom the points view about the cursor"},
    {"Drag", "pan the points view; move curve control points"},
    {"Double-click", "fit the view; add a control point on a curve; reset a panel seam"},
    {"Drop a file", "a scene opens, an image becomes the class's target, points load"},
    {"Right-click", "remove a control point"},
};

// A menu item recorded for tests as "<menu>.<label slug>"; returns whether it was chosen.
bool item(const char* label, const char* shortcut, const std::string& name, LayoutProbe* probe,
          bool selected = false, bool enabled = true) {
    const bool chosen = ImGui::MenuItem(label, shortcut, selected, enabled);
    probe_widget(probe, name, WidgetKind::MenuItem);
    return chosen;
}

void file_menu(const MenuBarInfo& info, CommandQueue& commands, FileRequests& files,
               LayoutProbe* probe) {
    if (!begin_menu("File", probe, "menu.file")) return;
    if (item("New scene", "Ctrl+N", "menu.file.new", probe)) commands.push(NewScene{});
    if (item("Open...", "Ctrl+O", "menu.file.open", probe)) files.ask(open_scene_request());
    if (ImGui::IsItemHovered()) ImGui::SetTooltip("a scene (.json), or an image to stipple");
    if (begin_menu("Open recent", probe, "menu.file.recent", WidgetKind::MenuItem)) {
        for (std::size_t k = 0; k < info.recent.size(); ++k)
            if (item(info.recent[k].c_str(), nullptr, "menu.file.recent." + std::to_string(k),
                     probe))
                commands.push(OpenScene{info.recent[k]});
        if (info.recent.empty()) ImGui::TextDisabled("(none yet)");
        ImGui::Separator();
        if (item("Clear the list", nullptr, "menu.file.recent.clear", probe, false,
                 !info.recent.empty()))
            commands.push(ClearRecent{});
        ImGui::EndMenu();
    }
    ImGui::Separator();
    if (item("Save", "Ctrl+S", "menu.file.save", probe)) commands.push(SaveScene{""});
    if (item("Save as...", "Ctrl+Shift+S", "menu.file.save_as", probe))
        files.ask(save_scene_request(info.scene_path, info.scene_name));
    ImGui::Separator();
    if (item(("Target image for '" + info.selected_class_name + "'...").c_str(), nullptr,
             "menu.file.target_image", probe))
        files.ask(target_image_request(info.selected_class, info.selected_class_name));
    if (item("Export points...", "Ctrl+E", "menu.file.export_points", probe))
        files.ask(export_points_request(info.scene_name));
    if (item("Save screenshot", "F12", "menu.file.screenshot", probe))
        commands.push(SaveScreenshot{""});
    if (ImGui::IsItemHovered()) ImGui::SetTooltip("a PNG of the window in the export folder");
    ImGui::Separator();
    if (item("Quit", "Ctrl+Q", "menu.file.quit", probe)) commands.push(Quit{});
    ImGui::EndMenu();
}

void presets_menu(const MenuBarInfo& info, CommandQueue& commands, LayoutProbe* probe) {
    if (!begin_menu("Presets", probe, "menu.presets")) return;
    ImGui::TextDisabled("Built in");
    for (const Preset& p : info.presets) {
        if (item(p.name.c_str(), nullptr, "menu.presets." + probe_slug(p.name), probe))
            commands.push(LoadPreset{p.name});
        if (ImGui::IsItemHovered()) ImGui::SetTooltip("%s", p.description.c_str());
    }
    if (!info.examples.empty()) {
        ImGui::Separator();
        ImGui::TextDisabled("Example scenes");
        for (const ExampleScene& e : info.examples) {
            if (item(e.name.c_str(), nullptr, "menu.presets.example." + probe_slug(e.name), probe))
                commands.push(OpenScene{e.path, true});
            if (ImGui::IsItemHovered())
                ImGui::SetTooltip("%s\n(opens a copy: Save asks where to keep it)", e.path.c_str());
        }
    }
    ImGui::EndMenu();
}

void view_menu(MenuBarState& state, const MenuBarInfo& info, PointsViewState& view,
               StatusBarState& status, LayoutSizes& layout, LayoutProbe* probe) {
    if (!begin_menu("View", probe, "menu.view")) return;
    if (item("Fit points view", "F", "menu.view.fit", probe)) view.camera = PointViewCamera{};
    if (item("Tile 3x3", "T", "menu.view.tile", probe, view.tiled)) {
        view.tiled = !view.tiled;
        view.camera = PointViewCamera{};
    }
    if (item("Target underlay", nullptr, "menu.view.underlay", probe, view.underlay))
        view.underlay = !view.underlay;
    if (item("Log", nullptr, "menu.view.log", probe, status.show_log))
        status.show_log = !status.show_log;
    ImGui::Separator();
    if (begin_menu("UI scale", probe, "menu.view.scale", WidgetKind::MenuItem)) {
        for (int percent : {75, 100, 125, 150, 175, 200}) {
            const std::string label = std::to_string(percent) + "%";
            const float scale = float(percent) / 100;
            if (item(label.c_str(), nullptr, "menu.view.scale." + std::to_string(percent), probe,
                     std::abs(info.ui_scale - scale) < 0.01f))
                state.ui_scale = scale;
        }
        ImGui::EndMenu();
    }
    if (item("Reset panel sizes", nullptr, "menu.view.reset_layout", probe)) layout = {};
    if (ImGui::IsItemHovered())
        ImGui::SetTooltip(
            "drag the seams between panels to resize them; double-click one to reset it");
    ImGui::EndMenu();
}

}  // namespace

void menu_bar(MenuBarState& state, const MenuBarInfo& info, PointsViewState& view,
              StatusBarState& status, LayoutSizes& layout, CommandQueue& commands,
              FileRequests& files, LayoutProbe* probe) {
    if (!ImGui::BeginMainMenuBar()) return;
    file_menu(info, commands, files, probe);
    if (begin_menu("Edit", probe, "menu.edit")) {
        // "###": one item whatever the edit it would undo.
        if (item(("Undo " + info.undo_label + "###undo").c_str(), "Ctrl+Z", "menu.edit.undo", probe,
                 false, info.can_undo))
            commands.push(Undo{});
        if (item(("Redo " + info.redo_label + "###redo").c_str(), "Ctrl+Y", "menu.edit.redo", probe,
                 false, info.can_redo))
            commands.push(Redo{});
        ImGui::EndMenu();
    }
    presets_menu(info, commands, probe);
    view_menu(state, info, view, status, layout, probe);
    if (begin_menu("Help", probe, "menu.help")) {
        if (item("Keys and mouse", "F1", "menu.help.keys", probe, state.show_keys))
            state.show_keys = !state.show_keys;
        ImGui::EndMenu();
    }
    // The scene's file on the right of the bar, marked when it has unsaved edits.
    std::string file = info.scene_path.empty() ? "unsaved scene" : info.scene_path;
    if (info.modified) file += "  (modified)";
    float w = ImGui::CalcTextSize(file.c_str()).x;
    ImGui::SetCursorPosX(ImGui::GetWindowWidth() - w - ImGui::GetStyle().WindowPadding.x * 2);
    ImGui::TextColored(theme_vec4(ThemeColor::TextDim), "%s", file.c_str());
    ImGui::EndMainMenuBar();
}

void keys_window(MenuBarState& state, LayoutProbe* probe) {
    if (!state.show_keys) return;
    ImGui::SetNextWindowPos(ImGui::GetMainViewport()->GetCenter(), ImGuiCond_Appearing,
                            ImVec2(0.5f, 0.5f));
    if (ImGui::Begin("Keys and mouse", &state.show_keys,
                     ImGuiWindowFlags_AlwaysAutoResize | ImGuiWindowFlags_NoSavedSettings)) {
        if (probe)
            probe->record("window.keys", ImGui::GetWindowPos(),
                          ImVec2(ImGui::GetWindowPos().x + ImGui::GetWindowSize().x,
                                 ImGui::GetWindowPos().y + ImGui::GetWindowSize().y));
        if (ImGui::BeginTable("##keys", 2, ImGuiTableFlags_RowBg)) {
            for (const Key& k : kKeys) {
                ImGui::TableNextRow();
                ImGui::TableSetColumnIndex(0);
                ImGui::TextColored(theme_vec4(ThemeColor::Accent), "%s", k.keys);
                ImGui::TableSetColumnIndex(1);
                ImGui::TextUnformatted(k.action);
            }
            ImGui::EndTable();
        }
        if (ImGui::Button("Close")) state.show_keys = false;
        probe_widget(probe, "window.keys.close");
    }
    ImGui::End();
}

}  // namespace fsot::ui
