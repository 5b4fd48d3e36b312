#pragma once
#include <string>

#include "core/scene.h"
#include "core/stipple_scene.h"

namespace fsot::studio {

// Whether `path` names an image the studio reads (by its extension).
bool is_image_path(const std::string& path);

// The stippling the studio opens for an image (`fsot-studio IMAGE.png`, File > Open, an image
// dropped on the window): core's generator with `fsot stipple IMAGE`'s defaults
// (default_stipple_settings: mono, 4096 points, auto levels and gamma), so that the studio's
// scene is the command's. The image is named by its file name, relative to its folder (the
// scene's base_dir). `points` > 0 replaces the default count. Reads the image, so a bad file
// is an Error naming it.
StippleScene stipple_scene_for_image(const std::string& image_path, std::size_t points = 0);

}  // namespace fsot::studio
