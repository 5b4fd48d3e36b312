#pragma once
#include "core/scene.h"

namespace fsot {

// A blue-noise error tile (paper section 6): pixel class coordinates, and then validate() gives
// every class a pixel kernel. The one rule by which `fsot analyze` measures a scene's error
// images, `fsot run` writes it as a tile (.h, .tile, .exr) and draws none, and the studio's
// Spectra panel shows its error images instead of the points' spectrum.
inline bool is_error_tile(const Scene& scene) {
    return scene.points.coordinate == ClassCoordinate::Pixel;
}

}  // namespace fsot
