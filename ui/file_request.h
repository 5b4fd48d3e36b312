#pragma once
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "ui/commands.h"

namespace fsot::ui {

// A file the user is asked for: which dialog (open or save), where it starts and what it
// shows. Panels post one; the app answers it with the desktop's file dialog (zenity,
// kdialog) or the studio's own browser, and `make` turns the chosen path into the command
// to run. Nothing runs when the user cancels.
struct FileRequest {
    enum class Mode { Open, Save };
    // Where the dialog starts when `folder` is empty: the scene's folder, the last export
    // folder, or the folder of the last image chosen.
    enum class Place { Scene, Export, Image };

    std::string title;
    Mode mode = Mode::Open;
    Place place = Place::Scene;
    std::string folder;                   // "" = by `place`
    std::string name;                     // suggested file name (Save)
    std::string filter_label;             // "Scenes", "Images": the dialog's filter name
    std::vector<std::string> extensions;  // ".json" ...; empty = any file
    std::function<Command(const std::string&)> make;
};

// The one outstanding request of this frame (a newer one replaces it).
struct FileRequests {
    std::optional<FileRequest> next;
    void ask(FileRequest request) { next = std::move(request); }
};

// The requests the studio makes in several places.
FileRequest open_scene_request();
FileRequest save_scene_request(const std::string& current_path, const std::string& scene_name,
                               bool then_pending = false);
FileRequest target_image_request(int class_index, const std::string& class_name);
FileRequest export_points_request(const std::string& scene_name);

inline const std::vector<std::string>& image_extensions() {
    static const std::vector<std::string> k = {".png", ".jpg", ".jpeg", ".exr", ".tif", ".tiff",
                                               ".pgm", ".ppm", ".pfm",  ".bmp", ".hdr"};
    return k;
}

}  // namespace fsot::ui
