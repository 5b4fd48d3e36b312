#pragma once
#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "core/analysis/power_spectrum.h"
#include "core/analysis/subset.h"
#include "core/scene.h"
#include "ui/commands.h"
#include "ui/layout_probe.h"
#include "ui/file_request.h"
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
};

struct SpectraPanelState {
    std::vector<SpectrumSection> sections;
    int next_id = 1;
    // "Add spectrum" form
    int add_kind = 0;  // 0 all, 1 class support, 2 subclass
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
};

// The accuracy goal of stippling (issue 12, docs/stippling.md): SW2 x sqrt(m) at most this.
inline constexpr double kStippleAccuracyGoal = 0.08;

// A section's title: "All points", "red", "red, w > 0.333".
std::string subset_title(const Scene& scene, const SubsetSpec& subset);
// A file-name friendly version: "all", "red", "red_z0.333".
std::string subset_slug(const Scene& scene, const SubsetSpec& subset);
// The default sections of a scene: the union, then each class's densest subclass.
void reset_sections(SpectraPanelState& state, const Scene& scene);
// Moves the thresholds of the sections that follow their class's densest subclass to the
// scene's current functions (call when the scene changed).
void follow_thresholds(SpectraPanelState& state, const Scene& scene);

// Export buttons ask for a file through `files`; the answer runs ExportSpectrum.
void spectra_panel(SpectraPanelState& state, const Scene& scene,
                   const std::function<SpectrumView(int)>& view_of, FileRequests& files,
                   LayoutProbe* probe);

}  // namespace fsot::ui
