#include "ui/file_paths.h"

#include <algorithm>
#include <cctype>
#include <filesystem>

namespace fsot::ui {
namespace {

namespace fs = std::filesystem;

std::string lower(std::string s) {
    std::transform(s.begin(), s.end(), s.begin(),
                   [](unsigned char c) { return char(std::tolower(c)); });
    return s;
}

bool is_folder(const fs::path& p) {
    std::error_code ec;
    return fs::is_directory(p, ec);
}

}  // namespace

bool has_extension(const std::string& path, const std::vector<std::string>& extensions) {
    if (extensions.empty()) return true;
    const std::string ext = lower(fs::path(path).extension().string());
    return std::find(extensions.begin(), extensions.end(), ext) != extensions.end();
}

std::vector<FolderEntry> list_folder(const std::string& folder,
                                     const std::vector<std::string>& extensions) {
    std::vector<FolderEntry> folders, files;
    std::error_code ec;
    fs::directory_iterator it(folder.empty() ? "." : folder, ec), end;
    for (; !ec && it != end; it.increment(ec)) {
        const std::string name = it->path().filename().string();
        if (name.empty() || name[0] == '.') continue;
        if (is_folder(it->path()))
            folders.push_back({name, true});
        else if (has_extension(name, extensions))
            files.push_back({name, false});
    }
    auto by_name = [](const FolderEntry& a, const FolderEntry& b) {
        return lower(a.name) < lower(b.name);
    };
    std::sort(folders.begin(), folders.end(), by_name);
    std::sort(files.begin(), files.end(), by_name);
    folders.insert(folders.end(), files.begin(), files.end());
    return folders;
}

std::string complete_path(const std::string& typed, const std::vector<std::string>& extensions) {
    const std::size_t slash = typed.find_last_of('/');
    const std::string folder =
        slash == std::string::npos ? "." : (slash == 0 ? "/" : typed.substr(0, slash));
    const std::string head = slash == std::string::npos ? "" : typed.substr(0, slash + 1);
    const std::string part = slash == std::string::npos ? typed : typed.substr(slash + 1);
    std::vector<FolderEntry> matches;
    for (const FolderEntry& e : list_folder(folder, extensions))
        if (e.name.compare(0, part.size(), part) == 0) matches.push_back(e);
    if (matches.empty()) return typed;
    std::string common = matches[0].name;
    for (const FolderEntry& e : matches) {
        std::size_t k = 0;
        while (k < common.size() && k < e.name.size() && common[k] == e.name[k]) ++k;
        common.resize(k);
    }
    if (matches.size() == 1 && matches[0].is_folder) common += '/';
    return common.size() > part.size() || matches.size() == 1 ? head + common : typed;
}

std::string save_path_problem(const std::string& path) {
    if (path.empty()) return "no file name";
    if (path.back() == '/' || is_folder(path)) return "'" + path + "' is a folder, not a file";
    const std::string folder = folder_of(path);
    if (!is_folder(folder)) return "folder '" + folder + "' does not exist";
    return "";
}

std::string folder_of(const std::string& path) {
    const fs::path parent = fs::path(path).parent_path();
    return parent.empty() ? "." : parent.string();
}

}  // namespace fsot::ui
