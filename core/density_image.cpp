#include "core/density_image.h"

#include <algorithm>
#include <cmath>

#include "core/error.h"

namespace fsot {
namespace {

double channel_value(const Image& img, int x, int y, ImageChannel channel, const std::string& name) {
    const int nc = img.channels;
    auto c = [&](int k) { return static_cast<double>(img.at(x, y, std::min(k, nc - 1))); };
    const bool rgb = nc >= 3;
    double r = c(0), g = rgb ? c(1) : r, b = rgb ? c(2) : r;
    double k = 1 - std::max({r, g, b});
    auto cmy = [&](double v) { return k >= 1 ? 0.0 : (1 - v - k) / (1 - k); };
    switch (channel) {
    case ImageChannel::Luminance: return rgb ? 0.2126 * r + 0.7152 * g + 0.0722 * b : r;
    case ImageChannel::R: return r;
    case ImageChannel::G: return g;
    case ImageChannel::B: return b;
    case ImageChannel::Alpha:
        if (nc != 2 && nc != 4) throw Error("image '" + name + "' has no alpha channel");
        return c(nc - 1);
    case ImageChannel::C: return cmy(r);
    case ImageChannel::M: return cmy(g);
    case ImageChannel::Y: return cmy(b);
    case ImageChannel::K: return k;
    }
    return 0;
}

}  // namespace

DensityImage make_density_image(const Image& image, ImageChannel channel, bool invert, double gamma,
                                const std::string& name) {
    DensityImage d;
    d.width = image.width;
    d.height = image.height;
    d.cdf.resize(std::size_t(d.width) * d.height);
    double total = 0;
    for (int y = 0; y < d.height; ++y)
        for (int x = 0; x < d.width; ++x) {
            double v = channel_value(image, x, y, channel, name);
            if (std::isnan(v)) throw Error("image '" + name + "': NaN at pixel (" + std::to_string(x) + ", " + std::to_string(y) + ")");
            if (invert) v = 1 - v;
            if (v < 0)
                throw Error("image '" + name + "': negative density at pixel (" + std::to_string(x) + ", " +
                            std::to_string(y) + ")" + (invert ? " (inverting a value above 1)" : ""));
            v = std::pow(v, gamma);
            total += v;
            d.cdf[std::size_t(y) * d.width + x] = total;
        }
    if (!(total > 0))
        throw Error("image '" + name + "': channel " + to_string(channel) + (invert ? " (inverted)" : "") +
                    " has zero total density: nothing to sample");
    for (double& c : d.cdf) c /= total;
    d.cdf.back() = 1.0;
    d.guide.resize(d.cdf.size());
    std::uint32_t pixel = 0;
    for (std::size_t g = 0; g < d.guide.size(); ++g) {
        double u = double(g) / double(d.guide.size());
        while (d.cdf[pixel] <= u) ++pixel;
        d.guide[g] = pixel;
    }
    return d;
}

}  // namespace fsot
