#pragma once
#include <string>

#include "app/studio/window.h"
#include "ui/layout_probe.h"

namespace fsot::studio {

// What a test driving the window needs to know besides where the widgets are.
struct TestLayoutState {
    std::string scene;              // the scene's name
    std::size_t undo_depth = 0;     // edits that Ctrl+Z can take back
    bool modified = false;          // unsaved changes
    bool running = false;           // the optimizer is playing
    bool shown_running = false;     // what this frame's picture shows (its last UI pass)
    long shown_since_frame = 0;     // the first frame that showed `shown_running` as it is now
    long mouse_press_frame = -1;    // the latest frames whose events held a mouse press and
    long mouse_release_frame = -1;  // a release (ImGui takes a click's two apart)
    double frame_start = 0;         // when this frame began (steady clock, CLOCK_MONOTONIC s)
    int selected_class = 0;         // the class the editors show
    bool popup = false;             // a menu, combo list or popup is open
    bool typing = false;            // a text field has the keyboard
    std::string modal;              // the open modal dialog's window ("" = none): only its
                                    // widgets take clicks
};

// Writes the probed widget rectangles (window coordinates, pixels) with the window's place
// on the screen, as JSON, for GUI tests that drive the window with xdotool:
//   {"frame": 12, "window": {"x": 0, "y": 0, "width": 1440, "height": 900},
//    "rects": {"curve.0.handle.1": [x0, y0, x1, y1], ...},
//    "widgets": {"classes.add_class": "widget", "menu.file": "menu", ...},
//    "duplicates": [], "state": {"scene": "two-class", "undo_depth": 0, ...}}
// Every name in "widgets" is clickable and has its rectangle in "rects".
void write_test_layout(const std::string& path, const ui::LayoutProbe& probe, const Window& window,
                       long frame, const TestLayoutState& state);

}  // namespace fsot::studio
