#include "core/optimizer/optimizer_setup.h"

#include <algorithm>
#include <cmath>
#include <string>

#include "core/error.h"

namespace fsot {

double class_oversampling(const OptimizerSettings& o, std::size_t most_kept) {
    const double c = o.target_oversampling, floor = double(o.min_target_samples);
    if (most_kept == 0 || !(c * double(most_kept) < floor)) return c;
    return floor / double(most_kept);
}

OptimizerSetup build_optimizer_setup(const Scene& scene, DensityImageCache* images) {
    scene.validate();
    OptimizerSetup setup;
    double total = 0;
    for (std::size_t t = 0; t < scene.classes.size(); ++t) {
        const ClassSpec& c = scene.classes[t];
        if (c.weight <= 0) continue;  // zero-weight classes cost nothing, not even their image
        ActiveClass a;
        a.members = build_class_members(scene, c);
        if (a.members.entries() == 0) continue;
        a.scene_index = static_cast<int>(t);
        a.target = TargetDistribution::build(c.target, scene.domain.dim, scene.base_dir,
                                             "classes[" + std::to_string(t) + "].target", images);
        a.most_kept = a.members.kept_points(0.0, scene.points.spp);
        a.fewest_kept = a.members.kept_points(std::nextafter(1.0, 0.0), scene.points.spp);
        a.oversampling = class_oversampling(scene.optimizer, a.most_kept);
        if (!a.target.analytic())
            a.pool_size = std::max(static_cast<std::size_t>(std::ceil(
                                       scene.optimizer.target_oversampling * double(a.most_kept))),
                                   static_cast<std::size_t>(scene.optimizer.min_target_samples));
        total += c.weight;
        setup.class_cdf.push_back(total);
        setup.instances.push_back(a.members.instances);
        setup.classes.push_back(std::move(a));
    }
    if (setup.classes.empty())
        throw Error("classes: no class with a positive weight selects any point");
    return setup;
}

}  // namespace fsot
