#include "app/studio/image_scene.h"

#include <algorithm>
#include <cctype>
#include <filesystem>

namespace fsot::studio {
namespace {

namespace fs = std::filesystem;

std::string lower_extension(const std::string& path) {
    std::string ext = fs::path(path).extension().string();
    std::transform(ext.begin(), ext.end(), ext.begin(),
                   [](unsigned char c) { return char(std::tolower(c)); });
    return ext;
}

}  // namespace

bool is_image_path(const std::string& path) {
    static const char* const kImages[] = {".png", ".jpg", ".jpeg", ".exr", ".tif", ".tiff",
                                          ".pgm", ".ppm", ".pfm",  ".bmp", ".hdr"};
    const std::string ext = lower_extension(path);
    return std::any_of(std::begin(kImages), std::end(kImages),
                       [&](const char* e) { return ext == e; });
}

StippleScene stipple_scene_for_image(const std::string& image_path, std::size_t points) {
    const fs::path path = fs::absolute(image_path).lexically_normal();
    StippleSettings settings = default_stipple_settings(path.filename().string());
    settings.base_dir = path.parent_path().string();
    if (points > 0) settings.points = points;
    return make_stipple_scene(settings);
}

}  // namespace fsot::studio
