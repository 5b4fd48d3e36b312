#pragma once
// The error-tile check that the studio's Spectra panel shows (docs/studio.md "Error tiles"):
// what makes a tile good. One test integrand rendered at every pixel of the tile (the same
// integrand at every pixel, as in the paper's Fig. 16) with the tile and with white noise, and
// the tile's mean error spectrum over random integrands. Every number comes from
// core/analysis/error_tile.h: the error image, its perceived version and the spectrum are those
// `fsot analyze` measures.
#include <string>
#include <vector>

#include "core/analysis/error_tile.h"
#include "core/point_set.h"
#include "core/scene.h"

namespace fsot {

// Edge: a step of 1 to 0 across a line through the cube's centre, in the first two coordinates
// (an object's or a shadow's boundary crossing the pixel; integral 1/2). Gaussian: a smooth bump
// of deviation 0.25 at the centre. Neither is axis-aligned in a way that a grid would favour.
enum class TestIntegrand { Edge, Gaussian };
const char* to_string(TestIntegrand integrand);

// One integrand rendered with one set of samples: T x T images, row-major (pixel (i, j) at
// j * T + i), and the RMS of the perceived one.
struct RenderedError {
    std::vector<double> error;      // e(p) = (1/spp) sum_s f(x_{p,s}) - integral of f
    std::vector<double> perceived;  // w * e, the scene's pixel kernel (eq. 9-11), toroidal
    double perceived_rms = 0;
};

RenderedError render_test_integrand(const Scene& scene, const PointSet& points,
                                    TestIntegrand integrand);

struct ErrorTileCheck {
    TestIntegrand integrand = TestIntegrand::Edge;
    int integrands = 0;  // random integrands of each family behind `quality`
    RenderedError tile, white_noise;
    // The tile over random integrands (error_tile_quality, `integrands` of each family): its
    // spectrum relative to white noise's, low-frequency power and perceived RMS ratio.
    ErrorTileQuality quality;
};

// `white` is a white-noise tile of the same scene (the studio uses the optimizer's start).
// Throws an Error for a scene that is not an error tile or points that do not fit it.
ErrorTileCheck error_tile_check(const Scene& scene, const PointSet& tile, const PointSet& white,
                                TestIntegrand integrand, int integrands);

}  // namespace fsot
