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
    for (auto& c : t.components_) c.weight /= total;
    // R_d: alpha_j = phi^-(j+1) with phi the unique positive root of x^(d+1) = x + 1
    double phi = 2;
    for (int it = 0; it < 64; ++it) phi = std::pow(1 + phi, 1.0 / (dim + 1));
    for (int j = 0; j < dim; ++j) t.kronecker_[j] = std::pow(1 / phi, j + 1);
    for (double& c : t.component_cdf_) c /= total;
    return t;
}

namespace {

// Picks the component for u in [0,1) and rescales u to [0,1) within it.
std::size_t pick(const std::vector<double>& cdf, double& u) {
    if (cdf.size() == 1) return 0;
    std::size_t k = std::min<std::size_t>(std::upper_bound(cdf.begin(), cdf.end(), u) - cdf.begin(), cdf.size() - 1);
    double lo = k ? cdf[k - 1] : 0.0, width = cdf[k] - lo;
    u = width > 0 ? std::min((u - lo) / width, std::nextafter(1.0, 0.0)) : 0.0;
    return k;
}

}  // namespace

void TargetDistribution::sample(Philox& rng, double* x) const {
    double u = rng.uniform();
    const auto& c = components_[pick(component_cdf_, u)];
    int first = 0;
    if (c.image) {
        double jx = rng.uniformf(), jy = rng.uniformf();  // 24 bits: ample inside a pixel
        c.image->sample(u, jx, jy, x);
        first = 2;
    }
    for (int j = first; j < dim_; ++j) x[j] = rng.uniform();
}

void TargetDistribution::sample_stratified(Philox& rng, std::size_t q, std::size_t N, const double* shift,
                                           double* x) const {
    double u = (double(q) + rng.uniform()) / double(N);
    const auto& c = components_[pick(component_cdf_, u)];
    double k[8];
    for (int j = 0; j < dim_; ++j) {
        double v = shift[j] + double(q % (1u << 26)) * kronecker_[j];
        k[j] = v - std::floor(v);
    }
    if (c.image) {
        c.image->sample(u, k[0], k[1], x);
        for (int j = 2; j < dim_; ++j) x[j] = k[j];
    } else {
        for (int j = 0; j < dim_; ++j) x[j] = k[j];
    }
}

}  // namespace fsot
