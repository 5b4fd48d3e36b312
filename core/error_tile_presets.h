#pragma once
#include <string>
#include <vector>

#include "core/presets.h"
#include "core/scene.h"

namespace fsot {

// Blue-noise error tiles (paper section 6, Fig. 16/17; docs/algorithm.md "Pixel-coordinate
// scenes"): `error-tile-64` and `error-tile-128`, and their variants
//   error-tile-T[-Sspp][-Dd][-KERNEL]   T = 64 or 128, S = 1 or 4, D = 2 or 4,
//   KERNEL = box-perceptual (default), box, gaussian or gaussian-perceptual
// e.g. error-tile-128-4spp-4d-gaussian. The kernel is the class function of every pixel: the
// reconstruction filter the renderer uses (box or a Gaussian of deviation 0.5 pixel), with or
// without the perceptual filter (a Gaussian of deviation 1.5 pixels) on top (eq. 9-11).
std::vector<Preset> error_tile_presets();        // the two base names, for `fsot presets`
std::vector<std::string> error_tile_variants();  // every name make_error_tile_preset() takes
bool is_error_tile_preset(const std::string& name);
Scene make_error_tile_preset(const std::string& name);  // throws an Error for unknown names

}  // namespace fsot
