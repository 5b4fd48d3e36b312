#pragma once
#include <memory>

#include "core/label_swaps.h"
#include "core/optimizer.h"

namespace fsot {

// Any backend's optimizer, with the scene's label swaps (`optimizer.label_swaps`,
// core/label_swaps.h) made on its points once a step() reaches the scene's iterations. The pass
// runs on the host: the CUDA backend's points go there and back once a run (two copies of n
// points). Steps past the iterations (the studio) do not swap again until a reset.
class LabelSwappingOptimizer final : public Optimizer {
  public:
    LabelSwappingOptimizer(std::unique_ptr<Optimizer> inner, const Scene& scene);

    void set_scene(const Scene& scene) override;
    void set_points(const PointSet& points) override { inner_->set_points(points); }
    void step(int iterations) override;
    void finish() override { inner_->finish(); }
    PointSet points() const override { return inner_->points(); }
    std::uint64_t iteration() const override { return inner_->iteration(); }
    double last_displacement() const override { return inner_->last_displacement(); }
    void reset(std::uint64_t seed) override { inner_->reset(seed); }
    std::string description() const override;

    // The last pass's, all zero before one.
    const LabelSwapReport& last_swaps() const { return report_; }
    const Optimizer& backend() const { return *inner_; }

  private:
    std::unique_ptr<Optimizer> inner_;
    Scene scene_;
    LabelSwapReport report_;
};

// `inner` wrapped when the scene asks for label swaps, else `inner` itself (so a live edit that
// turns them on or off needs a new optimizer: the studio makes one).
std::unique_ptr<Optimizer> with_label_swaps(std::unique_ptr<Optimizer> inner, const Scene& scene);

// The backend's optimizer inside a LabelSwappingOptimizer, else `optimizer` itself.
const Optimizer& backend_optimizer(const Optimizer& optimizer);

}  // namespace fsot
