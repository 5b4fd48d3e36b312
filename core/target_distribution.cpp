#include "core/target_distribution.h"

#include <sys/stat.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>

#include "core/error.h"

namespace fsot {
namespace {

std::string resolve(const std::string& base_dir, const std::string& path) {
    if (path.empty() || path[0] == '/' || base_dir.empty() || base_dir == ".") return path;
    return base_dir + "/" + path;
}

std::shared_ptr<const DensityImage> load_density(const std::string& file, const TargetSpec& spec) {
    return std::make_shared<DensityImage>(make_density_image(read_image(file), spec, file));
}

void flatten(const TargetSpec& spec, double weight, int dim, const std::string& base_dir,
             const std::string& where, DensityImageCache* cache,
             std::vector<TargetDistribution::Component>& out) {
    if (weight <= 0) return;
    switch (spec.kind) {
    case TargetKind::Uniform: out.push_back({weight, nullptr}); return;
    case TargetKind::Image: {
        std::string file = resolve(base_dir, spec.path);
        std::shared_ptr<const DensityImage> density;
        try {
            density = cache ? cache->get(file, spec) : load_density(file, spec);
        } catch (const Error& e) { throw Error(where + ".path: " + e.what()); }
        out.push_back({weight, std::move(density)});
        return;
    }
    case TargetKind::Mixture: {
        double total = 0;
        for (const auto& c : spec.components) total += std::max(0.0, c.weight);
        for (std::size_t k = 0; k < spec.components.size(); ++k)
            flatten(spec.components[k].target, weight * spec.components[k].weight / total, dim,
                    base_dir, where + ".components[" + std::to_string(k) + "].target", cache, out);
        return;
    }
    }
}

}  // namespace

std::shared_ptr<const DensityImage> DensityImageCache::get(const std::string& file,
                                                           const TargetSpec& spec) {
    struct stat info {};
    const long long mtime =
        ::stat(file.c_str(), &info) == 0 ? static_cast<long long>(info.st_mtime) : -1;
    char settings[160];
    std::snprintf(settings, sizeof settings, "|%lld|%s|%d|%.17g|%d|%d|%.17g|%.17g", mtime,
                  to_string(spec.channel), spec.invert ? 1 : 0, spec.gamma, spec.auto_gamma ? 1 : 0,
                  static_cast<int>(spec.levels.mode), spec.levels.black, spec.levels.white);
    const std::string key = file + settings;
    for (auto it = entries_.begin(); it != entries_.end(); ++it)
        if (it->key == key) {
            Entry hit = *it;  // move to the back: most recently used
            entries_.erase(it);
            entries_.push_back(hit);
            return hit.image;
        }
    std::shared_ptr<const DensityImage> image = load_density(file, spec);
    if (entries_.size() == kCapacity) entries_.erase(entries_.begin());
    entries_.push_back({key, image});
    return image;
}

int exact_uniform_max_dim() {
    static const int max_dim = [] {
        const char* v = std::getenv("FSOT_EXACT_UNIFORM_MAX_DIM");
        return v && *v ? std::atoi(v) : kExactUniformMaxDim;
    }();
    return max_dim;
}

TargetDistribution TargetDistribution::build(const TargetSpec& spec, int dim,
                                             const std::string& base_dir, const std::string& where,
                                             DensityImageCache* cache) {
    TargetDistribution t;
    t.dim_ = dim;
    flatten(spec, 1.0, dim, base_dir, where, cache, t.components_);
    double total = 0;
    for (const auto& c : t.components_) {
        total += c.weight;
        t.component_cdf_.push_back(total);
        if (c.image) t.uniform_ = false;
    }
    t.analytic_ = t.uniform_ && dim <= exact_uniform_max_dim();
    for (auto& c : t.components_) {
        c.weight /= total;
        t.sampler_images_.push_back(
            c.image ? sampler_image(*c.image, c.image->cdf.data(), c.image->guide.data())
                    : SamplerImage{});
    }
    for (double& c : t.component_cdf_) c /= total;
    return t;
}

SamplerImage sampler_image(const DensityImage& image, const double* cdf,
                           const std::uint32_t* guide) {
    SamplerImage view;
    view.width = image.width;
    view.height = image.height;
    view.cdf = cdf;
    view.guide = guide;
    view.guide_size = image.guide.size();
    return view;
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
