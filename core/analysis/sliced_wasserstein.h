#pragma once
#include <atomic>
#include <vector>

#include "core/analysis/projected_target.h"
#include "core/point_set.h"
#include "core/scene.h"

namespace fsot {

struct SlicedWassersteinOptions {
    int directions = 256;
    // Toroidal domains: project frac(x - s) with a fixed shift s per direction, as toroidal
    // optimisation does (the target stays the unit cube).
    bool toroidal = false;
    // Set by another thread to stop early (between directions): the computation throws
    // Cancelled. The studio's analysis threads pass theirs, so quitting never waits for a
    // large target's projections.
    const std::atomic<bool>* cancel = nullptr;
};

// A fixed, stratified set of unit directions, `dim` numbers each: in 2D the angles
// (l + 1/2) pi / L over a half circle (theta and -theta give the same distance), in 3D a
// spherical Fibonacci set on a half sphere, in 1D the axis, above 3D seeded Gaussian directions.
std::vector<double> stratified_directions(int dim, int count);

// SW2^2 = mean over the directions of W2^2(theta . points, theta . target) between the points
// (each of mass 1/m) and the target, both probability measures, computed exactly from the
// target's bin means: W2^2 = (1/m) sum p_(j)^2 - (2/m) sum p_(j) b_j + E[(theta . X)^2].
// A subclass of m of n points enters the optimizer's loss with mass m/n: (m/n) SW2^2.
// Its floor is not 0: m points can at best sit at the bin means, leaving the spread of F^-1
// within each bin (1/(12 m^2) for the unit interval).
double sliced_wasserstein_squared(const PointSet& points, const ProjectedTarget& target,
                                  const SlicedWassersteinOptions& options = {});

// The target's side of SW2 for sets of m points, computed once: its bins on each direction.
// Measuring many point sets against one image target (the studio, every refresh) then costs
// only their own projections and sorts, not the target's samples' (2^16 and more) each time.
class SlicedDistanceReference {
  public:
    SlicedDistanceReference(const ProjectedTarget& target, std::size_t m,
                            const SlicedWassersteinOptions& options = {});
    std::size_t points() const { return m_; }
    // SW2^2 of `points` (exactly m of them) to the target.
    double squared(const PointSet& points) const;

  private:
    int dim_;
    std::size_t m_;
    SlicedWassersteinOptions options_;
    std::vector<double> directions_;
    std::vector<ProjectedBins> bins_;  // per direction
};

}  // namespace fsot
