#pragma once
#include <imgui.h>

namespace fsot::ui {

struct Rgb {
    float r = 0, g = 0, b = 0;
};

// Named colours of the studio's dark theme, shared by ImGui widgets and GL drawing.
enum class ThemeColor {
    Canvas,     // points view outside the domain
    Domain,     // the unit square
    Underlay,   // tint of the target density
    Accent,     // active controls, the running indicator
    TextDim,    // secondary labels
    Grid,       // plot grid lines
    Reference,  // reference lines in plots (white-noise level)
    Error,
    Warning,
    Success,
};

Rgb theme_color(ThemeColor color);
ImU32 theme_u32(ThemeColor color, float alpha = 1.0f);
ImVec4 theme_vec4(ThemeColor color, float alpha = 1.0f);

// Sets ImGui's style (spacing, rounding, the dark palette) and loads the UI font: DejaVu Sans
// when the system has it (fonts-dejavu-core), else ImGui's built-in font; sizes and the font
// times `scale` (the monitor's content scale times the user's UI scale). Call outside a frame;
// the font texture must be made again after it.
void apply_theme(float scale = 1.0f);

}  // namespace fsot::ui
