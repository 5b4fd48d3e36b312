#include "core/analysis/error_tile_check.h"

#include <cmath>

#include "core/analysis/integrands.h"

namespace fsot {
namespace {

// An angle of one radian: the edge runs at about 57 degrees, off the axes and the diagonals.
constexpr double kEdgeAngle = 1.0;
constexpr double kGaussianSigma = 0.25;

HeavisideIntegrand edge(int dim) {
    HeavisideIntegrand f;
    f.point.assign(dim, 0.5);
    f.normal.assign(dim, 0.0);
    if (dim == 1) {
        f.normal[0] = 1;  // a step at the middle of the line
        return f;
    }
    f.normal[0] = std::cos(kEdgeAngle);
    f.normal[1] = std::sin(kEdgeAngle);
    return f;
}

GaussianIntegrand bump(int dim) {
    GaussianIntegrand f;
    f.centre.assign(dim, 0.5);
    f.sigma = kGaussianSigma;
    return f;
}

template <class Integrand>
RenderedError render(const Scene& scene, const PointSet& points, const Integrand& f) {
    RenderedError r;
    r.error = pixel_error_image(
        scene, points, [&](const double* x) { return f(x); }, f.integral());
    r.perceived = perceived_error_image(scene, r.error);
    double square = 0;
    for (double v : r.perceived) square += v * v;
    r.perceived_rms = std::sqrt(square / double(r.perceived.size()));
    return r;
}

}  // namespace

const char* to_string(TestIntegrand integrand) {
    return integrand == TestIntegrand::Edge ? "edge" : "gaussian";
}

RenderedError render_test_integrand(const Scene& scene, const PointSet& points,
                                    TestIntegrand integrand) {
    const int dim = scene.domain.dim;
    return integrand == TestIntegrand::Edge ? render(scene, points, edge(dim))
                                            : render(scene, points, bump(dim));
}

ErrorTileCheck error_tile_check(const Scene& scene, const PointSet& tile, const PointSet& white,
                                TestIntegrand integrand, int integrands) {
    ErrorTileCheck t;
    t.integrand = integrand;
    t.integrands = integrands;
    t.tile = render_test_integrand(scene, tile, integrand);
    t.white_noise = render_test_integrand(scene, white, integrand);
    ErrorTileOptions options;
    options.integrands = integrands;
    t.quality = error_tile_quality(scene, tile, options);
    return t;
}

}  // namespace fsot
