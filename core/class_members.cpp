#include "core/class_members.h"

#include <algorithm>
#include <numeric>

#include "core/kept_points.h"

namespace fsot {

std::size_t ClassMembers::kept_entries(double z) const { return kept_entry_count(weight.data(), weight.size(), z); }

ClassMembers build_class_members(const Scene& scene, const ClassSpec& spec) {
    ClassMembers m;
    const ClassFunction& f = spec.function;
    std::vector<std::size_t> order;
    if (is_pixel_kernel(f.kind)) {
        m.pixel = true;
        const int T = scene.points.tile;
        const int r = std::min(f.pixel_radius(), (T - 1) / 2);  // a kernel wider than the tile wraps onto itself
        m.instances = static_cast<std::uint32_t>(T) * T;
        std::vector<double> w;
        for (int y = -r; y <= r; ++y)
            for (int x = -r; x <= r; ++x) {
                double v = f.pixel_weight(x, y);
                if (v <= 0) continue;
                m.dx.push_back(x);
                m.dy.push_back(y);
                w.push_back(v);
            }
        order.resize(w.size());
        std::iota(order.begin(), order.end(), 0);
        std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return w[a] > w[b]; });
        std::vector<std::int32_t> dx, dy;
        for (std::size_t k : order) {
            dx.push_back(m.dx[k]);
            dy.push_back(m.dy[k]);
            m.weight.push_back(w[k]);
        }
        m.dx = std::move(dx);
        m.dy = std::move(dy);
        return m;
    }
    const std::size_t n = scene.points.count;
    std::vector<double> w(n);
    for (std::size_t i = 0; i < n; ++i) {
        w[i] = f(scene.index_coordinate(i));
        if (w[i] > 0) order.push_back(i);
    }
    std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return w[a] > w[b]; });
    m.index.reserve(order.size());
    m.weight.reserve(order.size());
    for (std::size_t i : order) {
        m.index.push_back(static_cast<std::uint32_t>(i));
        m.weight.push_back(w[i]);
    }
    return m;
}

KeptSet kept_set(const ClassMembers& members, const PointLayout& layout, double z, std::uint32_t pixel,
                 std::vector<std::uint32_t>& scratch) {
    const std::size_t entries = members.kept_entries(z);
    if (!members.pixel) return {members.index.data(), entries};
    scratch.resize(entries * layout.spp);
    for (std::size_t r = 0; r < scratch.size(); ++r)
        scratch[r] = pixel_kept_point(members.dx.data(), members.dy.data(), layout.tile, layout.spp, pixel, r);
    return {scratch.data(), scratch.size()};
}

}  // namespace fsot
