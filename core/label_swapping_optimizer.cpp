#include "core/label_swapping_optimizer.h"

#include <utility>

namespace fsot {

LabelSwappingOptimizer::LabelSwappingOptimizer(std::unique_ptr<Optimizer> inner, const Scene& scene)
    : inner_(std::move(inner)), scene_(scene) {}

void LabelSwappingOptimizer::set_scene(const Scene& scene) {
    inner_->set_scene(scene);
    scene_ = scene;
}

void LabelSwappingOptimizer::step(int iterations) {
    const std::uint64_t end = static_cast<std::uint64_t>(scene_.optimizer.iterations);
    const bool reaches_end = inner_->iteration() < end &&
                             inner_->iteration() + static_cast<std::uint64_t>(iterations) >= end;
    inner_->step(iterations);
    if (!reaches_end || !scene_.optimizer.label_swaps) return;
    inner_->finish();
    PointSet points = inner_->points();
    report_ = swap_labels(scene_, points);
    // (the step rule's state starts again at zero: the run is over)
    inner_->set_points(points);
}

std::string LabelSwappingOptimizer::description() const {
    return inner_->description() + ", label swaps";
}

const Optimizer& backend_optimizer(const Optimizer& optimizer) {
    if (auto* swapping = dynamic_cast<const LabelSwappingOptimizer*>(&optimizer))
        return swapping->backend();
    return optimizer;
}

std::unique_ptr<Optimizer> with_label_swaps(std::unique_ptr<Optimizer> inner, const Scene& scene) {
    if (!scene.optimizer.label_swaps) return inner;
    return std::make_unique<LabelSwappingOptimizer>(std::move(inner), scene);
}

}  // namespace fsot
