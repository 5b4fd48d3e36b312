#include "core/density_image.h"

#include <algorithm>

#include "core/error.h"

namespace fsot {

DensityImage make_density_image(const Image& image, const TargetSpec& spec,
                                const std::string& name) {
    ToneDensity tone = tone_density(image, spec, name);
    DensityImage d;
    d.width = tone.width;
    d.height = tone.height;
    d.tone = tone.report;
    d.cdf.resize(tone.values.size());
    double total = 0;
    for (std::size_t i = 0; i < tone.values.size(); ++i) {
        total += tone.values[i];
        d.cdf[i] = total;
    }
    if (!(total > 0))
        throw Error("image '" + name + "': channel " + to_string(spec.channel) +
                    (spec.invert ? " (inverted)" : "") +
                    " has zero total density: nothing to sample");
    d.total = total;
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

DensityImage make_density_image(const Image& image, ImageChannel channel, bool invert, double gamma,
                                const std::string& name) {
    return make_density_image(image, TargetSpec::image("", channel, invert, gamma), name);
}

}  // namespace fsot
