#pragma once
// Does a stippled picture read? The point density in the darkest tenth of an image's pixels
// over that in its lightest tenth (by the original luminance, before any levels or gamma),
// the measure the stippling goal is set on (docs/stippling.md: at least 8 for a low-contrast
// photograph).
#include <string>

#include "core/image.h"
#include "core/point_set.h"

namespace fsot {

struct ToneReading {
    double dark_density = 0, light_density = 0;  // points per pixel in each tenth
    // The darkest tenth is no darker than the lightest (a flat image, or one pixel): no reading.
    bool flat = false;
    double ratio() const;  // dark / light (inf when the light tenth is empty)
    // What `fsot stipple` prints after "reads: " (one line, no "infx" when the lightest tenth has
    // no points).
    std::string describe() const;
};

// Points are in the image target's coordinates (the image at its aspect ratio in the unit
// square, docs/scene-format.md); points outside the image count in neither tenth.
ToneReading tone_reading(const Image& image, const PointSet& points);

}  // namespace fsot
