#include "app/render/stipple_drawing.h"

#include <algorithm>
#include <cmath>
#include <numeric>

#include "core/error.h"

namespace fsot {

double adaptive_dot_diameter(const std::vector<double>& density, int width, int height, std::size_t points) {
    const double total = std::accumulate(density.begin(), density.end(), 0.0);
    if (!(total > 0) || points == 0) return 0.01;
    std::vector<double> sorted = density;
    const std::size_t k = std::min(sorted.size() - 1, static_cast<std::size_t>(0.99 * double(sorted.size())));
    std::nth_element(sorted.begin(), sorted.begin() + static_cast<std::ptrdiff_t>(k), sorted.end());
    const double extent = std::max(width, height);
    // points per unit domain area where the density is d: n d / (total pixel area), pixel area 1 / E^2
    const double rho = double(points) * sorted[k] * extent * extent / total;
    const double spacing = std::sqrt(2.0 / (std::sqrt(3.0) * rho));
    return 0.8 * spacing;
}

StippleDrawing make_stipple_drawing(const StippleScene& stipple, const PointSet& points, double dot_scale,
                                    double dot_mm, double page_mm) {
    StippleDrawing d;
    const double extent = std::max(stipple.width, stipple.height);
    d.extent_x = stipple.width / extent;
    d.extent_y = stipple.height / extent;
    d.paper = stipple.colours.paper;
    for (const auto& c : stipple.colours.channels) d.inks.push_back(c.colour);
    const std::size_t n = points.size();
    d.ink_of_point.assign(n, -1);
    const auto& begin = stipple.range_begin;
    for (std::size_t i = 0; i < n; ++i) {
        // channel ranges are contiguous: the last range starting at or before i
        const auto it = std::upper_bound(begin.begin(), begin.end(), i);
        d.ink_of_point[i] = static_cast<int>(it - begin.begin()) - 1;
    }
    d.dot_diameter = dot_mm > 0 ? dot_mm / page_mm
                                : dot_scale * adaptive_dot_diameter(stipple.density, stipple.width, stipple.height, n);
    return d;
}

bool is_render_path(const std::string& path) {
    auto dot = path.find_last_of('.');
    if (dot == std::string::npos) return false;
    std::string e = path.substr(dot + 1);
    for (char& c : e) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
    return e == "png" || e == "svg" || e == "pdf";
}

}  // namespace fsot
