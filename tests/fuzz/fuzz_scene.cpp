// libFuzzer target: the scene reader (core/strict_json.cpp, core/scene_json.cpp, Scene::validate).
// Any input must give a scene or an fsot::Error; anything else (another exception, a crash, a
// sanitizer report, a hang) is a bug. A scene that loads must survive its own round trip.
#include <cstddef>
#include <cstdint>
#include <string>

#include "core/error.h"
#include "core/scene_json.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    const std::string text(reinterpret_cast<const char*>(data), size);
    fsot::Scene scene;
    try {
        scene = fsot::scene_from_text(text, "fuzz.json", "/nonexistent-fuzz-folder");
    } catch (const fsot::Error&) { return 0; }
    // what the studio does on every edit: write the scene and read it back
    fsot::Scene again = fsot::scene_from_json(fsot::scene_to_json(scene), scene.base_dir);
    if (fsot::scene_to_json(again) != fsot::scene_to_json(scene)) __builtin_trap();
    return 0;
}
