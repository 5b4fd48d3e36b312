#include "core/class_members.h"

#include <algorithm>
#include <numeric>

#include "core/optimizer/kept_points.h"

namespace fsot {

std::size_t ClassMembers::kept_entries(double z) const {
    if (every_point) return every_weight > z ? every_point : 0;  // the search over equal weights
    return kept_entry_count(weight.data(), weight.size(), z);
}

std::vector<std::uint32_t> ClassMembers::listed_index() const {
    if (!every_point) return index;
    std::vector<std::uint32_t> out(every_point);
    std::iota(out.begin(), out.end(), 0u);
    return out;
}

std::vector<double> ClassMembers::listed_weight() const {
    return every_point ? std::vector<double>(every_point, every_weight) : weight;
}

double pixel_offset_factor(const std::vector<double>& weight, int tile, OffsetScale scale) {
    // Over z ~ U[0,1) a pixel's kept set holds k(z) = #{w_j > z} pixels. A point is kept with
    // probability W / T^2 per projection (W = sum w_j); for kept_fraction its scale m / n =
    // k / T^2 then has mean E[k | kept] / T^2 = int k^2 / (T^2 int k) = sum_j (2 j - 1) w_j / (W
    // T^2) (j from 1, weights decreasing).
    double W = 0, square = 0;
    for (std::size_t j = 0; j < weight.size(); ++j) {
        W += weight[j];
        square += double(2 * j + 1) * weight[j];
    }
    const double T2 = double(tile) * tile;
    const double rho = scale == OffsetScale::Unit ? W / T2 : (W / T2) * (square / W) / T2;
    return 1 / rho;
}

ClassMembers build_class_members(const Scene& scene, const ClassSpec& spec) {
    ClassMembers m;
    const ClassFunction& f = spec.function;
    std::vector<std::size_t> order;
    if (is_pixel_kernel(f.kind)) {
        m.pixel = true;
        const int T = scene.points.tile;
        const int r = std::min(f.pixel_radius(),
                               (T - 1) / 2);  // a kernel wider than the tile wraps onto itself
        m.instances = static_cast<std::uint32_t>(T) * T;
        std::vector<double> w;
        const std::vector<double> table = f.pixel_weights(r);
        const std::size_t side = 2 * static_cast<std::size_t>(r) + 1;
        for (int y = -r; y <= r; ++y)
            for (int x = -r; x <= r; ++x) {
                double v = table[(y + r) * side + (x + r)];
                if (v <= 0) continue;
                m.dx.push_back(x);
                m.dy.push_back(y);
                w.push_back(v);
            }
        order.resize(w.size());
        std::iota(order.begin(), order.end(), 0);
        std::stable_sort(order.begin(), order.end(),
                         [&](std::size_t a, std::size_t b) { return w[a] > w[b]; });
        std::vector<std::int32_t> dx, dy;
        for (std::size_t k : order) {
            dx.push_back(m.dx[k]);
            dy.push_back(m.dy[k]);
            m.weight.push_back(w[k]);
        }
        m.dx = std::move(dx);
        m.dy = std::move(dy);
        m.offset_factor = pixel_offset_factor(m.weight, T, scene.optimizer.offset_scale);
        return m;
    }
    const std::size_t n = scene.points.count;
    std::vector<double> w(n);
    for (std::size_t i = 0; i < n; ++i) {
        w[i] = f(scene.index_coordinate(i));
        if (w[i] > 0) order.push_back(i);
    }
    if (n > 0 && order.size() == n &&
        std::all_of(w.begin(), w.end(), [&](double v) { return v == w[0]; })) {
        m.every_point = n;
        m.every_weight = w[0];
        return m;
    }
    std::stable_sort(order.begin(), order.end(),
                     [&](std::size_t a, std::size_t b) { return w[a] > w[b]; });
    m.index.reserve(order.size());
    m.weight.reserve(order.size());
    for (std::size_t i : order) {
        m.index.push_back(static_cast<std::uint32_t>(i));
        m.weight.push_back(w[i]);
    }
    return m;
}

KeptSet kept_set(const ClassMembers& members, const PointLayout& layout, double z,
                 std::uint32_t pixel, std::vector<std::uint32_t>& scratch) {
    const std::size_t entries = members.kept_entries(z);
    if (!members.pixel) return {members.every_point ? nullptr : members.index.data(), entries};
    scratch.resize(entries * layout.spp);
    for (std::size_t r = 0; r < scratch.size(); ++r)
        scratch[r] = pixel_kept_point(members.dx.data(), members.dy.data(), layout.tile, layout.spp,
                                      pixel, r);
    return {scratch.data(), scratch.size()};
}

}  // namespace fsot
