#pragma once
#include <string>
#include <vector>

#include "scene.h"

namespace fsot {

struct Preset {
    std::string name;
    std::string description;
};

std::vector<Preset> list_presets();
Scene make_preset(const std::string& name);  // throws an Error listing the known names
inline const char* default_preset_name() { return "two-class"; }

}  // namespace fsot
