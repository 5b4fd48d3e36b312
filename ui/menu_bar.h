#pragma once
#include <string>
#include <vector>

#include "core/presets.h"
#include "ui/commands.h"
#include "ui/path_prompt.h"
#include "ui/points_panel.h"
#include "ui/status_bar.h"

namespace fsot::ui {

struct MenuBarInfo {
    std::vector<Preset> presets;
    std::string scene_path;  // the open file, "" when never saved
    std::string save_path;   // where Save writes when there is no file yet
    bool modified = false;
    bool can_undo = false, can_redo = false;
    std::string undo_label, redo_label;
    int selected_class = 0;
    std::string selected_class_name;
};

struct MenuBarState {
    bool show_keys = false;
};

// File (open, save, export points, screenshot, quit), Edit (undo, redo), Presets (every
// built-in scene), View (reset the view, tiling, underlay, the log), Help (keys).
void menu_bar(MenuBarState& state, const MenuBarInfo& info, PointsViewState& view,
              StatusBarState& status, CommandQueue& commands, PathPrompt& prompt);
// The key reference window, when opened from the Help menu (or F1).
void keys_window(MenuBarState& state);

}  // namespace fsot::ui
