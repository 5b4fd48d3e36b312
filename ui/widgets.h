#pragma once
#include <imgui.h>

#include <string>
#include <vector>

#include "ui/layout_probe.h"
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
// A combo box whose entries are Selectables, recorded for tests as `name` (the box) and
// "<name>.<entry slug>" (each entry, while open). Returns true when the choice changed.
bool combo(const char* id, int* index, const std::vector<std::string>& items, LayoutProbe* probe,
           const std::string& name);
// A menu (of the main menu bar, or a submenu) recorded as `name`, open or not.
bool begin_menu(const char* label, LayoutProbe* probe, const std::string& name,
                WidgetKind kind = WidgetKind::Menu);
// Items left to right that wrap to a new line instead of running past the panel's edge:
// call next() with each item's width before drawing it.
class FlowRow {
  public:
    void next(float width);

  private:
    bool first_ = true;
};
float checkbox_width(const char* label);
float button_width(const char* label);
// "1.2k", "16.4k", "1.05M": compact counts for tight rows.
std::string compact_count(double value);

}  // namespace fsot::ui
