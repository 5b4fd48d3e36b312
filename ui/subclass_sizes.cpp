#include "ui/subclass_sizes.h"

#include <algorithm>

namespace fsot::ui {

std::vector<SubclassSize> subclass_sizes(const Scene& scene, const ClassFunction& f,
                                         int max_levels) {
    std::vector<SubclassSize> out;
    if (is_pixel_kernel(f.kind) || scene.points.coordinate != ClassCoordinate::Index) return out;
    const std::size_t n = scene.points.count;
    std::vector<double> w(n);
    for (std::size_t i = 0; i < n; ++i) w[i] = f(scene.index_coordinate(i));
    std::sort(w.begin(), w.end());
    std::vector<double> levels;  // distinct positive values
    for (double v : w)
        if (v > 0 && (levels.empty() || v != levels.back())) levels.push_back(v);
    auto count_above = [&](double z) {
        return std::size_t(w.end() - std::upper_bound(w.begin(), w.end(), z));
    };
    if (int(levels.size()) <= max_levels) {
        // One subclass per distinct value v: thresholds just below v, reported at the value
        // below it (the largest z that still keeps it).
        double below = 0;
        for (double v : levels) {
            out.push_back({below, count_above(below)});
            below = v;
        }
    } else {
        for (int k = 0; k < max_levels; ++k) {
            double z = double(k) / max_levels;
            out.push_back({z, count_above(z)});
        }
    }
    return out;
}

}  // namespace fsot::ui
