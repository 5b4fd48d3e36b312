#pragma once
#include <string>

#include "app/studio/window.h"
#include "ui/layout_probe.h"

namespace fsot::studio {

// Writes the probed widget rectangles (window coordinates, pixels) with the window's place
// on the screen, as JSON, for GUI tests that drive the window with xdotool:
//   {"frame": 12, "window": {"x": 0, "y": 0, "width": 1440, "height": 900},
//    "rects": {"curve.0.handle.1": [x0, y0, x1, y1], ...}}
void write_test_layout(const std::string& path, const ui::LayoutProbe& probe,
                       const Window& window, long frame);

}  // namespace fsot::studio
