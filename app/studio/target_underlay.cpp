#include "app/studio/target_underlay.h"

#include <algorithm>

#include "core/error.h"
#include "core/scene_json.h"
#include "core/target_distribution.h"

namespace fsot::studio {
namespace {

// The underlay covers the unit square at the resolution of the first image component (a
// mixture of channels of one picture, the usual case, keeps every pixel). Images keep their
// aspect ratio in the domain (core/density_image.h): outside an image its density is 0, so a
// landscape image leaves the top of the square empty.
UnderlayImage density_of(const TargetDistribution& target) {
    UnderlayImage out;
    const DensityImage* first = nullptr;
    for (const auto& c : target.components())
        if (c.image) {
            first = c.image.get();
            break;
        }
    if (!first) return out;
    out.width = out.height = std::max(first->width, first->height);
    out.content_width = first->width;
    out.content_height = first->height;
    std::vector<double> density(std::size_t(out.width) * out.height, 0.0);
    for (const auto& c : target.components()) {
        if (!c.image) {
            for (double& d : density) d += c.weight;  // uniform: density 1 everywhere
            continue;
        }
        const DensityImage& im = *c.image;
        const double extent = std::max(im.width, im.height);
        const double per_area = extent * extent;  // pixel mass over its area in the domain
        for (int row = 0; row < out.height; ++row)
            for (int col = 0; col < out.width; ++col) {
                const double x = (col + 0.5) / out.width, y = 1.0 - (row + 0.5) / out.height;
                const int sc = int(x * extent), sr = im.height - 1 - int(y * extent);
                if (sc >= im.width || sr < 0) continue;
                density[std::size_t(row) * out.width + col] +=
                    c.weight * im.mass(sc, sr) * per_area;
            }
    }
    double peak = *std::max_element(density.begin(), density.end());
    out.values.resize(density.size());
    for (std::size_t i = 0; i < density.size(); ++i)
        out.values[i] =
            std::uint8_t(peak > 0 ? std::clamp(density[i] / peak, 0.0, 1.0) * 255 + 0.5 : 0);
    return out;
}

int class_for_underlay(const Scene& scene, int preferred) {
    if (preferred >= 0 && preferred < int(scene.classes.size()) &&
        !scene.classes[preferred].target.is_uniform())
        return preferred;
    for (int t = 0; t < int(scene.classes.size()); ++t)
        if (!scene.classes[t].target.is_uniform()) return t;
    return -1;
}

}  // namespace

UnderlayImage make_underlay(const Scene& scene, int class_index) {
    const int t = class_for_underlay(scene, class_index);
    if (t < 0 || scene.domain.dim < 2) return {};
    try {
        TargetDistribution target =
            TargetDistribution::build(scene.classes[t].target, scene.domain.dim, scene.base_dir,
                                      "classes[" + std::to_string(t) + "].target");
        return density_of(target);
    } catch (const std::exception& e) {
        UnderlayImage none;
        none.error = e.what();
        return none;
    }
}

void TargetUnderlay::update(const Scene& scene, int class_index) {
    if (loading_.valid() &&
        loading_.wait_for(std::chrono::seconds(0)) == std::future_status::ready) {
        UnderlayImage image = loading_.get();
        has_image_ = image.width > 0;
        if (has_image_) texture_.upload_r8(image.width, image.height, image.values, true);
        ++version_;
        error_ = image.error;
    }
    const int t = class_for_underlay(scene, class_index);
    std::string key =
        t < 0 ? "" : scene.base_dir + "|" + scene_to_json(scene)["classes"][t]["target"].dump();
    if (key == key_ || loading_.valid())
        return;  // unchanged, or a load is on its way (then retried)
    key_ = key;
    if (t < 0) {
        has_image_ = false;
        return;
    }
    loading_ = std::async(std::launch::async,
                          [scene, class_index] { return make_underlay(scene, class_index); });
}

}  // namespace fsot::studio
