#pragma once
#include <cstdint>
#include <string>
#include <vector>

#include "image.h"
#include "target.h"

namespace fsot {

// A piecewise-constant density over [0,1]^2 from one image channel: pixel (col, row) covers
// x in [col/W, (col+1)/W), y in [1 - (row+1)/H, 1 - row/H) (row 0 at the top, y upwards).
struct DensityImage {
    int width = 0, height = 0;
    std::vector<double> cdf;  // inclusive prefix sums of pixel masses, normalised to 1
    // guide[g] = first pixel whose cdf exceeds g / guide.size(): inverting the CDF starts there
    // and walks a step or two, instead of a binary search through megabytes of CDF per sample.
    std::vector<std::uint32_t> guide;

    // A sample from the density: pixel by inverting the CDF with u, position jittered (jx, jy).
    void sample(double u, double jx, double jy, double* xy) const;
    double mass(int col, int row) const {
        std::size_t i = std::size_t(row) * width + col;
        return cdf[i] - (i ? cdf[i - 1] : 0.0);
    }
};

// Channel extraction (CMYK by K = 1 - max(R,G,B), C = (1 - R - K) / (1 - K), ...), then
// invert, then gamma. Throws an Error naming `name` for NaN values or zero total density.
DensityImage make_density_image(const Image& image, ImageChannel channel, bool invert, double gamma,
                                const std::string& name);

}  // namespace fsot
