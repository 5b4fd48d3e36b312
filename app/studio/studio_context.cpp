#include "app/studio/studio_context.h"

#include <chrono>
#include <cstdio>
#include <filesystem>

#include "app/backend/backend.h"
#include "core/error.h"
#include "ui/file_paths.h"

namespace fsot::studio {
namespace {

double clock_seconds() {
    return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch())
        .count();
}

}  // namespace

StudioContext::StudioContext(const StudioOptions& opts, const Scene& scene,
                             const std::string& scene_path)
    : options(opts),
      remember(!opts.headless()),
      settings_path(remember ? default_settings_path() : ""),
      document(scene, scene_path),
      optimizer([](const Scene& s, std::string* notice) { return make_optimizer(s, notice); }),
      file_dialogs(opts.file_dialog),
      start_(clock_seconds()) {
    if (remember) {
        std::string problem;
        settings = load_settings(settings_path, &problem);
        if (!problem.empty()) note(ui::Notice::Level::Warning, problem);
        ui.layout = settings.layout;
        ui.menu.ui_scale = settings.ui_scale;
    }
    optimizer.set_budget_ms(options.budget_ms);
    optimizer.set_fixed_iterations(options.iterations_per_frame);
#if FSOT_HAVE_CUDA_GL
    // Tried with the first CUDA snapshot; the points view falls back to the host if it fails.
    optimizer.set_device_positions(true);
#endif
    for (const ui::FolderEntry& e : ui::list_folder(FSOT_ASSETS_DIR "/scenes", {".json"}))
        if (!e.is_folder)
            examples.push_back({std::filesystem::path(e.name).stem().string(),
                                std::string(FSOT_ASSETS_DIR "/scenes/") + e.name});
    ui::reset_sections(ui.spectra, document.scene());
    ui.points.tiled = options.tiled;
    // Headless runs and benchmarks run their frames; a person's run pauses at the scene's count.
    ui.run.stop_at_target = !options.headless();
    if (options.spectrum_resolution > 0) ui.spectra.resolution = float(options.spectrum_resolution);
}

double StudioContext::now() const { return clock_seconds() - start_; }

void StudioContext::save_settings() {
    if (!remember) return;
    settings.layout = ui.layout;
    try {
        studio::save_settings(settings, settings_path);
    } catch (const Error& e) { note(ui::Notice::Level::Warning, e.what()); }
}

std::string StudioContext::start_folder(ui::FileRequest::Place place) const {
    const std::string scene_folder = !document.path().empty() ? ui::folder_of(document.path())
                                     : !settings.recent.empty()
                                         ? ui::folder_of(settings.recent.front())
                                         : ".";
    switch (place) {
    case ui::FileRequest::Place::Export:
        return settings.export_folder.empty() ? "." : settings.export_folder;
    case ui::FileRequest::Place::Image:
        return settings.image_folder.empty() ? scene_folder : settings.image_folder;
    default: return scene_folder;
    }
}

void StudioContext::note(ui::Notice::Level level, const std::string& text) {
    notices.add(level, text, now());
    // The terminal gets every notice too: headless runs and CI logs have no status bar.
    std::fprintf(stderr, "fsot-studio: %s%s\n", level == ui::Notice::Level::Error ? "error: " : "",
                 text.c_str());
}

}  // namespace fsot::studio
