#include "core/finest_class.h"

#include "core/error.h"

namespace fsot {

std::vector<int> finest_classes(const Scene& scene) {
    if (scene.points.coordinate == ClassCoordinate::Pixel)
        throw Error("finest classes: pixel-coordinate scenes have one class per pixel");
    const std::size_t n = scene.points.count, T = scene.classes.size();
    std::vector<std::vector<double>> w(T, std::vector<double>(n));
    std::vector<double> mass(T, 0.0);
    for (std::size_t t = 0; t < T; ++t)
        for (std::size_t i = 0; i < n; ++i) {
            w[t][i] = scene.classes[t].function(scene.index_coordinate(i));
            mass[t] += w[t][i];
        }
    std::vector<int> finest(n, -1);
    for (std::size_t i = 0; i < n; ++i) {
        int best = -1;
        for (std::size_t t = 0; t < T; ++t) {
            if (!(w[t][i] > 0)) continue;
            if (best < 0 || w[t][i] > w[best][i] || (w[t][i] == w[best][i] && mass[t] < mass[best]))
                best = static_cast<int>(t);
        }
        finest[i] = best;
    }
    return finest;
}

}  // namespace fsot
