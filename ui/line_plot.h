#pragma once
#include <imgui.h>

#include <string>
#include <vector>

namespace fsot::ui {

struct PlotSeries {
    const std::vector<float>* x = nullptr;
    const std::vector<float>* y = nullptr;
    ImU32 color = 0;
    std::string label;
};

struct PlotAxes {
    const char* x_label = "";
    const char* y_label = "";
    bool log_x = false, log_y = false;
    bool integer_x = false;  // whole-number x (iterations): ticks at whole numbers
    // Reference: a dashed horizontal line at `reference_y` (e.g. the white-noise level),
    // named in the legend above the plot.
    bool has_reference = false;
    float reference_y = 1.0f;
    const char* reference_label = "";
    const char* reference_short = "";  // the legend's text when the long one does not fit
};

// A small 2D line plot drawn with the window's draw list: frame, grid with tick labels, the
// series, an optional reference line, and the values under the cursor in a tooltip. Axis
// ranges follow the data. Labels sit in the margins (the y axis's name and the legend above
// the frame, the x axis's name at the end of its tick row), never on the data. Nothing to
// keep between frames.
void line_plot(const char* id, const std::vector<PlotSeries>& series, const PlotAxes& axes,
               ImVec2 size);

}  // namespace fsot::ui
