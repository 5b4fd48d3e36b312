#pragma once
#include <string>

#include "app/studio/studio_context.h"

namespace fsot::studio {

// Carries out the commands the panels pushed this frame, and opens the file dialog a panel
// asked for. Each runs on its own: one that fails (bad file, refused edit) reports an error
// notice and the rest still run. Returns whether it carried out or opened anything.
bool run_commands(StudioContext& context);

// What to do with a file dropped on the window: scenes open and images open as a stippling
// of them (asking first when the scene has unsaved edits), point files (.txt, .csv, .npy,
// .bin) replace the optimizer's points.
void handle_dropped_file(StudioContext& context, const std::string& path);

// A stippling scene's points start from its density (after a new scene, Reset, a new point
// count); other scenes keep the optimizer's white noise.
void start_points(StudioContext& context);

// Hands the document's scene to the optimizer worker when it changed.
void send_scene(StudioContext& context);

// What File > New starts: one uniform class (the blue-noise preset), untitled.
Scene new_scene();

}  // namespace fsot::studio
