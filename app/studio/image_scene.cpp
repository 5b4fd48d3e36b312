#include "app/studio/image_scene.h"

#include <algorithm>
#include <cctype>
#include <filesystem>

#include "core/image.h"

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

Scene stippling_scene_for_image(const std::string& image_path) {
    read_image(image_path);  // a bad image is reported here, before any scene refers to it
    const fs::path path = fs::absolute(image_path);
    Scene scene;
    scene.name = path.stem().string();
    scene.domain.dim = 2;
    scene.domain.boundary = Boundary::Bounded;
    scene.points.count = 8192;  // as the stipple-camera example: a few seconds on two cores
    scene.base_dir = path.parent_path().string();
    ClassSpec ink;
    ink.name = "ink";
    ink.function = ClassFunction::box(0, 1);
    ink.target = TargetSpec::image(path.filename().string());
    ink.target.channel = ImageChannel::Luminance;
    ink.target.invert = true;
    scene.classes.push_back(ink);
    scene.optimizer.iterations = 1024;
    scene.validate();
    return scene;
}

}  // namespace fsot::studio
