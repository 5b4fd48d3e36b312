#pragma once
#include <cstdint>
#include <functional>
#include <vector>

#include "core/point_set.h"
#include "core/scene.h"

namespace fsot {

// Quality of a blue-noise error tile (paper section 6; docs/analysis.md "Error tiles"): render
// random integrands f on [0,1]^d (the Gaussians and Heavisides of integration_error.h) at every
// pixel of the tile with the pixel's samples, and look at the error image
//   e(p) = (1/spp) sum_s f(x_{p,s}) - integral of f.
// Both measures are relative to a white-noise tile (independent uniform samples), whose
// expectation is computed exactly (Var f is known in closed form), so 1 means "no better".
//   low_frequency_power: the periodogram of e over Var f / spp (white noise: 1 at every k),
//     averaged over the integrands, then over rings round(|k|) = r of 0 < |k| < cutoff * T
//     with equal weight (as the point-set low-frequency power is);
//   dc_power: the same periodogram at k = 0, T^2 mean(e)^2 / (Var f / spp): the tile's bias (a
//     blue-noise tile, like any good point set, is far below white noise's 1 here too);
//   perceived_rms: the RMS of the perceived error w * e (the scene's pixel kernel w normalised
//     to sum 1, applied toroidally: the combined reconstruction and perceptual filter of
//     eq. 9-11) over its white-noise expectation sqrt(Var f / spp * sum w^2).
struct ErrorTileOptions {
    int integrands = 1024;                // per family (256 leave a few per cent of noise)
    std::uint64_t seed = 20220;           // the integrands of integration_error()
    double low_frequency_cutoff = 0.125;  // band 0 < |k| < cutoff * T
};

struct ErrorTileFamily {
    double low_frequency_power = 0, dc_power = 0, perceived_rms = 0;
};

struct ErrorTileQuality {
    int tile = 0, spp = 1;
    ErrorTileFamily gaussian, heaviside;
    double low_frequency_power = 0;  // mean of the two families
    double dc_power = 0;             // mean of the two families
    double perceived_rms = 0;        // sqrt of the mean of the families' mean-square ratios
    // Mean normalised periodogram over both families, T x T in FFT order (entry
    // (ky mod T) * T + (kx mod T)); white noise 1 at every k != 0, DC set to 0.
    std::vector<double> spectrum;
};

// Throws an Error unless the scene has pixel coordinates and a pixel-kernel class (the first
// one gives the perceived-error filter) and the points match it.
ErrorTileQuality error_tile_quality(const Scene& scene, const PointSet& points,
                                    const ErrorTileOptions& options = {});

// The error image e of one integrand, T x T row-major (pixel (i, j) at j * T + i).
std::vector<double> pixel_error_image(const Scene& scene, const PointSet& points,
                                      const std::function<double(const double*)>& f,
                                      double integral);

// The perceived error: the image filtered toroidally by the scene's first pixel kernel,
// normalised to sum 1.
std::vector<double> perceived_error_image(const Scene& scene, const std::vector<double>& error);

// Mean of ring means of a T x T FFT-order spectrum over rings round(|k|) = r, 0 < |k| < cutoff.
double ring_mean_below(const std::vector<double>& spectrum, int size, double cutoff);

}  // namespace fsot
