#include "app/studio/studio_options.h"

#include <CLI/CLI.hpp>

#include "app/studio/image_scene.h"

namespace fsot::studio {
namespace {

void add_options(CLI::App& app, StudioOptions& o, std::string& size) {
    app.add_option("file", o.file,
                   "A scene (.json) to open, or an image to stipple (PNG, JPEG, EXR, PGM, ...): "
                   "one class whose density is the image's darkness");
    app.add_option("--scene", o.scene_path, "Scene file (JSON, as for fsot run)");
    app.add_option("--preset", o.preset, "Built-in scene (see the Presets menu or fsot presets)");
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
    app.add_option("--save-path", o.save_path,
                   "Where Ctrl+S saves a scene that has no file yet (default: ask)");
    app.add_option("--file-dialog", o.file_dialog,
                   "File dialogs: auto (zenity or kdialog where installed, else the studio's "
                   "own), native, builtin")
        ->check(CLI::IsMember({"auto", "native", "builtin"}));
    app.add_flag("--offscreen", o.offscreen,
                 "No window: draw into an offscreen EGL framebuffer, on the GPU where there is "
                 "one (with --frames or --bench-frames; needs no display)");
}

void check(StudioOptions& o, const std::string& size) {
    if (o.offscreen && o.frames <= 0 && o.bench_frames <= 0)
        throw CLI::ValidationError("--offscreen",
                                   "needs --frames or --bench-frames (nothing to see)");
    if (!o.file.empty()) {
        if (!o.scene_path.empty() || !o.preset.empty())
            throw CLI::ValidationError("file", "give a file, --scene or --preset, not two of them");
        if (is_image_path(o.file))
            o.image_path = o.file;
        else
            o.scene_path = o.file;
    }
    if (!size.empty()) {
        auto x = size.find('x');
        if (x == std::string::npos)
            throw CLI::ValidationError("--size", "expected WxH, e.g. 1440x900");
        try {
            o.width = std::stoi(size.substr(0, x));
            o.height = std::stoi(size.substr(x + 1));
        } catch (const std::logic_error&) {
            throw CLI::ValidationError("--size", "expected WxH, e.g. 1440x900");
        }
        if (o.width < 640 || o.height < 480)
            throw CLI::ValidationError("--size", "at least 640x480");
        o.size_given = true;
    }
}

}  // namespace

int parse_studio_options(int argc, char** argv, StudioOptions* options) {
    StudioOptions o;
    CLI::App app{
        "fsot-studio: real-time multi-class blue-noise point sets (filtered sliced optimal "
        "transport).\nOpens FILE (a scene or an image to stipple), else --scene, --preset or "
        "the two-class preset."};
    std::string size;
    add_options(app, o, size);
    try {
        app.parse(argc, argv);
        check(o, size);
    } catch (const CLI::ParseError& e) {
        return app.exit(e);  // prints the help (status 0) or the error and a hint (non-zero)
    }
    *options = o;
    return -1;
}

}  // namespace fsot::studio
