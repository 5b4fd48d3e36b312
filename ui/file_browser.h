#pragma once
#include <string>
#include <vector>

#include "ui/commands.h"
#include "ui/file_paths.h"
#include "ui/file_request.h"
#include "ui/layout_probe.h"

namespace fsot::ui {

// The studio's own file dialog, for systems without zenity or kdialog: the folder's listing
// (folders first, then the files the request accepts), a path field that Tab completes, and
// Open / Save. A save path that names a folder, or a file in a missing folder, is refused in
// the dialog; an existing file is replaced only after a second confirmation.
struct FileBrowserState {
    bool open_requested = false;
    FileRequest request;
    std::string folder;  // the folder listed (absolute)
    std::string path;    // the path field
    std::string listed;  // the folder `entries` are of
    std::vector<FolderEntry> entries;
    std::string problem;        // why the last confirmation was refused
    std::string replace_armed;  // the existing file a second Save replaces
};

void open_file_browser(FileBrowserState& state, FileRequest request, const std::string& folder);
// Draws the dialog while it is open; pushes the request's command on a confirmed path.
void file_browser(FileBrowserState& state, CommandQueue& commands, LayoutProbe* probe);

// What confirming `typed` in `folder` does: the absolute path it names (relative paths are
// taken in `folder`). Pure, for tests.
std::string resolve_in_folder(const std::string& folder, const std::string& typed);

}  // namespace fsot::ui
