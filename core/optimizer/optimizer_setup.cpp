#include "core/optimizer/optimizer_setup.h"

#include <cmath>
#include <string>

#include "core/error.h"

namespace fsot {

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
        if (!a.target.analytic())
            a.pool_size = static_cast<std::size_t>(
                std::ceil(scene.optimizer.target_oversampling * double(a.most_kept)));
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
