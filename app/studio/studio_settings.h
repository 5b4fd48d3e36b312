#pragma once
#include <string>
#include <vector>

#include "ui/panel_layout.h"

namespace fsot::studio {

// What the studio remembers between interactive runs (headless runs read and write none):
// recent files, the folders of the last export and image, the panel sizes, the UI scale and
// the window size. A JSON file in $XDG_CONFIG_HOME/fsot-studio (else ~/.config/fsot-studio).
struct StudioSettings {
    static constexpr std::size_t kRecent = 10;
    std::vector<std::string> recent;  // scenes and images opened or saved, newest first
    std::string export_folder;        // "" = the working folder
    std::string image_folder;
    ui::LayoutSizes layout;
    float ui_scale = 1.0f;  // on top of the monitor's content scale
    int window_width = 0, window_height = 0;

    // Puts `path` (made absolute) first, once.
    void add_recent(const std::string& path);
};

std::string default_settings_path();
// Defaults when the file does not exist; a file that cannot be read or understood gives the
// defaults too, with the reason in `problem` (the studio shows it and keeps running).
StudioSettings load_settings(const std::string& path, std::string* problem);
// Writes atomically, making the settings folder if needed; throws an Error.
void save_settings(const StudioSettings& settings, const std::string& path);

}  // namespace fsot::studio
