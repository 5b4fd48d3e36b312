#pragma once
#include <string>
#include <vector>

namespace fsot::ui {

// Files as the studio's dialogs see them, free of ImGui so that tests call them directly.

struct FolderEntry {
    std::string name;
    bool is_folder = false;
};

// Whether `path`'s extension (any case) is one of `extensions` (".json"); any file when empty.
bool has_extension(const std::string& path, const std::vector<std::string>& extensions);

// The entries of `folder`: folders first, then the files with one of `extensions`, each group
// sorted by name; hidden (dot) entries are left out. An unreadable folder has none.
std::vector<FolderEntry> list_folder(const std::string& folder,
                                     const std::vector<std::string>& extensions);

// Completes the last part of a typed path against what its folder holds: the longest common
// prefix of the matching entries, with a '/' after a folder that alone matches. Returns the
// path unchanged when nothing (or nothing longer) matches.
std::string complete_path(const std::string& typed, const std::vector<std::string>& extensions);

// Why a file cannot be written at `path`, "" when it can: it is empty, it names a folder (or
// ends with '/'), or its folder does not exist. The studio makes no folders.
std::string save_path_problem(const std::string& path);

// The folder part of a path ("." for a bare file name).
std::string folder_of(const std::string& path);

}  // namespace fsot::ui
