#pragma once
#include <string>

namespace fsot::ui {

// GLSL text of a file of shaders/ ("points.vert", ...), built into the executable so that the
// studio runs from any folder. Throws an Error for an unknown name.
const char* shader_source(const std::string& name);

}  // namespace fsot::ui
