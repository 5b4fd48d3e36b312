#include "ui/menu_bar.h"

#include <imgui.h>

#include "ui/theme.h"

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
    {"Ctrl+O", "open a scene"},
    {"Ctrl+S", "save the scene"},
    {"Ctrl+E", "export the points"},
    {"F12", "save a screenshot"},
    {"F1", "this window"},
    {"Ctrl+Q", "quit"},
    {"Mouse wheel", "zoom the points view about the cursor"},
    {"Drag", "pan the points view; move curve control points"},
    {"Double-click", "fit the view; add a control point on a curve"},
    {"Right-click", "remove a control point"},
};

void file_menu(const MenuBarInfo& info, CommandQueue& commands, PathPrompt& prompt) {
    if (!ImGui::BeginMenu("File")) return;
    if (ImGui::MenuItem("Open scene...", "Ctrl+O"))
        request_path(prompt, "Open a scene file", info.scene_path,
                     "JSON, as written by fsot and fsot-studio",
                     [](const std::string& p) { return Command(OpenScene{p}); });
    if (ImGui::MenuItem("Save scene", "Ctrl+S")) commands.push(SaveScene{""});
    if (ImGui::MenuItem("Save scene as..."))
        request_path(prompt, "Save the scene as",
                     info.scene_path.empty() ? info.save_path : info.scene_path, "",
                     [](const std::string& p) { return Command(SaveScene{p}); });
    ImGui::Separator();
    const int t = info.selected_class;
    if (ImGui::MenuItem(("Target image for '" + info.selected_class_name + "'...").c_str()))
        request_path(prompt, "Target image for class '" + info.selected_class_name + "'", "",
                     "PNG, JPEG, EXR, PGM/PPM, PFM (or drop the file on the window)",
                     [t](const std::string& p) {
                         return Command(SetTargetImage{t, p});
                     });
    if (ImGui::MenuItem("Export points...", "Ctrl+E"))
        request_path(prompt, "Export the points", "out/points.txt",
                     ".txt, .csv, .npy or .bin (from the extension)",
                     [](const std::string& p) { return Command(ExportPoints{p}); });
    if (ImGui::MenuItem("Save screenshot...", "F12"))
        request_path(prompt, "Save a screenshot of the window", "out/screenshot.png", "PNG",
                     [](const std::string& p) { return Command(SaveScreenshot{p}); });
    ImGui::Separator();
    if (ImGui::MenuItem("Quit", "Ctrl+Q")) commands.push(Quit{});
    ImGui::EndMenu();
}

}  // namespace

void menu_bar(MenuBarState& state, const MenuBarInfo& info, PointsViewState& view,
              StatusBarState& status, CommandQueue& commands, PathPrompt& prompt) {
    if (!ImGui::BeginMainMenuBar()) return;
    file_menu(info, commands, prompt);
    if (ImGui::BeginMenu("Edit")) {
        if (ImGui::MenuItem(("Undo " + info.undo_label).c_str(), "Ctrl+Z", false, info.can_undo))
            commands.push(Undo{});
        if (ImGui::MenuItem(("Redo " + info.redo_label).c_str(), "Ctrl+Y", false, info.can_redo))
            commands.push(Redo{});
        ImGui::EndMenu();
    }
    if (ImGui::BeginMenu("Presets")) {
        for (const Preset& p : info.presets) {
            if (ImGui::MenuItem(p.name.c_str())) commands.push(LoadPreset{p.name});
            if (ImGui::IsItemHovered()) ImGui::SetTooltip("%s", p.description.c_str());
        }
        ImGui::EndMenu();
    }
    if (ImGui::BeginMenu("View")) {
        if (ImGui::MenuItem("Fit points view", "F")) view.camera = PointViewCamera{};
        if (ImGui::MenuItem("Tile 3x3", "T", view.tiled)) {
            view.tiled = !view.tiled;
            view.camera = PointViewCamera{};
        }
        ImGui::MenuItem("Target underlay", nullptr, &view.underlay);
        ImGui::MenuItem("Log", nullptr, &status.show_log);
        ImGui::EndMenu();
    }
    if (ImGui::BeginMenu("Help")) {
        ImGui::MenuItem("Keys and mouse", "F1", &state.show_keys);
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

void keys_window(MenuBarState& state) {
    if (!state.show_keys) return;
    ImGui::SetNextWindowPos(ImGui::GetMainViewport()->GetCenter(), ImGuiCond_Appearing,
                            ImVec2(0.5f, 0.5f));
    if (ImGui::Begin("Keys and mouse", &state.show_keys,
                     ImGuiWindowFlags_AlwaysAutoResize | ImGuiWindowFlags_NoSavedSettings)) {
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
    }
    ImGui::End();
}

}  // namespace fsot::ui
