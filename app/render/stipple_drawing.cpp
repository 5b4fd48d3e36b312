#include "app/render/stipple_drawing.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numeric>

#include "core/atomic_file.h"
#include "core/error.h"

namespace fsot {

double adaptive_dot_diameter(const std::vector<double>& density, int width, int height,
                             std::size_t points) {
    const double total = std::accumulate(density.begin(), density.end(), 0.0);
    if (!(total > 0) || points == 0) return 0.01;
    std::vector<double> sorted = density;
    // the 99th percentile; where fewer than 1% of the pixels have ink, the lightest inked pixel
    // (the percentile would be paper, 0, and the dots infinite)
    const std::size_t inked = static_cast<std::size_t>(
        std::count_if(density.begin(), density.end(), [](double v) { return v > 0; }));
    const std::size_t k = std::max(
        std::min(sorted.size() - 1, static_cast<std::size_t>(0.99 * double(sorted.size()))),
        sorted.size() - inked);
    std::nth_element(sorted.begin(), sorted.begin() + static_cast<std::ptrdiff_t>(k), sorted.end());
    const double extent = std::max(width, height);
    // points per unit domain area where the density is d: n d / (total pixel area), pixel area 1 /
    // E^2
    const double rho = double(points) * sorted[k] * extent * extent / total;
    const double spacing = std::sqrt(2.0 / (std::sqrt(3.0) * rho));
    return 0.8 * spacing;
}

StippleDrawing make_stipple_drawing(const StippleScene& stipple, const PointSet& points,
                                    double dot_scale, double dot_mm, double page_mm) {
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
                                : dot_scale * adaptive_dot_diameter(stipple.density, stipple.width,
                                                                    stipple.height, n);
    return d;
}

void write_stipple_svg(const std::string& path, const StippleDrawing& d, const PointSet& points,
                       double page_mm) {
    if (points.dim < 2) throw Error("'" + path + "': stipples need two coordinates");
    const double scale = page_mm;  // user units are millimetres: the unit square's side is page_mm
    const double w = d.extent_x * scale, h = d.extent_y * scale;
    const bool white = d.paper == Paper::White;
    write_file_atomically(path, [&](std::ostream& out) {
        char buf[160];
        std::snprintf(buf, sizeof buf,
                      "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"%.3fmm\" "
                      "height=\"%.3fmm\" viewBox=\"0 0 %.3f %.3f\">\n",
                      w, h, w, h);
        out << "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n" << buf;
        out << "<rect width=\"100%\" height=\"100%\" fill=\"" << (white ? "#ffffff" : "#000000")
            << "\"/>\n";
        // one group per ink; groups blend as inks (multiply) or lights (screen), as the PNG and PDF
        const char* blend = d.inks.size() == 1 || !d.blend ? "normal"
                            : white                        ? "multiply"
                                                           : "screen";
        for (std::size_t ink = 0; ink < d.inks.size(); ++ink) {
            const auto& c = d.inks[ink];
            std::snprintf(buf, sizeof buf,
                          "<g fill=\"#%02x%02x%02x\" style=\"mix-blend-mode:%s\">\n",
                          int(std::lround(c[0] * 255)), int(std::lround(c[1] * 255)),
                          int(std::lround(c[2] * 255)), blend);
            out << buf;
            for (std::size_t i = 0; i < points.size(); ++i) {
                if (d.ink_of_point[i] != int(ink)) continue;
                std::snprintf(buf, sizeof buf, "<circle cx=\"%.3f\" cy=\"%.3f\" r=\"%.3f\"/>\n",
                              points.at(i, 0) * scale, h - points.at(i, 1) * scale,
                              0.5 * d.diameter_of(i) * scale);
                out << buf;
            }
            out << "</g>\n";
        }
        out << "</svg>\n";
    });
}

bool is_render_path(const std::string& path) {
    auto dot = path.find_last_of('.');
    if (dot == std::string::npos) return false;
    std::string e = path.substr(dot + 1);
    for (char& c : e) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
    return e == "png" || e == "svg" || e == "pdf";
}

}  // namespace fsot
