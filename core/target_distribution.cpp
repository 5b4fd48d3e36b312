#include "core/target_distribution.h"

#include <algorithm>
#include <cmath>

#include "core/error.h"

namespace fsot {
namespace {

std::string resolve(const std::string& base_dir, const std::string& path) {
    if (path.empty() || path[0] == '/' || base_dir.empty() || base_dir == ".") return path;
    return base_dir + "/" + path;
}

void flatten(const TargetSpec& spec, double weight, int dim, const std::string& base_dir, const std::string& where,
             std::vector<TargetDistribution::Component>& out) {
    if (weight <= 0) return;
    switch (spec.kind) {
    case TargetKind::Uniform: out.push_back({weight, nullptr}); return;
    case TargetKind::Image: {
        std::string file = resolve(base_dir, spec.path);
        std::shared_ptr<DensityImage> density;
        try {
            density = std::make_shared<DensityImage>(
                make_density_image(read_image(file), spec.channel, spec.invert, spec.gamma, file));
        } catch (const Error& e) {
            throw Error(where + ".path: " + e.what());
        }
        out.push_back({weight, std::move(density)});
        return;
    }
    case TargetKind::Mixture: {
        double total = 0;
        for (const auto& c : spec.components) total += std::max(0.0, c.weight);
        for (std::size_t k = 0; k < spec.components.size(); ++k)
            flatten(spec.components[k].target, weight * spec.components[k].weight / total, dim, base_dir,
                    where + ".components[" + std::to_string(k) + "].target", out);
        return;
    }
    }
}

}  // namespace

TargetDistribution TargetDistribution::build(const TargetSpec& spec, int dim, const std::string& base_dir,
                                             const std::string& where) {
    TargetDistribution t;
    t.dim_ = dim;
    flatten(spec, 1.0, dim, base_dir, where, t.components_);
    double total = 0;
    for (const auto& c : t.components_) {
        total += c.weight;
        t.component_cdf_.push_back(total);
        if (c.image) t.analytic_ = false;
    }
    for (auto& c : t.components_) {
        c.weight /= total;
        SamplerImage view;
        if (c.image) {
            view.width = c.image->width;
            view.height = c.image->height;
            view.cdf = c.image->cdf.data();
            view.guide = c.image->guide.data();
            view.guide_size = c.image->guide.size();
        }
        t.sampler_images_.push_back(view);
    }
    for (double& c : t.component_cdf_) c /= total;
    return t;
}

TargetSampler TargetDistribution::sampler() const {
    TargetSampler s;
    s.dim = dim_;
    s.components = static_cast<int>(components_.size());
    s.component_cdf = component_cdf_.data();
    s.images = sampler_images_.data();
    s.set_kronecker();
    return s;
}

}  // namespace fsot
