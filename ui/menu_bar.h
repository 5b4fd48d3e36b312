#pragma once
#include <string>
#include <vector>

#include "core/presets.h"
#include "ui/commands.h"
#include "ui/file_request.h"
#include "ui/layout_probe.h"
#include "ui/panel_layout.h"
#include "ui/points_panel.h"
#include "ui/status_bar.h"

namespace fsot::ui {

struct ExampleScene {
    std::string name;  // the file's stem, "stipple-camera"
    std::string path;
};

struct MenuBarInfo {
    std::vector<Preset> presets;
    std::vector<ExampleScene> examples;  // assets/scenes
    std::vector<std::string> recent;     // newest first
    std::string scene_path;              // the open file, "" when never saved
    std::string scene_name;
    bool modified = false;
    bool can_undo = false, can_redo = false;
    std::string undo_label, redo_label;
    int selected_class = 0;
    std::string selected_class_name;
    float ui_scale = 1;
};

struct MenuBarState {
    bool show_keys = false;
    float ui_scale = 1;  // the View menu's choice; the app applies it
};

// File (new, open, recent, save, export, screenshot, quit), Edit (undo, redo), Presets
// (the built-in scenes and the example scenes of assets/scenes), View (the points view, the
// log, the UI scale, the layout), Help (keys).
void menu_bar(MenuBarState& state, const MenuBarInfo& info, PointsViewState& view,
              StatusBarState& status, LayoutSizes& layout, CommandQueue& commands,
              FileRequests& files, LayoutProbe* probe);
// The key reference window, when opened from the Help menu (or F1).
void keys_window(MenuBarState& state, LayoutProbe* probe);

}  // namespace fsot::ui
