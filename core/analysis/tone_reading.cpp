#include "core/analysis/tone_reading.h"

#include <algorithm>
#include <cstdint>
#include <cstdio>
#include <limits>
#include <numeric>
#include <vector>

#include "core/error.h"

namespace fsot {

double ToneReading::ratio() const {
    return light_density > 0 ? dark_density / light_density
                             : std::numeric_limits<double>::infinity();
}

std::string ToneReading::describe() const {
    char buf[160];
    if (flat)
        std::snprintf(buf, sizeof buf,
                      "no reading (the image's darkest tenth is no darker than its lightest)");
    else if (!(light_density > 0))
        std::snprintf(buf, sizeof buf,
                      "the lightest tenth of the image has no points, the darkest %.3g per pixel",
                      dark_density);
    else
        std::snprintf(buf, sizeof buf,
                      "the darkest tenth of the image has %.1fx the point density of its lightest",
                      ratio());
    return buf;
}

ToneReading tone_reading(const Image& image, const PointSet& points) {
    if (points.dim < 2) throw Error("tone reading: points need two coordinates");
    const std::size_t pixels = std::size_t(image.width) * image.height;
    std::vector<float> lum(pixels);
    for (int y = 0; y < image.height; ++y)
        for (int x = 0; x < image.width; ++x) {
            const std::size_t i = std::size_t(y) * image.width + x;
            lum[i] = image.channels < 3
                         ? image.at(x, y, 0)
                         : 0.2126f * image.at(x, y, 0) + 0.7152f * image.at(x, y, 1) +
                               0.0722f * image.at(x, y, 2);
        }
    std::vector<std::uint32_t> order(pixels);
    std::iota(order.begin(), order.end(), 0u);
    std::stable_sort(order.begin(), order.end(),
                     [&](std::uint32_t a, std::uint32_t b) { return lum[a] < lum[b]; });
    const std::size_t k = std::max<std::size_t>(1, pixels / 10);
    std::vector<signed char> tenth(pixels, 0);  // +1 darkest, -1 lightest
    for (std::size_t i = 0; i < k; ++i) {
        tenth[order[i]] = 1;
        tenth[order[pixels - 1 - i]] = -1;
    }
    const double extent = std::max(image.width, image.height);
    std::size_t dark = 0, light = 0;
    for (std::size_t i = 0; i < points.size(); ++i) {
        const int col = static_cast<int>(points.at(i, 0) * extent);
        const int row = image.height - 1 - static_cast<int>(points.at(i, 1) * extent);
        if (col < 0 || col >= image.width || row < 0 || row >= image.height) continue;
        const signed char t = tenth[std::size_t(row) * image.width + col];
        dark += t > 0;
        light += t < 0;
    }
    ToneReading reading{double(dark) / double(k), double(light) / double(k)};
    reading.flat = !(lum[order[k - 1]] < lum[order[pixels - k]]);
    return reading;
}

}  // namespace fsot
