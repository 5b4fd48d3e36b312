#include "ui/point_style.h"

#include <algorithm>

#include "ui/class_palette.h"

namespace fsot::ui {

std::vector<int> strongest_classes(const Scene& scene) {
    const std::size_t n = scene.points.count;
    std::vector<int> strongest(n, scene.classes.empty() ? -1 : 0);
    if (scene.points.coordinate == ClassCoordinate::Pixel) return strongest;
    std::vector<double> best(n, 0.0);
    std::fill(strongest.begin(), strongest.end(), -1);
    for (std::size_t t = 0; t < scene.classes.size(); ++t) {
        const ClassFunction& f = scene.classes[t].function;
        for (std::size_t i = 0; i < n; ++i) {
            double w = f(scene.index_coordinate(i));
            if (w > best[i]) {
                best[i] = w;
                strongest[i] = int(t);
            }
        }
    }
    return strongest;
}

bool in_subclass(const Scene& scene, std::size_t i, int class_index, double threshold) {
    if (class_index < 0 || class_index >= int(scene.classes.size())) return true;
    const ClassFunction& f = scene.classes[class_index].function;
    if (scene.points.coordinate == ClassCoordinate::Pixel) {
        // The subclass of the kernel centred on pixel (0, 0) of the toroidal tile.
        const int T = scene.points.tile;
        const std::size_t pixel = i / std::size_t(std::max(scene.points.spp, 1));
        int x = int(pixel % std::size_t(T)), y = int(pixel / std::size_t(T));
        int dx = std::min(x, T - x), dy = std::min(y, T - y);
        return f.pixel_weight(dx, dy) > threshold;
    }
    return f(scene.index_coordinate(i)) > threshold;
}

std::vector<std::uint32_t> point_colors(const Scene& scene, const std::vector<int>& strongest,
                                        const PointFilter& filter) {
    std::vector<std::uint32_t> palette;
    for (std::size_t t = 0; t < scene.classes.size(); ++t)
        palette.push_back(pack_rgba8(class_color(scene.classes[t].name, int(t))));
    const std::uint32_t neutral = pack_rgba8({0.55f, 0.56f, 0.60f});
    std::vector<std::uint32_t> colors(strongest.size());
    for (std::size_t i = 0; i < strongest.size(); ++i) {
        int t = strongest[i];
        bool visible = t < 0 || t >= int(filter.class_visible.size()) || filter.class_visible[t];
        if (visible && filter.only_subclass)
            visible = in_subclass(scene, i, filter.subclass_class, filter.subclass_threshold);
        std::uint32_t rgba = t >= 0 && t < int(palette.size()) ? palette[t] : neutral;
        colors[i] = visible ? rgba : (rgba & 0x00ffffffu);
    }
    return colors;
}

}  // namespace fsot::ui
