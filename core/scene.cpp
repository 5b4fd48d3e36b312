#include "core/scene.h"

#include <cmath>
#include <cstdio>

#include "core/error.h"
#include "core/label_swaps.h"

namespace fsot {
namespace {

// Shortest decimal form of a limit for messages ("100", "1e+06").
std::string number(double v) {
    char buf[32];
    std::snprintf(buf, sizeof buf, "%g", v);
    return buf;
}

void validate_target(const TargetSpec& t, const std::string& where, int dim, int depth = 0) {
    switch (t.kind) {
    case TargetKind::Uniform: return;
    case TargetKind::Image:
        if (t.path.empty()) throw Error(where + ".path: an image target needs a file path");
        if (dim < 2) throw Error(where + ": image targets need a domain of dimension >= 2");
        if (!t.auto_gamma && !(t.gamma > 0 && t.gamma <= kMaxGamma))
            throw Error(where + ".gamma: must be in (0, " + number(kMaxGamma) + "]");
        if (t.levels.mode == Levels::Mode::Fixed &&
            !(t.levels.black >= 0 && t.levels.black < t.levels.white &&
              std::isfinite(t.levels.white)))
            throw Error(where +
                        ".levels: black and white points need 0 <= black < white (white may be "
                        "above 1 for a high dynamic range image)");
        return;
    case TargetKind::Mixture: {
        if (t.components.empty()) throw Error(where + ".components: a mixture needs components");
        if (t.components.size() > kMaxMixtureComponents)
            throw Error(where + ".components: " + std::to_string(t.components.size()) +
                        " components, at most " + std::to_string(kMaxMixtureComponents));
        if (depth >= kMaxMixtureDepth)
            throw Error(where + ": mixtures nested deeper than " +
                        std::to_string(kMaxMixtureDepth) + " levels");
        double total = 0;
        for (std::size_t k = 0; k < t.components.size(); ++k) {
            std::string at = where + ".components[" + std::to_string(k) + "]";
            if (!(t.components[k].weight >= 0 && t.components[k].weight <= kMaxClassWeight))
                throw Error(at + ".weight: must be in [0, " + number(kMaxClassWeight) + "]");
            total += t.components[k].weight;
            validate_target(t.components[k].target, at + ".target", dim, depth + 1);
        }
        if (!(total > 0)) throw Error(where + ".components: the weights sum to zero");
        return;
    }
    }
}

}  // namespace

void Scene::validate() const {
    if (domain.dim < 1 || domain.dim > kMaxDimension)
        throw Error("domain.dimension: must be 1 to " + std::to_string(kMaxDimension));
    if (points.coordinate == ClassCoordinate::Pixel) {
        if (points.tile < 1 || points.tile > kMaxTile)
            throw Error("points.tile: must be 1 to " + std::to_string(kMaxTile));
        if (points.spp < 1 || points.spp > kMaxSpp)
            throw Error("points.spp: must be 1 to " + std::to_string(kMaxSpp));
        std::size_t expect = std::size_t(points.tile) * points.tile * points.spp;
        if (points.count != expect)
            throw Error("points.count: pixel coordinates need count = tile * tile * spp = " +
                        std::to_string(expect));
    }
    if (points.count < 1 || points.count > std::size_t(kMaxPoints))
        throw Error("points.count: must be 1 to 2^31");
    if (classes.empty()) throw Error("classes: a scene needs at least one class");
    if (classes.size() > std::size_t(kMaxClasses))
        throw Error("classes: " + std::to_string(classes.size()) + " classes, at most " +
                    std::to_string(kMaxClasses));
    double total_weight = 0;
    for (std::size_t t = 0; t < classes.size(); ++t) {
        const ClassSpec& c = classes[t];
        std::string at = "classes[" + std::to_string(t) + "]";
        if (!(c.weight >= 0 && c.weight <= kMaxClassWeight))
            throw Error(at + ".weight: must be in [0, " + number(kMaxClassWeight) + "]");
        total_weight += c.weight;
        bool pixel = is_pixel_kernel(c.function.kind);
        if (pixel && points.coordinate != ClassCoordinate::Pixel)
            throw Error(at + ".function.type: pixel kernels need points.coordinate = pixel");
        if (!pixel && points.coordinate == ClassCoordinate::Pixel)
            throw Error(at + ".function.type: pixel coordinates need a pixel kernel function");
        c.function.validate(at + ".function");
        validate_target(c.target, at + ".target", domain.dim);
    }
    if (!(total_weight > 0)) throw Error("classes: all class weights are zero");
    const OptimizerSettings& o = optimizer;
    if (o.iterations < 0 || o.iterations > kMaxIterations)
        throw Error("optimizer.iterations: must be 0 to 2^30");
    if (o.projections < 1 || o.projections > kMaxProjections)
        throw Error("optimizer.projections: must be 1 to 2^20");
    if (!(o.step_size > 0 && o.step_size <= kMaxStepSize))
        throw Error("optimizer.step_size: must be in (0, " + number(kMaxStepSize) + "]");
    if (!(o.momentum >= 0 && o.momentum <= 0.99))
        throw Error("optimizer.momentum: must be in [0, 0.99]");
    if (!(o.anneal >= 0 && o.anneal <= 1)) throw Error("optimizer.anneal: must be in [0, 1]");
    if (!(o.growth >= 0 && o.growth <= 1)) throw Error("optimizer.growth: must be in [0, 1]");
    if (!(o.adam_beta1 >= 0 && o.adam_beta1 < 1))
        throw Error("optimizer.adam_beta1: must be in [0, 1)");
    if (!(o.adam_beta2 >= 0 && o.adam_beta2 < 1))
        throw Error("optimizer.adam_beta2: must be in [0, 1)");
    if (!(o.adam_epsilon > 0 && o.adam_epsilon <= 1))
        throw Error("optimizer.adam_epsilon: must be in (0, 1]");
    if (!(o.target_oversampling >= 1 && o.target_oversampling <= 64))
        throw Error("optimizer.target_oversampling: must be 1 to 64");
    if (o.min_target_samples < 0 || o.min_target_samples > kMaxTargetSamples)
        throw Error("optimizer.min_target_samples: must be 0 to 2^31");
    if (!(o.max_offset_correction >= 1 && o.max_offset_correction <= kMaxOffsetCorrection))
        throw Error("optimizer.max_offset_correction: must be in [1, " +
                    number(kMaxOffsetCorrection) + "]");
    if (!(o.axis_probability >= 0 && o.axis_probability <= 1))
        throw Error("optimizer.axis_probability: must be in [0, 1]");
    if (o.label_swaps) {
        const std::string problem = label_swap_problem(*this);
        if (!problem.empty()) throw Error("optimizer.label_swaps: " + problem);
    }
    if (o.seed > std::uint64_t(kMaxSeed)) throw Error("optimizer.seed: must be 0 to 2^62");
    if (o.threads < 0 || o.threads > kMaxThreads)
        throw Error("optimizer.threads: must be 0 (all) to " + std::to_string(kMaxThreads));
}

const char* to_string(Boundary b) { return b == Boundary::Bounded ? "bounded" : "toroidal"; }
const char* to_string(StepRule r) {
    return r == StepRule::Bounded ? "bounded" : r == StepRule::Sgd ? "sgd" : "adam";
}
const char* to_string(OffsetScale s) {
    return s == OffsetScale::KeptFraction ? "kept_fraction" : "unit";
}
const char* to_string(BackendChoice b) {
    return b == BackendChoice::Auto ? "auto" : b == BackendChoice::Cpu ? "cpu" : "cuda";
}
BackendChoice backend_from_string(const std::string& s) {
    if (s == "auto") return BackendChoice::Auto;
    if (s == "cpu") return BackendChoice::Cpu;
    if (s == "cuda") return BackendChoice::Cuda;
    throw Error("unknown backend '" + s + "' (known: auto, cpu, cuda)");
}

}  // namespace fsot
