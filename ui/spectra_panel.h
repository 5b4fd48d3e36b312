#pragma once
#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "core/analysis/error_tile_check.h"
#include "core/analysis/power_spectrum.h"
#include "core/analysis/subset.h"
#include "core/scene.h"
#include "ui/commands.h"
#include "ui/file_request.h"
#include "ui/layout_probe.h"
#include "ui/texture_image.h"

namespace fsot::ui {

// One spectrum section: a subset of the points (the union, a class, any subclass).
struct SpectrumSection {
    int id = 0;
    SubsetSpec subset;
    bool open = true;      // closing removes the section
    bool expanded = true;  // written each frame: collapsed sections compute nothing
    // A class's densest subclass (the default sections): its threshold follows the class's
    // function as it is edited.
    bool follow_densest = false;
    // An error tile's section (core/error_tile_scene.h): instead of the subset's spectrum, the
    // test integrand `integrand` rendered with the tile and with white noise, and the tile's
    // error spectrum.
    bool error_tile = false;
    TestIntegrand integrand = TestIntegrand::Edge;
};

struct SpectraPanelState {
    std::vector<SpectrumSection> sections;
    int next_id = 1;
    // "Add spectrum" form
    int add_kind = 0;  // 0 all, 1 class support, 2 subclass, 3 error images (error tiles)
    int add_class = 0;
    float add_threshold = 0.0f;
    // Frequencies shown: |k| up to resolution * sqrt(m) (1 = a regular grid's frequency).
    float resolution = 1.5f;
    float refresh_seconds = 0.25f;
    bool log_power = false;  // radial plots on a log power axis
};

// What the panel shows of a section: the latest finished result (kept until the next one is
// ready), or nothing yet.
struct SpectrumView {
    const TextureImage* image = nullptr;
    const RadialAverage* radial = nullptr;
    double low_frequency_power = 0;
    std::size_t points = 0;
    std::uint64_t iteration = 0;
    double compute_ms = 0;
    double extent = 0;  // the image reaches |k| = extent * sqrt(m) from its centre
    std::string error;
    // A class with a non-uniform target: the sliced W2 distance to it (times sqrt(m)) and its
    // history over the iterations, and the density stippled, instead of a spectrum.
    bool distance = false;
    double sw2_sqrt_m = 0;
    const std::vector<float>* history_iteration = nullptr;
    const std::vector<float>* history_sw2 = nullptr;
    const TextureImage* density = nullptr;  // dark = dense, the image's aspect
    // An error tile's section: the test integrand's error images with the tile and with the
    // white noise the optimizer starts from (each pair drawn on one scale, `limit`), their
    // perceived RMS, and the tile's error spectrum over random integrands in image and radial
    // (frequency in cycles per pixel), low_frequency_power and perceived_rms_ratio relative to
    // a white-noise tile's.
    bool error_tile = false;
    int tile = 0, spp = 1;
    const TextureImage* tile_error = nullptr;
    const TextureImage* white_error = nullptr;
    const TextureImage* tile_perceived = nullptr;
    const TextureImage* white_perceived = nullptr;
    double error_limit = 0, perceived_limit = 0;
    double tile_perceived_rms = 0, white_perceived_rms = 0;
    double perceived_rms_ratio = 0;
    int integrands = 0;  // random integrands behind the spectrum, both families
};

// The accuracy goal of stippling (issue 12, docs/stippling.md): SW2 x sqrt(m) at most this.
inline constexpr double kStippleAccuracyGoal = 0.08;

// A section's title: "All points", "red", "red, w > 0.333".
std::string subset_title(const Scene& scene, const SubsetSpec& subset);
// A file-name friendly version: "all", "red", "red_z0.333".
std::string subset_slug(const Scene& scene, const SubsetSpec& subset);
// A section's title and file-name slug: its subset's, or "Error images" ("error_images").
std::string section_title_of(const Scene& scene, const SpectrumSection& section);
std::string section_slug_of(const Scene& scene, const SpectrumSection& section);
// The default sections of a scene: the union, then each class's densest subclass (one class
// with nested subclasses: up to three of them, smallest first); for an error tile, its error images
// alone (its points' spectrum is nearly flat: a tile is blue in the error images it makes, not in
// its sample positions).
void reset_sections(SpectraPanelState& state, const Scene& scene);
// Moves the thresholds of the sections that follow their class's densest subclass to the
// scene's current functions (call when the scene changed).
void follow_thresholds(SpectraPanelState& state, const Scene& scene);

// Export buttons ask for a file through `files`; the answer runs ExportSpectrum.
void spectra_panel(SpectraPanelState& state, const Scene& scene,
                   const std::function<SpectrumView(int)>& view_of, FileRequests& files,
                   LayoutProbe* probe);

}  // namespace fsot::ui
