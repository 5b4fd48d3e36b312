#pragma once
#include <imgui.h>

#include <string>

#include "ui/theme.h"

namespace fsot::ui {

// Small helpers shared by the panels, so that labels and spacing look the same everywhere.

// A dim label in a fixed-width left column, the widget to its right filling the row.
void row_label(const char* label, float label_width);
// A "(?)" marker with a tooltip.
void help_marker(const char* text);
// A coloured square, as in a legend.
void color_swatch(Rgb color, float size);
// A button drawn with the accent colour (the primary action of a panel).
bool accent_button(const char* label, ImVec2 size = ImVec2(0, 0));
// A section title with a thin rule under it.
void section_title(const char* title);
// "1.2k", "16.4k", "1.05M": compact counts for tight rows.
std::string compact_count(double value);

}  // namespace fsot::ui
