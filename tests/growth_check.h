#pragma once
// The subclass growth's check (core/optimizer/threshold_growth.h), shared by the CPU test
// (test_sampling_presets.cpp) and its GPU mirror (test_gpu_optimizer.cpp): a reduced progressive
// run (1024 points, 256 iterations x 64 projections) ends at a lower ramp loss (eq. 4) with the
// growth than without it.
#include <functional>
#include <memory>
#include <vector>

#include "core/analysis/scene_loss.h"
#include "core/optimizer.h"
#include "core/presets.h"

namespace fsot::test {

// The ramp loss of the reduced run with and without the growth, from optimizers made by `make`.
struct GrowthLosses {
    double without = 0, with = 0;
};
inline GrowthLosses growth_losses(
    std::uint64_t seed, const std::function<std::unique_ptr<Optimizer>(const Scene&)>& make) {
    double loss[2];
    for (int grow = 0; grow < 2; ++grow) {
        Scene s = make_preset("progressive");
        if (!grow) s.optimizer.growth = 0;
        s.points.count = 1024;
        s.optimizer.iterations = 256;
        s.optimizer.projections = 64;
        s.optimizer.threads = 2;
        s.optimizer.seed = seed;
        std::unique_ptr<Optimizer> opt = make(s);
        opt->step(s.optimizer.iterations);
        opt->finish();
        const std::vector<ProjectedTarget> targets = {class_target(s, 0)};
        loss[grow] = scene_sliced_loss(s, opt->points(), targets);
    }
    return {loss[0], loss[1]};
}

// Seeds 1 to 4: on the CPU the growth ends at 0.93, 0.98, 0.98 and 0.92 of the loss without it
// (mean 0.95); each seed must be lower, and the mean ratio below 0.97.
inline constexpr int kGrowthSeeds = 4;
inline constexpr double kGrowthMeanRatio = 0.97;

}  // namespace fsot::test
