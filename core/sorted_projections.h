#pragma once
#include <cstddef>
#include <cstdint>
#include <vector>

#include "core/analysis/projected_target.h"
#include "core/point_set.h"

namespace fsot {

// One subclass's projections on a fixed set of L directions, sorted per direction, beside the
// target's bin means b_r for its m points: the label-swap pass (core/label_swaps.h) asks what
// moving one member to another position costs and then moves it. On one direction the sliced
// loss of the subclass is, up to a constant, (1/m) sum_r (q_r - b_r)^2 over its sorted
// projections q_r (core/analysis/sliced_wasserstein.h): a member moving from q_a to v shifts
// only the members between them by one rank, so the change costs their number, not m.
class SortedProjections {
  public:
    // `directions`: L unit vectors of points.dim numbers each; `members` of the n points.
    SortedProjections(const std::vector<std::size_t>& members, const PointSet& points,
                      const std::vector<double>& directions, const ProjectedTarget& target);

    std::size_t size() const { return m_; }
    bool contains(std::size_t i) const { return slot_[i] >= 0; }
    // sum over the directions of sum_r (q_r - b_r)^2
    double cost() const;
    // The change of cost() if member i's projections became v (L numbers, one per direction).
    double move_cost(std::size_t i, const double* v) const;
    // Member i's projections become v.
    void move(std::size_t i, const double* v);
    // Members i and j exchange positions: each takes the other's ranks (the cost is unchanged).
    void exchange(std::size_t i, std::size_t j);

  private:
    double move_cost_on(int l, std::uint32_t a, double v) const;
    void move_on(int l, std::uint32_t a, double v);

    std::size_t m_;
    int directions_;
    std::vector<std::int32_t> slot_;    // per point: its slot among the members, or -1
    std::vector<double> value_;         // L x m: the sorted projections q_r
    std::vector<double> bin_;           // L x m: the target's bin means b_r
    std::vector<std::uint32_t> owner_;  // L x m: the slot at rank r
    std::vector<std::uint32_t> rank_;   // L x m: the rank of slot s
};

}  // namespace fsot
