#pragma once
// Tone of an image target: what turns pixel values into the density that is stippled.
// Order: levels on the colour values (black and white points), the channel, invert, gamma.
#include <string>
#include <vector>

#include "image.h"
#include "target.h"

namespace fsot {

// Auto levels: the 1st and 99th percentiles of the image's luminance become black and white,
// so that a few specular or shadow pixels do not hold the range open, but 98% of the pixels
// spread over the full range. Flatter images (percentiles closer than kMinLevelsRange) keep
// their values: stretching them would only stretch noise.
inline constexpr double kAutoLevelsLow = 0.01, kAutoLevelsHigh = 0.99;
inline constexpr double kMinLevelsRange = 2.0 / 255.0;

// Auto gamma: the smallest gamma in [1, kMaxAutoGamma] for which the mean density of the
// densest tenth of the pixels is at least kAutoGammaContrast times that of the sparsest
// tenth (for mono stippling, the darkest and lightest tenths). Point density follows the
// target's within the optimiser's accuracy, so the target asks a quarter more than the
// 8x at which a stippled photograph was found to read (docs/stippling.md).
inline constexpr double kAutoGammaContrast = 10.0;
inline constexpr double kMaxAutoGamma = 4.0;

// What was chosen for one image target, for the user and for --density-out.
struct ToneReport {
    double black = 0, white = 1, gamma = 1;
    bool auto_levels = false, auto_gamma = false,
         levels_skipped = false;  // skipped: image too flat
    double contrast = 0;  // mean density of the densest tenth over the sparsest (inf when 0)
    std::string describe()
        const;  // "levels 0.31 to 0.68 (auto), gamma 1.70 (auto): densest tenth 10.0x the sparsest"
};

// The density of every pixel (row 0 at the top), before normalisation, with what was chosen.
struct ToneDensity {
    int width = 0, height = 0;
    std::vector<double> values;
    ToneReport report;
};

// Levels resolved for `image` (auto: luminance percentiles).
ToneReport resolve_levels(const Image& image, const Levels& levels);
// Mean density of the densest tenth over the sparsest tenth of the values (inf when that is 0).
double tenth_contrast(const std::vector<double>& values, double gamma = 1.0);
// The auto gamma of densities `values` (before gamma): the contrast of the pixels themselves.
double choose_gamma(const std::vector<double>& values);
// The auto gamma for a stippling of `points` dots: the contrast the dots can show. Dots cannot
// follow the density below their own spacing (they spill from dark surroundings into small
// light areas), so the contrast is measured on the density averaged over a box of the mean dot
// spacing, sqrt(W H / points) pixels, between the pixels of the densest and the sparsest tenth.
// From a box radius of kBlockedGammaRadius pixels on (images of several megapixels), the density
// is first averaged over blocks of radius / 8 pixels.
inline constexpr int kBlockedGammaRadius = 16;
double choose_gamma_for_points(const std::vector<double>& values, int width, int height,
                               std::size_t points);
// The channel value of pixel (x, y) after levels (CMYK by the naive conversion).
double channel_value(const Image& image, int x, int y, ImageChannel channel,
                     const ToneReport& levels, const std::string& name);
// True when `spec`'s density is ink, drawn on white paper (c, m, y, k; inverted luminance, r, g,
// b), false when it is light, drawn on black (luminance, r, g, b; alpha is coverage).
bool density_is_ink(const TargetSpec& spec);
// The density `spec` (an image target) gives `image`, over the paper it is drawn on (an ink's
// transparent pixels are white, core/image_on_paper.h); throws an Error naming `name` for NaN
// or negative values.
ToneDensity tone_density(const Image& image, const TargetSpec& spec, const std::string& name);

}  // namespace fsot
