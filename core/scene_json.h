#pragma once
#include <nlohmann/json.hpp>
#include <string>

#include "scene.h"

namespace fsot {

// The scene file format (docs/scene-format.md). Unknown keys, wrong types and out-of-range values
// throw an Error naming the key path; missing keys take the defaults of scene.h.
Scene scene_from_json(const nlohmann::json& j, const std::string& base_dir = ".");
nlohmann::json scene_to_json(const Scene& scene);

// Scene files are small; a larger file is refused before it is read.
inline constexpr std::size_t kMaxSceneFileBytes = std::size_t(16) << 20;

// Parses a scene file's text: one JSON object (no duplicate keys, nothing after it). Errors
// start with `origin` (the file name).
Scene scene_from_text(const std::string& text, const std::string& origin,
                      const std::string& base_dir = ".");
Scene load_scene(const std::string& path);
void save_scene(const Scene& scene, const std::string& path);  // atomic: temp file + rename
// The scene as people read it: top-level keys in file order (fsot_scene, name, domain, points,
// classes, optimizer), nested objects indented, arrays of numbers on one line. What
// `fsot presets --show` prints and assets/scenes holds for each preset.
std::string scene_text(const Scene& scene);

}  // namespace fsot
