#include "core/target_distribution.h"

#include <algorithm>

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
        Image img;
        try {
            img = read_image(file);
        } catch (const Error& e) {
            throw Error(where + ".path: " + e.what());
        }
        auto density = std::make_shared<DensityImage>(
            make_density_image(img, spec.channel, spec.invert, spec.gamma, file));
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
    for (auto& c : t.components_) c.weight /= total;
    for (double& c : t.component_cdf_) c /= total;
    return t;
}

void TargetDistribution::sample(Philox& rng, double* x) const {
    std::size_t k = 0;
    if (components_.size() > 1) {
        double u = rng.uniform();
        k = std::min<std::size_t>(std::upper_bound(component_cdf_.begin(), component_cdf_.end(), u) -
                                      component_cdf_.begin(), components_.size() - 1);
    }
    const auto& c = components_[k];
    int first = 0;
    if (c.image) {
        double u = rng.uniform(), jx = rng.uniform(), jy = rng.uniform();
        c.image->sample(u, jx, jy, x);
        first = 2;
    }
    for (int j = first; j < dim_; ++j) x[j] = rng.uniform();
}

}  // namespace fsot
