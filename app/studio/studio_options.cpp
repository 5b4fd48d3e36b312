#include "app/studio/studio_options.h"

#include <CLI/CLI.hpp>

namespace fsot::studio {

StudioOptions parse_studio_options(int argc, char** argv) {
    StudioOptions o;
    CLI::App app{
        "fsot-studio: real-time multi-class blue-noise point sets (filtered sliced optimal "
        "transport)"};
    std::string size;
    app.add_option("--scene", o.scene_path, "Scene file (JSON, as for fsot run)");
    app.add_option("--preset", o.preset, "Built-in scene (see Presets menu or fsot presets)");
    app.add_option("--backend", o.backend,
                   "Optimizer backend: auto, cpu or cuda (overrides the scene)");
    app.add_option("--points", o.points, "Override the scene's point count");
    app.add_option("--size", size, "Window size, WxH (default 1440x900)");
    app.add_option("--budget", o.budget_ms, "Optimizer time per frame in ms (default 16)");
    app.add_option("--iterations-per-frame", o.iterations_per_frame,
                   "Fixed iterations per frame instead of a time budget");
    app.add_flag("--paused", o.paused, "Start paused");
    app.add_flag("--tile", o.tiled, "Start with the 3x3 tiling preview");
    app.add_option(
        "--spectrum", o.spectra,
        "Spectrum panel: all, class:T or subclass:T:Z (repeatable; replaces the defaults)");
    app.add_option("--spectrum-resolution", o.spectrum_resolution,
                   "Spectrum frequencies up to this many times sqrt(m)");
    app.add_option("--max-fps", o.max_fps, "Frame rate cap (0 = none; default 60)");
    app.add_option("--frames", o.frames, "Render this many frames, then exit (headless runs)");
    app.add_option("--screenshot", o.screenshot, "Save the last frame as PNG (with --frames)");
    app.add_option("--bench-frames", o.bench_frames,
                   "Time this many frames while optimizing, print the result, exit");
    app.add_option("--bench-out", o.bench_out, "Write the benchmark result as JSON");
    app.add_option("--test-layout", o.test_layout,
                   "Write widget screen positions (JSON) every frame, for GUI tests");
    app.add_option("--save-path", o.save_path, "Where Save writes a scene that has no file yet");
    app.add_flag("--offscreen", o.offscreen,
                 "No window: draw into an offscreen EGL framebuffer, on the GPU where there is "
                 "one (with --frames or --bench-frames; needs no display)");
    app.parse(argc, argv);
    if (o.offscreen && o.frames <= 0 && o.bench_frames <= 0)
        throw CLI::ValidationError("--offscreen", "needs --frames or --bench-frames (nothing to see)");
    if (!size.empty()) {
        auto x = size.find('x');
        if (x == std::string::npos)
            throw CLI::ValidationError("--size", "expected WxH, e.g. 1440x900");
        o.width = std::stoi(size.substr(0, x));
        o.height = std::stoi(size.substr(x + 1));
        if (o.width < 640 || o.height < 480)
            throw CLI::ValidationError("--size", "at least 640x480");
    }
    return o;
}

}  // namespace fsot::studio
