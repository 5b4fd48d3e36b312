#include "core/label_swaps.h"

#include <memory>
#include <utility>
#include <vector>

#include "core/analysis/scene_loss.h"
#include "core/analysis/sliced_wasserstein.h"
#include "core/error.h"
#include "core/neighbour_pairs.h"
#include "core/sorted_projections.h"

namespace fsot {
namespace {

// A subclass that a swap can change, and its factor in the loss: the scene's term weight over
// L directions and (1/m) of its W2^2 (core/sorted_projections.h).
struct SwapTerm {
    SortedProjections projections;
    double factor;
};

// Every subclass but those of all n points (no swap changes them), weighted as the scene's
// optimizer weighs them.
std::vector<SwapTerm> swap_terms(const Scene& scene, const PointSet& points,
                                 const std::vector<double>& directions) {
    const int L = static_cast<int>(directions.size() / points.dim);
    const double n = static_cast<double>(points.size());
    const bool unit = scene.optimizer.offset_scale == OffsetScale::Unit;
    std::vector<ProjectedTarget> targets;
    for (std::size_t t = 0; t < scene.classes.size(); ++t)
        targets.push_back(class_target(scene, static_cast<int>(t)));
    std::vector<SwapTerm> terms;
    for (const SceneLossTerm& term : scene_loss_terms(scene)) {
        const double m = static_cast<double>(term.members.size());
        if (term.members.size() == points.size()) continue;
        const double weight = unit ? term.weight * n / m : term.weight;
        terms.push_back(
            {SortedProjections(term.members, points, directions, targets[term.class_index]),
             weight / (L * m)});
    }
    return terms;
}

// The pass's state: the fixed positions, which point holds each, and the terms on them.
class LabelSwapper {
  public:
    LabelSwapper(const Scene& scene, const PointSet& points, const LabelSwapSettings& settings)
        : positions_(points),
          directions_(stratified_directions(points.dim, settings.directions)),
          terms_(swap_terms(scene, points, directions_)),
          holder_(points.size()),
          at_p_(settings.directions),
          at_q_(settings.directions) {
        for (std::size_t p = 0; p < holder_.size(); ++p) holder_[p] = p;
    }

    // Tries the pair of positions (p, q): the loss change of exchanging their points, made when
    // it is below -tolerance. Returns the change made (0 if none).
    double try_pair(std::size_t p, std::size_t q, double tolerance) {
        const std::size_t i = holder_[p], j = holder_[q];
        bool projected = false;
        double change = 0;
        for (SwapTerm& term : terms_) {
            const bool has_i = term.projections.contains(i), has_j = term.projections.contains(j);
            if (has_i == has_j) continue;
            if (!projected) project_pair(p, q);
            projected = true;
            change += term.factor * (has_i ? term.projections.move_cost(i, at_q_.data())
                                           : term.projections.move_cost(j, at_p_.data()));
        }
        if (!projected || !(change < -tolerance)) return 0;
        for (SwapTerm& term : terms_) {
            const bool has_i = term.projections.contains(i), has_j = term.projections.contains(j);
            if (has_i && has_j)
                term.projections.exchange(i, j);
            else if (has_i)
                term.projections.move(i, at_q_.data());
            else if (has_j)
                term.projections.move(j, at_p_.data());
        }
        std::swap(holder_[p], holder_[q]);
        return change;
    }

    // The scale of the loss the pass sees (its terms' sum), for a tolerance.
    double loss() const {
        double sum = 0;
        for (const SwapTerm& term : terms_) sum += term.factor * term.projections.cost();
        return sum;
    }

    // The points in index order: point holder_[p] at position p.
    PointSet points() const {
        PointSet out(positions_.size(), positions_.dim);
        for (std::size_t p = 0; p < holder_.size(); ++p)
            for (int k = 0; k < positions_.dim; ++k) out.at(holder_[p], k) = positions_.at(p, k);
        return out;
    }

  private:
    void project_pair(std::size_t p, std::size_t q) {
        const int d = positions_.dim;
        for (std::size_t l = 0; l < at_p_.size(); ++l) {
            const double* theta = directions_.data() + l * d;
            double a = 0, b = 0;
            for (int k = 0; k < d; ++k) {
                a += theta[k] * positions_.at(p, k);
                b += theta[k] * positions_.at(q, k);
            }
            at_p_[l] = a;
            at_q_[l] = b;
        }
    }

    PointSet positions_;
    std::vector<double> directions_;
    std::vector<SwapTerm> terms_;
    std::vector<std::size_t> holder_;  // the point at each position
    std::vector<double> at_p_, at_q_;  // the pair's positions projected on the directions
};

void check_swappable(const Scene& scene, const PointSet& points,
                     const LabelSwapSettings& settings) {
    if (scene.points.coordinate != ClassCoordinate::Index)
        throw Error("label swaps: index-coordinate scenes only (pixel classes overlap everywhere)");
    if (scene.domain.boundary != Boundary::Bounded)
        throw Error("label swaps: bounded domains only");
    if (points.size() != scene.points.count || points.dim != scene.domain.dim)
        throw Error("label swaps: the points are not the scene's");
    if (settings.directions < 1 || settings.neighbours < 1 || settings.sweeps < 0)
        throw Error("label swaps: directions and neighbours must be at least 1, sweeps 0 or more");
}

}  // namespace

LabelSwapReport swap_labels(const Scene& scene, PointSet& points,
                            const LabelSwapSettings& settings) {
    check_swappable(scene, points, settings);
    LabelSwapReport report;
    if (points.size() < 2 || settings.sweeps == 0) return report;
    LabelSwapper swapper(scene, points, settings);
    const auto pairs = neighbour_pairs(points, settings.neighbours);
    report.pairs = pairs.size();
    // Rounding must not accept a swap and its reverse: a change below 1e-12 of the loss is none.
    const double tolerance = 1e-12 * swapper.loss();
    while (report.sweeps < settings.sweeps) {
        ++report.sweeps;
        std::size_t accepted = 0;
        for (const auto& [p, q] : pairs) {
            const double change = swapper.try_pair(p, q, tolerance);
            if (change == 0) continue;
            ++accepted;
            report.loss_change += change;
        }
        report.swaps += accepted;
        if (accepted == 0) break;
    }
    points = swapper.points();
    return report;
}

}  // namespace fsot
