#pragma once
#include <nlohmann/json.hpp>
#include <string>

#include "scene.h"

namespace fsot {

// The scene file format (docs/scene-format.md). Unknown keys, wrong types and out-of-range values
// throw an Error naming the key path; missing keys take the defaults of scene.h.
Scene scene_from_json(const nlohmann::json& j, const std::string& base_dir = ".");
nlohmann::json scene_to_json(const Scene& scene);

Scene load_scene(const std::string& path);
void save_scene(const Scene& scene, const std::string& path);  // atomic: temp file + rename

}  // namespace fsot
