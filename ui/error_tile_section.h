#pragma once
// An error tile's section of the spectra panel (core/error_tile_scene.h): what makes a tile good.
// A test integrand rendered at every pixel with the tile and with white noise (the error and the
// perceived error, each pair on one colour scale), their perceived RMS, and the tile's error
// spectrum over random integrands with its radial average (white noise: P = 1).
#include <string>

#include "core/scene.h"
#include "ui/file_request.h"
#include "ui/layout_probe.h"
#include "ui/spectra_panel.h"

namespace fsot::ui {

// `name`: the section's probe name; its control is "<name>.integrand" (a combo), its pictures
// "<name>.error_tile", "<name>.error_white", "<name>.perceived_tile", "<name>.perceived_white".
void error_tile_body(SpectrumSection& section, const Scene& scene, const SpectrumView& view,
                     const std::string& name, bool log_power, FileRequests& files,
                     LayoutProbe* probe);

}  // namespace fsot::ui
