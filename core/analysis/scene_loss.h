#pragma once
#include <vector>

#include "core/analysis/sliced_wasserstein.h"
#include "core/point_set.h"
#include "core/scene.h"
#include "core/target_distribution.h"

namespace fsot {

// One term of the scene's loss (below): the subclass S_{t,z} of class t at one level of its
// class function, and its weight kappa_t / sum(kappa) x the z interval x m_z / n.
struct SceneLossTerm {
    int class_index;
    std::vector<std::size_t> members;  // ascending
    double weight;
};

// The terms of scene_sliced_loss(), empty subclasses and zero-weight classes left out.
// Index-coordinate scenes only (an Error otherwise).
std::vector<SceneLossTerm> scene_loss_terms(const Scene& scene);

// The target of class t as the sliced Wasserstein distance sees it: the exact unit cube for
// uniform targets, else `samples` draws from it (images are loaded relative to the scene's
// folder, through `cache` when given: a union of inks reads each ink's image again otherwise;
// a missing image is an Error naming the key and file).
ProjectedTarget class_target(const Scene& scene, int class_index, std::size_t samples = 1 << 16,
                             DensityImageCache* cache = nullptr);

// The multi-class loss the optimizer minimises (paper eq. 7, subclasses mass-scaled as in
// eq. 15): sum over classes of kappa_t / sum(kappa) times the integral over z in [0, 1) of
// (m_z / n) SW2^2(S_{t,z}, mu_t), with S_{t,z} = {i : w_t(c_i) > z} of size m_z.
// The integral is exact for class functions taking at most 64 distinct values on the points
// (boxes, staircases: one term per level, weighted by the gap to the next level); others use
// the midpoint rule on 64 levels of z. Index-coordinate scenes only (an Error otherwise).
double scene_sliced_loss(const Scene& scene, const PointSet& points,
                         const std::vector<ProjectedTarget>& class_targets,
                         const SlicedWassersteinOptions& options = {});

// The same loss with each subclass's target side computed once: index-coordinate subclasses
// do not depend on the points, so a loss plot or log (the studio, `fsot run --log`) measures
// each new point set at the cost of its own projections and sorts only.
class SceneLoss {
  public:
    SceneLoss(const Scene& scene, const std::vector<ProjectedTarget>& class_targets,
              const SlicedWassersteinOptions& options = {});
    double operator()(const PointSet& points) const;  // the scene's n points

  private:
    struct Term {
        std::vector<std::size_t> members;  // S_{t,z}
        double weight;                     // kappa_t / sum(kappa) x the z interval x m_z / n
        SlicedDistanceReference reference;
    };
    std::size_t n_;
    std::vector<Term> terms_;
};

}  // namespace fsot
