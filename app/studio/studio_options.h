#pragma once
#include <string>
#include <vector>

namespace fsot::studio {

// Command-line settings of fsot-studio (docs/studio.md lists them).
struct StudioOptions {
    std::string file;                // the positional FILE: a scene or an image
    std::string scene_path;          // --scene (or FILE when it is a scene)
    std::string image_path;          // FILE when it is an image: a stippling scene of it
    std::string preset;              // --preset (default: the built-in default scene)
    std::string backend;             // --backend auto|cpu|cuda, overrides the scene's
    long long points = 0;            // --points: override the scene's point count
    int width = 1440, height = 900;  // --size WxH (else the size the window had last time)
    bool size_given = false;
    double budget_ms = 16;             // --budget: optimizer time per frame
    int iterations_per_frame = 0;      // --iterations-per-frame: fixed batches instead of a budget
    bool paused = false;               // --paused: start without optimizing
    bool tiled = false;                // --tile: start with the 3x3 tiling preview
    std::vector<std::string> spectra;  // --spectrum all | class:T | subclass:T:Z (repeatable)
    double spectrum_resolution = 0;    // --spectrum-resolution (0: the panel's default)
    double max_fps = 60;               // --max-fps (0: unpaced)

    // Headless runs and tests
    int frames = 0;           // --frames N: render N frames, then exit
    std::string screenshot;   // --screenshot FILE: PNG of the last frame
    int bench_frames = 0;     // --bench-frames N: time N frames, print and exit
    std::string bench_out;    // --bench-out FILE: the timings as JSON
    std::string test_layout;  // --test-layout FILE: widget screen positions, every frame
    bool offscreen = false;   // --offscreen: no window, an EGL framebuffer (headless runs only)
    std::string save_path;    // --save-path: where Ctrl+S saves an unsaved scene ("": ask)
    std::string file_dialog = "auto";  // --file-dialog auto|native|builtin

    bool headless() const { return frames > 0 || bench_frames > 0; }
};

// Parses argv into `options`. Returns -1 when the app should run, else the status to exit
// with, after printing the help (--help: every option, 0) or what was wrong (non-zero).
int parse_studio_options(int argc, char** argv, StudioOptions* options);

}  // namespace fsot::studio
