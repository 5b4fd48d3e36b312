#include "app/studio/studio_settings.h"

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>

#include "core/atomic_file.h"
#include "core/error.h"

namespace fsot::studio {
namespace {

namespace fs = std::filesystem;
using json = nlohmann::json;

template <class T>
void read(const json& j, const char* key, T* value) {
    if (j.contains(key)) *value = j.at(key).get<T>();
}

}  // namespace

void StudioSettings::add_recent(const std::string& path) {
    std::error_code ec;
    std::string full = fs::absolute(path, ec).lexically_normal().string();
    if (ec) full = path;
    recent.erase(std::remove(recent.begin(), recent.end(), full), recent.end());
    recent.insert(recent.begin(), full);
    if (recent.size() > kRecent) recent.resize(kRecent);
}

std::string default_settings_path() {
    const char* xdg = std::getenv("XDG_CONFIG_HOME");
    const char* home = std::getenv("HOME");
    fs::path dir = xdg && *xdg ? fs::path(xdg) : fs::path(home ? home : ".") / ".config";
    return (dir / "fsot-studio" / "settings.json").string();
}

StudioSettings load_settings(const std::string& path, std::string* problem) {
    StudioSettings s;
    std::ifstream in(path);
    if (!in) return s;
    try {
        json j = json::parse(in);
        read(j, "recent", &s.recent);
        read(j, "export_folder", &s.export_folder);
        read(j, "image_folder", &s.image_folder);
        read(j, "ui_scale", &s.ui_scale);
        read(j, "window_width", &s.window_width);
        read(j, "window_height", &s.window_height);
        if (j.contains("layout")) {
            const json& l = j["layout"];
            read(l, "left", &s.layout.left);
            read(l, "right", &s.layout.right);
            read(l, "plots", &s.layout.plots);
            read(l, "optimizer", &s.layout.optimizer);
        }
        if (s.recent.size() > StudioSettings::kRecent) s.recent.resize(StudioSettings::kRecent);
        if (!(s.ui_scale >= 0.5f && s.ui_scale <= 3.0f)) s.ui_scale = 1.0f;
    } catch (const json::exception& e) {
        *problem = "settings " + path + " ignored (" + e.what() + ")";
        return StudioSettings{};
    }
    return s;
}

void save_settings(const StudioSettings& s, const std::string& path) {
    std::error_code ec;
    fs::create_directories(fs::path(path).parent_path(), ec);
    json j;
    j["recent"] = s.recent;
    j["export_folder"] = s.export_folder;
    j["image_folder"] = s.image_folder;
    j["ui_scale"] = s.ui_scale;
    j["window_width"] = s.window_width;
    j["window_height"] = s.window_height;
    j["layout"] = {{"left", s.layout.left},
                   {"right", s.layout.right},
                   {"plots", s.layout.plots},
                   {"optimizer", s.layout.optimizer}};
    write_file_atomically(path, [&](std::ostream& out) { out << j.dump(2) << "\n"; });
}

}  // namespace fsot::studio
