#pragma once
#include <cstdint>
#include <string>
#include <vector>

#include "image.h"
#include "target.h"
#include "tone.h"

namespace fsot {

// A piecewise-constant density from one image channel. The image keeps its aspect ratio inside
// [0,1]^2: with E = max(W, H), pixel (col, row) covers x in [col/E, (col+1)/E),
// y in [(H-row-1)/E, (H-row)/E) (row 0 at the top, y upwards), so a landscape image covers
// [0,1] x [0,H/W] and a portrait one [0,W/H] x [0,1]; the density is 0 elsewhere.
struct DensityImage {
    int width = 0, height = 0;
    std::vector<double> cdf;  // inclusive prefix sums of pixel masses, normalised to 1
    // guide[g] = first pixel whose cdf exceeds g / guide.size(): inverting the CDF starts there
    // and walks a step or two, instead of a binary search through megabytes of CDF per sample.
    std::vector<std::uint32_t> guide;
    double total = 0;  // sum of the pixel densities before normalisation (the channel's "ink")
    ToneReport tone;   // the levels and gamma that made it

    // The image's extent in the domain: W / max(W, H) by H / max(W, H).
    double extent_x() const { return double(width) / double(width > height ? width : height); }
    double extent_y() const { return double(height) / double(width > height ? width : height); }
    double mass(int col, int row) const {
        std::size_t i = std::size_t(row) * width + col;
        return cdf[i] - (i ? cdf[i - 1] : 0.0);
    }
};

// The density of image target `spec` (its path unused): levels, channel, invert, gamma
// (core/tone.h), integrated into a CDF. Throws an Error naming `name` for NaN values or zero
// total density.
DensityImage make_density_image(const Image& image, const TargetSpec& spec,
                                const std::string& name);
DensityImage make_density_image(const Image& image, ImageChannel channel, bool invert, double gamma,
                                const std::string& name);

}  // namespace fsot
