#include "core/error_tile_presets.h"

#include "core/error.h"

namespace fsot {
namespace {

// The renderer's reconstruction filter (pbrt's Gaussian filter, exp(-2 r^2) in pixels, has this
// deviation) and the perceptual filter, a Gaussian of the width the authors' BNED code uses
// (exp(-r^2 / 2.1^2): deviation 2.1 / sqrt(2) = 1.48 pixels).
constexpr double kReconstructionSigma = 0.5;
constexpr double kPerceptualSigma = 1.5;

// Pixel classes' offsets are normalised so that a step of d would carry a point about all the way
// to its bins each iteration (ClassMembers::offset_factor); the presets take this fraction of it,
// small enough that the noise of the small subclasses averages out (docs/algorithm.md).
constexpr double kStepFraction = 1.0 / 16;

struct Variant {
    int tile, spp, dim;
    const char* kernel;
};

constexpr int kTiles[] = {64, 128};
constexpr int kSpps[] = {1, 4};
constexpr int kDims[] = {2, 4};
constexpr const char* kKernels[] = {"box-perceptual", "box", "gaussian", "gaussian-perceptual"};

std::string variant_name(const Variant& v) {
    std::string name = "error-tile-" + std::to_string(v.tile);
    if (v.spp != 1) name += "-" + std::to_string(v.spp) + "spp";
    if (v.dim != 2) name += "-" + std::to_string(v.dim) + "d";
    if (std::string(v.kernel) != kKernels[0]) name += std::string("-") + v.kernel;
    return name;
}

std::vector<Variant> all_variants() {
    std::vector<Variant> out;
    for (int tile : kTiles)
        for (int spp : kSpps)
            for (int dim : kDims)
                for (const char* kernel : kKernels)
                    if (!(spp == 1 && std::string(kernel) == "box"))
                        out.push_back({tile, spp, dim, kernel});
    return out;
}

ClassFunction kernel_function(const std::string& kernel) {
    if (kernel == "box") return ClassFunction::pixel_box(0);
    if (kernel == "box-perceptual") return ClassFunction::pixel_gaussian(kPerceptualSigma);
    if (kernel == "gaussian") return ClassFunction::pixel_gaussian(kReconstructionSigma);
    return ClassFunction::pixel_gaussian_perceptual(kReconstructionSigma, kPerceptualSigma);
}

Scene make_variant(const Variant& v) {
    Scene s;
    s.name = variant_name(v);
    // Bounded: renderers' integrands live on the unit cube, not on a torus (docs/algorithm.md:
    // a toroidal sample domain was why the old scene stopped at 0.24 of white noise). The tile
    // itself still wraps: pixel neighbourhoods are toroidal in the class coordinates.
    s.domain.dim = v.dim;
    s.domain.boundary = Boundary::Bounded;
    s.points.coordinate = ClassCoordinate::Pixel;
    s.points.tile = v.tile;
    s.points.spp = v.spp;
    s.points.count = static_cast<std::size_t>(v.tile) * v.tile * v.spp;
    ClassSpec pixels;
    pixels.name = "pixels";
    pixels.function = kernel_function(v.kernel);
    s.classes.push_back(pixels);
    OptimizerSettings& o = s.optimizer;
    // kept_fraction: the gradient of the mass-weighted W1 image-error bound (eq. 10-11).
    o.offset_scale = OffsetScale::KeptFraction;
    o.projections = v.tile * v.tile / 2;  // each pixel's class is drawn every other iteration
    o.iterations = 6000;
    o.rule = StepRule::Sgd;  // the step below was tuned with it (docs/algorithm.md,
                             // "Pixel-coordinate scenes")
    o.step_size = kStepFraction * v.dim;
    return s;
}

}  // namespace

std::vector<Preset> error_tile_presets() {
    return {{"error-tile-64",
             "paper Fig. 16: blue-noise error tile, 64 x 64 pixels, 1 spp, 2D (variants: docs)"},
            {"error-tile-128", "the same, 128 x 128 pixels (the paper's size)"}};
}

std::vector<std::string> error_tile_variants() {
    std::vector<std::string> out;
    for (const Variant& v : all_variants()) out.push_back(variant_name(v));
    return out;
}

bool is_error_tile_preset(const std::string& name) { return name.rfind("error-tile-", 0) == 0; }

Scene make_error_tile_preset(const std::string& name) {
    for (const Variant& v : all_variants())
        if (variant_name(v) == name) return make_variant(v);
    if (name.find("-box") != std::string::npos && name.find("spp") == std::string::npos)
        throw Error("preset '" + name +
                    "': box reconstruction at 1 sample per pixel leaves each pixel's "
                    "sample alone in its class (use -4spp, or box-perceptual)");
    throw Error(
        "unknown preset '" + name +
        "' (error tiles: error-tile-64 or -128, then optionally -4spp, -4d, and -box, -gaussian or "
        "-gaussian-perceptual)");
}

}  // namespace fsot
