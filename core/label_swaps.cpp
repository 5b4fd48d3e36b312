#include "core/label_swaps.h"

#include <algorithm>
#include <cmath>
#include <string>
#include <utility>
#include <vector>

#include "core/analysis/point_measures.h"
#include "core/analysis/scene_loss.h"
#include "core/analysis/subset.h"
#include "core/error.h"
#include "core/low_frequency_sums.h"
#include "core/neighbour_pairs.h"

namespace fsot {
namespace {

// A subclass that a swap can change: which points it holds, its Fourier sums on the fixed
// positions, its weight, and the nearest that two of its points may come (squared).
struct SwapTerm {
    std::vector<char> holds;  // per point index
    LowFrequencySums sums;
    double weight;
    double floor2;
};

// The smallest distance between two of the subclass's points.
double nearest_pair(const PointSet& points, const std::vector<std::size_t>& members) {
    if (members.size() < 2) return 0;
    return nearest_neighbour_distance(gather(points, members), false).min *
           nearest_neighbour_unit(members.size(), points.dim);
}

// Every subclass but those of all n points (no swap changes them), weighted as the scene's
// optimizer weighs them, the weights summing to 1.
std::vector<SwapTerm> swap_terms(const Scene& scene, const std::vector<SceneLossTerm>& loss_terms,
                                 const PointSet& points, const PositionPhasors& phasors) {
    const double n = static_cast<double>(points.size());
    const bool unit = scene.optimizer.offset_scale == OffsetScale::Unit;
    std::vector<SwapTerm> terms;
    double total = 0;
    for (const SceneLossTerm& term : loss_terms) {
        if (term.members.size() == points.size() || term.members.size() < 5) continue;
        std::vector<char> holds(points.size(), 0);
        for (std::size_t i : term.members) holds[i] = 1;
        const double weight =
            unit ? term.weight * n / static_cast<double>(term.members.size()) : term.weight;
        const double floor = nearest_pair(points, term.members);
        terms.push_back(
            {std::move(holds), LowFrequencySums(phasors, term.members), weight, floor * floor});
        total += weight;
    }
    for (SwapTerm& t : terms) t.weight /= total;
    return terms;
}

int phasor_radius(const std::vector<SceneLossTerm>& loss_terms, std::size_t n) {
    std::size_t largest = 0;
    for (const SceneLossTerm& term : loss_terms)
        if (term.members.size() < n) largest = std::max(largest, term.members.size());
    return LowFrequencySums::radius_for(largest);
}

double largest_floor(const std::vector<SwapTerm>& terms) {
    double most = 0;
    for (const SwapTerm& t : terms) most = std::max(most, t.floor2);
    return std::sqrt(most);
}

// The pass's state: the fixed positions, which point holds each, and the subclasses on them.
class LabelSwapper {
  public:
    LabelSwapper(const Scene& scene, const PointSet& points)
        : LabelSwapper(scene, scene_loss_terms(scene), points) {}

  private:
    LabelSwapper(const Scene& scene, const std::vector<SceneLossTerm>& loss_terms,
                 const PointSet& points)
        : positions_(points),
          phasors_(points, phasor_radius(loss_terms, points.size())),
          terms_(swap_terms(scene, loss_terms, points, phasors_)),
          near_(points_within(points, largest_floor(terms_))),
          holder_(points.size()) {
        for (std::size_t p = 0; p < holder_.size(); ++p) holder_[p] = p;
    }

  public:
    // Exchanges the points at positions p and q if that lowers power() by more than
    // `tolerance` and keeps every subclass's floor. Returns whether it did.
    bool try_pair(std::size_t p, std::size_t q, double tolerance) {
        const std::size_t i = holder_[p], j = holder_[q];
        double change = 0;
        bool changes = false;
        for (const SwapTerm& t : terms_) {
            if (t.holds[i] == t.holds[j]) continue;
            changes = true;
            change += t.weight * (t.holds[i] ? t.sums.move_cost(p, q) : t.sums.move_cost(q, p));
        }
        if (!changes || !(change < -tolerance) || breaks_a_floor(p, q)) return false;
        for (SwapTerm& t : terms_) {
            if (t.holds[i] == t.holds[j]) continue;
            if (t.holds[i])
                t.sums.move(p, q);
            else
                t.sums.move(q, p);
        }
        std::swap(holder_[p], holder_[q]);
        return true;
    }

    double power() const {
        double total = 0;
        for (const SwapTerm& t : terms_) total += t.weight * t.sums.power();
        return total;
    }

    // The points in index order: point holder_[p] at position p.
    PointSet points() const {
        PointSet out(positions_.size(), positions_.dim);
        for (std::size_t p = 0; p < holder_.size(); ++p)
            for (int k = 0; k < positions_.dim; ++k) out.at(holder_[p], k) = positions_.at(p, k);
        return out;
    }

  private:
    // Whether exchanging the points at p and q brings one of a subclass nearer than its floor to
    // another of it.
    bool breaks_a_floor(std::size_t p, std::size_t q) const {
        const std::size_t i = holder_[p], j = holder_[q];
        for (const SwapTerm& t : terms_) {
            if (t.holds[i] == t.holds[j]) continue;
            if (t.holds[i] ? too_near(t, q, p) : too_near(t, p, q)) return true;
        }
        return false;
    }

    // Whether a point of subclass t arriving at position `to` from `from` has another of t
    // nearer than its floor (`from` then holds a point outside t).
    bool too_near(const SwapTerm& t, std::size_t to, std::size_t from) const {
        for (std::uint32_t y : near_[to]) {
            if (y == from || !t.holds[holder_[y]]) continue;
            double d2 = 0;
            for (int k = 0; k < positions_.dim; ++k) {
                const double g = positions_.at(to, k) - positions_.at(y, k);
                d2 += g * g;
            }
            if (d2 < t.floor2) return true;
        }
        return false;
    }

    PointSet positions_;
    PositionPhasors phasors_;
    std::vector<SwapTerm> terms_;
    std::vector<std::vector<std::uint32_t>> near_;  // per position: those within the floors
    std::vector<std::size_t> holder_;               // the point at each position
};

void check_swappable(const Scene& scene, const PointSet& points,
                     const LabelSwapSettings& settings) {
    const std::string problem = label_swap_problem(scene);
    if (!problem.empty()) throw Error("label swaps: " + problem);
    if (points.size() != scene.points.count || points.dim != scene.domain.dim)
        throw Error("label swaps: the points are not the scene's");
    if (settings.neighbours < 1 || settings.sweeps < 0)
        throw Error("label swaps: neighbours must be at least 1, sweeps 0 or more");
}

}  // namespace

std::string label_swap_problem(const Scene& scene) {
    if (scene.points.coordinate != ClassCoordinate::Index)
        return "index-coordinate scenes only (pixel classes overlap everywhere)";
    if (scene.points.count > kMaxLabelSwapPoints)
        return "at most " + std::to_string(kMaxLabelSwapPoints) + " points (the scene has " +
               std::to_string(scene.points.count) + ": a sweep costs about 0.9 n m)";
    if (scene.domain.dim != 2) return "2D scenes only (the low-frequency power is a 2D measure)";
    if (scene.domain.boundary != Boundary::Bounded) return "bounded domains only";
    for (const ClassSpec& c : scene.classes)
        if (c.target.kind != TargetKind::Uniform)
            return "uniform targets only (class '" + c.name +
                   "': an image's low frequencies are its density's)";
    return "";
}

LabelSwapReport swap_labels(const Scene& scene, PointSet& points,
                            const LabelSwapSettings& settings) {
    check_swappable(scene, points, settings);
    LabelSwapReport report;
    if (points.size() < 2 || settings.sweeps == 0) return report;
    LabelSwapper swapper(scene, points);
    const auto pairs = neighbour_pairs(points, settings.neighbours);
    report.pairs = pairs.size();
    report.power_before = swapper.power();
    // Rounding must not make a swap and its reverse: a change below 1e-12 of the power is none.
    const double tolerance = 1e-12 * report.power_before;
    while (report.sweeps < settings.sweeps) {
        ++report.sweeps;
        std::size_t made = 0;
        for (const auto& [p, q] : pairs) made += swapper.try_pair(p, q, tolerance);
        report.swaps += made;
        if (made == 0) break;
    }
    report.power_after = swapper.power();
    points = swapper.points();
    return report;
}

}  // namespace fsot
