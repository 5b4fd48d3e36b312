#pragma once
// Pieces that the spectra panel's sections share (ui/spectra_panel.cpp, ui/error_tile_section.cpp).
#include <string>

#include "core/scene.h"
#include "ui/file_request.h"
#include "ui/layout_probe.h"
#include "ui/spectra_panel.h"
#include "ui/theme.h"

namespace fsot::ui {

// The frequency axes of a spectrum image. Step 0: ticks at whole and half multiples of the
// unit, as many as fit; labels at multiples of label_step (0: 1).
struct FrequencyAxis {
    const char* label = "k / sqrt(m)";
    double step = 0, label_step = 0;
};

// The periodogram with its frequency axes (DC at the centre) and a colour bar of the tone map
// (core/analysis/spectrum_image.h: log10 P from 0.01 to 10, white noise at 2/3 of the way up).
// Recorded as "<name>.image" and "<name>.colour_bar".
void spectrum_image(const SpectrumView& view, float side, const std::string& name,
                    LayoutProbe* probe, const FrequencyAxis& axis = {});

// The radial average of `view` (when it has one) in `colour`, against white noise's P = 1,
// beside a spectrum image of `side`; recorded as "<name>.plot".
void radial_plot(const SpectrumView& view, const Rgb& colour, const char* x_label,
                 const char* y_label, bool log_power, float side, const std::string& name,
                 LayoutProbe* probe);

// PNG (the spectrum image) and CSV (its radial average) buttons at the right of the current
// line (under it when the line is full), asking for a file named after the scene and `slug`;
// `what` names the section in the dialog's title. Recorded as "<name>.png", "<name>.csv".
void export_buttons(int section_id, const Scene& scene, const std::string& what,
                    const std::string& slug, const std::string& name, FileRequests& files,
                    LayoutProbe* probe);

}  // namespace fsot::ui
