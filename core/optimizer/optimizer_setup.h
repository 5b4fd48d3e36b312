#pragma once
// What both backends derive from a scene before they optimise it, computed once here: the active
// classes (positive weight, a non-empty kept set at z = 0), in scene order, with their members,
// targets, the class draw's cumulative weights, instances, kept-set sizes and target pool sizes.
// The CPU optimizer works from it directly; the CUDA backend uploads it.
#include <cstddef>
#include <cstdint>
#include <vector>

#include "core/class_members.h"
#include "core/scene.h"
#include "core/target_distribution.h"

namespace fsot {

struct ActiveClass {
    int scene_index = 0;  // index in scene.classes
    ClassMembers members;
    TargetDistribution target;
    // Kept points of a projection of this class: at most (z = 0), at least (z just below 1).
    std::size_t most_kept = 0, fewest_kept = 0;
    // Sampled targets: samples drawn per iteration, ceil(c x most_kept), shared by the
    // iteration's projections of the class; 0 for analytic targets.
    std::size_t pool_size = 0;
    // c of this class: the scene's target_oversampling, raised where c x most_kept is below
    // optimizer.min_target_samples so that its largest kept set gets that many samples.
    double oversampling = 0;
};

struct OptimizerSetup {
    std::vector<ActiveClass> classes;
    std::vector<double> class_cdf;         // cumulative kappa of the active classes
    std::vector<std::uint32_t> instances;  // per active class: T^2 pixels, or 1
};

// c of a class whose largest kept set is `most_kept` points: target_oversampling, or where
// that gives fewer than min_target_samples samples, min_target_samples / most_kept.
double class_oversampling(const OptimizerSettings& o, std::size_t most_kept);

// Validates the scene and builds its setup; images are loaded through `images` when given.
// Throws an Error when no class with a positive weight selects any point.
OptimizerSetup build_optimizer_setup(const Scene& scene, DensityImageCache* images);

}  // namespace fsot
