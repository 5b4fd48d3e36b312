#include "app/render/placement_drawing.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <string>

#include "core/error.h"
#include "core/finest_class.h"

namespace fsot {
namespace {

using Rgb = std::array<double, 3>;

// Distinct hues for classes, repeated beyond seven.
const Rgb kClassColours[] = {{0.84, 0.15, 0.16}, {1.00, 0.50, 0.05}, {0.90, 0.80, 0.10},
                             {0.17, 0.63, 0.17}, {0.09, 0.75, 0.81}, {0.12, 0.47, 0.71},
                             {0.58, 0.40, 0.74}};

// A ramp from dark blue through teal and green to yellow: c = 0 and c = 1 stay apart in
// lightness as well as hue.
Rgb ramp(double t) {
    static const Rgb stops[] = {{0.27, 0.00, 0.33},
                                {0.23, 0.32, 0.55},
                                {0.13, 0.57, 0.55},
                                {0.37, 0.79, 0.38},
                                {0.99, 0.91, 0.14}};
    constexpr int last = 4;
    const double x = std::clamp(t, 0.0, 1.0) * last;
    const int k = std::min(last - 1, int(x));
    const double f = x - k;
    Rgb out;
    for (int j = 0; j < 3; ++j) out[j] = stops[k][j] + f * (stops[k + 1][j] - stops[k][j]);
    return out;
}

}  // namespace

PlacementColour placement_colour_from_string(const std::string& name) {
    if (name == "class") return PlacementColour::Class;
    if (name == "coordinate") return PlacementColour::Coordinate;
    throw Error("'" + name + "' is not a colouring (class or coordinate)");
}

PlacementSize placement_size_from_string(const std::string& name) {
    if (name == "equal") return PlacementSize::Equal;
    if (name == "coordinate") return PlacementSize::Coordinate;
    throw Error("'" + name + "' is not a sizing (equal or coordinate)");
}

StippleDrawing make_placement_drawing(const Scene& scene, const PointSet& points,
                                      PlacementColour colour, PlacementSize size) {
    if (scene.points.coordinate != ClassCoordinate::Index)
        throw Error(
            "placement drawings need index class coordinates (an error tile is no placement)");
    if (points.dim < 2) throw Error("placement drawings need two coordinates");
    if (points.size() != scene.points.count)
        throw Error("placement drawing: " + std::to_string(points.size()) +
                    " points for a scene of " + std::to_string(scene.points.count));
    StippleDrawing d;
    d.blend = false;
    const std::size_t n = points.size();
    d.dot_diameter = 0.8 * std::sqrt(2.0 / (std::sqrt(3.0) * double(std::max<std::size_t>(n, 1))));
    d.ink_of_point.assign(n, -1);
    if (colour == PlacementColour::Class) {
        for (std::size_t t = 0; t < scene.classes.size(); ++t)
            d.inks.push_back(kClassColours[t % 7]);
        const std::vector<int> finest = finest_classes(scene);
        for (std::size_t i = 0; i < n; ++i) d.ink_of_point[i] = finest[i];
    } else {
        for (int k = 0; k < kPlacementRampSteps; ++k)
            d.inks.push_back(ramp((k + 0.5) / kPlacementRampSteps));
        for (std::size_t i = 0; i < n; ++i)
            d.ink_of_point[i] = std::min(kPlacementRampSteps - 1,
                                         int(scene.index_coordinate(i) * kPlacementRampSteps));
    }
    if (size == PlacementSize::Coordinate) {
        d.dot_scale.resize(n);
        for (std::size_t i = 0; i < n; ++i) d.dot_scale[i] = 0.4 + 0.8 * scene.index_coordinate(i);
    }
    return d;
}

}  // namespace fsot
