#pragma once
#include <cstdint>
#include <string>

#include "ui/theme.h"

namespace fsot::ui {

// The colour of class `index`. A class named after a colour ("red", "cyan", "k", ...) gets a
// tone of that colour, so that the paper's scenes look as they do in its figures; other
// classes take the next colour of a palette chosen to stay distinct on the dark canvas.
Rgb class_color(const std::string& name, int index);
std::uint32_t pack_rgba8(Rgb color, float alpha = 1.0f);  // R in the lowest byte

}  // namespace fsot::ui
