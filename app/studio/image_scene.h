#pragma once
#include <string>

#include "core/scene.h"

namespace fsot::studio {

// Whether `path` names an image the studio reads (by its extension).
bool is_image_path(const std::string& path);

// The scene the studio opens for an image (`fsot-studio IMAGE.png`, or an image chosen in
// File > Open): stippling, one class of points whose target is the image's luminance,
// inverted (dark = dense). Reads the image first, so a bad file is an Error naming it.
// One small function on purpose: core's stippling scene generator will take its place.
Scene stippling_scene_for_image(const std::string& image_path);

}  // namespace fsot::studio
