#include "app/studio/studio_context.h"

#include <chrono>
#include <cstdio>

#include "app/backend.h"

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
      document(scene, scene_path),
      optimizer([](const Scene& s, std::string* notice) { return make_optimizer(s, notice); }),
      start_(clock_seconds()) {
    optimizer.set_budget_ms(options.budget_ms);
    optimizer.set_fixed_iterations(options.iterations_per_frame);
#if FSOT_HAVE_CUDA_GL
    // Tried with the first CUDA snapshot; the points view falls back to the host if it fails.
    optimizer.set_device_positions(true);
#endif
    ui::reset_sections(ui.spectra, document.scene());
    ui.points.tiled = options.tiled;
    if (options.spectrum_resolution > 0) ui.spectra.resolution = float(options.spectrum_resolution);
}

double StudioContext::now() const { return clock_seconds() - start_; }

void StudioContext::note(ui::Notice::Level level, const std::string& text) {
    notices.add(level, text, now());
    // The terminal gets every notice too: headless runs and CI logs have no status bar.
    std::fprintf(stderr, "fsot-studio: %s%s\n", level == ui::Notice::Level::Error ? "error: " : "",
                 text.c_str());
}

}  // namespace fsot::studio
