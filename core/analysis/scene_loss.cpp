#include "core/analysis/scene_loss.h"

#include <algorithm>
#include <functional>
#include <set>

#include "core/analysis/subset.h"
#include "core/error.h"

namespace fsot {
namespace {

constexpr std::size_t kMaxLevels = 64;

struct Level {
    double z;       // representative threshold
    double weight;  // length of the z interval it stands for
};

// The z intervals over which the subclass {w > z} stays the same: between consecutive distinct
// values of w on the points (descending v_1 > v_2 > ... > v_L > v_{L+1} = 0, the subclass for
// z in [v_{l+1}, v_l) is {w >= v_l}).
std::vector<Level> subclass_levels(const Scene& scene, const ClassFunction& w) {
    std::set<double, std::greater<double>> values;
    for (std::size_t i = 0; i < scene.points.count && values.size() <= kMaxLevels; ++i) {
        const double v = w(scene.index_coordinate(i));
        if (v > 0) values.insert(v);
    }
    std::vector<Level> levels;
    if (values.size() > kMaxLevels) {
        for (std::size_t q = 0; q < kMaxLevels; ++q)
            levels.push_back({(q + 0.5) / kMaxLevels, 1.0 / kMaxLevels});
        return levels;
    }
    std::vector<double> v(values.begin(), values.end());
    v.push_back(0.0);
    for (std::size_t l = 0; l + 1 < v.size(); ++l) levels.push_back({v[l + 1], v[l] - v[l + 1]});
    return levels;
}

}  // namespace

ProjectedTarget class_target(const Scene& scene, int class_index, std::size_t samples,
                             DensityImageCache* cache) {
    const std::string where = "classes[" + std::to_string(class_index) + "].target";
    const TargetDistribution target = TargetDistribution::build(
        scene.classes.at(class_index).target, scene.domain.dim, scene.base_dir, where, cache);
    return ProjectedTarget::from_distribution(target, samples, scene.optimizer.seed + class_index);
}

std::vector<SceneLossTerm> scene_loss_terms(const Scene& scene) {
    if (scene.points.coordinate != ClassCoordinate::Index)
        throw Error("scene loss: only index-coordinate scenes are supported");
    double total_weight = 0;
    for (const ClassSpec& c : scene.classes) total_weight += c.weight;
    const double n = static_cast<double>(scene.points.count);
    std::vector<SceneLossTerm> terms;
    for (std::size_t t = 0; t < scene.classes.size(); ++t) {
        if (scene.classes[t].weight == 0) continue;
        for (const Level& level : subclass_levels(scene, scene.classes[t].function)) {
            const auto spec = SubsetSpec::subclass(scene, static_cast<int>(t), level.z);
            std::vector<std::size_t> members = select_subset(scene, spec);
            if (members.empty()) continue;
            const double weight = scene.classes[t].weight / total_weight * level.weight *
                                  (static_cast<double>(members.size()) / n);
            terms.push_back({static_cast<int>(t), std::move(members), weight});
        }
    }
    return terms;
}

SceneLoss::SceneLoss(const Scene& scene, const std::vector<ProjectedTarget>& class_targets,
                     const SlicedWassersteinOptions& options)
    : n_(scene.points.count) {
    std::vector<SceneLossTerm> terms = scene_loss_terms(scene);
    if (class_targets.size() != scene.classes.size())
        throw Error("scene loss: one target per class is needed");
    for (SceneLossTerm& term : terms) {
        SlicedDistanceReference reference(class_targets[term.class_index], term.members.size(),
                                          options);
        terms_.push_back({std::move(term.members), term.weight, std::move(reference)});
    }
}

double SceneLoss::operator()(const PointSet& points) const {
    if (points.size() != n_)
        throw Error("scene loss: " + std::to_string(points.size()) + " points, the scene has " +
                    std::to_string(n_));
    double loss = 0;
    for (const Term& term : terms_)
        loss += term.weight * term.reference.squared(gather(points, term.members));
    return loss;
}

double scene_sliced_loss(const Scene& scene, const PointSet& points,
                         const std::vector<ProjectedTarget>& class_targets,
                         const SlicedWassersteinOptions& options) {
    if (points.size() != scene.points.count)
        throw Error("scene loss: " + std::to_string(points.size()) + " points, the scene has " +
                    std::to_string(scene.points.count));
    return SceneLoss(scene, class_targets, options)(points);
}

}  // namespace fsot
