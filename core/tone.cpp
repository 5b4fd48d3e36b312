#include "core/tone.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>

#include "core/error.h"
#include "core/image_on_paper.h"

namespace fsot {
namespace {

double luminance(const Image& img, int x, int y) {
    if (img.channels < 3) return img.at(x, y, 0);
    return 0.2126 * img.at(x, y, 0) + 0.7152 * img.at(x, y, 1) + 0.0722 * img.at(x, y, 2);
}

double percentile(std::vector<double>& v, double q) {
    const std::size_t k = std::min(v.size() - 1, static_cast<std::size_t>(q * double(v.size())));
    std::nth_element(v.begin(), v.begin() + static_cast<std::ptrdiff_t>(k), v.end());
    return v[k];
}

double leveled(double v, const ToneReport& t) {
    if (t.black == 0 && t.white == 1) return v;
    return std::clamp((v - t.black) / (t.white - t.black), 0.0, 1.0);
}

// The densest and the sparsest tenth of the values (at least one value each).
struct Tenths {
    std::vector<double> low, high;
};
Tenths tenths(std::vector<double> v) {
    const std::size_t k = std::max<std::size_t>(1, v.size() / 10);
    Tenths t;
    std::nth_element(v.begin(), v.begin() + static_cast<std::ptrdiff_t>(k - 1), v.end());
    t.low.assign(v.begin(), v.begin() + static_cast<std::ptrdiff_t>(k));
    std::nth_element(v.begin(), v.end() - static_cast<std::ptrdiff_t>(k), v.end());
    t.high.assign(v.end() - static_cast<std::ptrdiff_t>(k), v.end());
    return t;
}

double contrast_of(const Tenths& t, double gamma) {
    double low = 0, high = 0;
    for (double v : t.low) low += std::pow(v, gamma);
    for (double v : t.high) high += std::pow(v, gamma);
    low /= double(t.low.size());
    high /= double(t.high.size());
    return low > 0 ? high / low : std::numeric_limits<double>::infinity();
}

std::string short_number(double v) {
    char buf[32];
    std::snprintf(buf, sizeof buf, "%.4g", v);
    return buf;
}

}  // namespace

std::string ToneReport::describe() const {
    char levels[80], buf[240];
    if (levels_skipped)
        std::snprintf(levels, sizeof levels, "levels none (auto: the image is too flat)");
    else if (!auto_levels && black == 0 && white == 1)
        std::snprintf(levels, sizeof levels, "levels none");
    else
        std::snprintf(levels, sizeof levels, "levels %.3f to %.3f%s", black, white,
                      auto_levels ? " (auto)" : "");
    if (std::isinf(contrast))
        std::snprintf(buf, sizeof buf,
                      "%s, gamma %.2f%s: the sparsest tenth of the pixels has no density", levels,
                      gamma, auto_gamma ? " (auto)" : "");
    else
        std::snprintf(
            buf, sizeof buf,
            "%s, gamma %.2f%s: the densest tenth of the pixels is %.1fx as dense as the sparsest",
            levels, gamma, auto_gamma ? " (auto)" : "", contrast);
    return buf;
}

ToneReport resolve_levels(const Image& image, const Levels& levels) {
    ToneReport t;
    if (levels.mode == Levels::Mode::Fixed) {
        t.black = levels.black;
        t.white = levels.white;
    } else if (levels.mode == Levels::Mode::Auto) {
        t.auto_levels = true;
        std::vector<double> lum(std::size_t(image.width) * image.height);
        for (int y = 0; y < image.height; ++y)
            for (int x = 0; x < image.width; ++x)
                lum[std::size_t(y) * image.width + x] = luminance(image, x, y);
        const double lo = percentile(lum, kAutoLevelsLow), hi = percentile(lum, kAutoLevelsHigh);
        if (hi - lo >= kMinLevelsRange) {
            // as they are: a high dynamic range image's white is above 1 (clamped to 1, every
            // value above it was white)
            t.black = lo;
            t.white = hi;
        } else {
            t.levels_skipped = true;
        }
    }
    return t;
}

double tenth_contrast(const std::vector<double>& values, double gamma) {
    return contrast_of(tenths(values), gamma);
}

double choose_gamma(const std::vector<double>& values) {
    const Tenths t = tenths(values);
    if (contrast_of(t, 1.0) >= kAutoGammaContrast) return 1.0;
    if (contrast_of(t, kMaxAutoGamma) <= kAutoGammaContrast) return kMaxAutoGamma;
    // the contrast grows with gamma (every densest-tenth value is at least every sparsest one)
    double lo = 1.0, hi = kMaxAutoGamma;
    for (int it = 0; it < 40; ++it) {
        const double mid = 0.5 * (lo + hi);
        (contrast_of(t, mid) >= kAutoGammaContrast ? hi : lo) = mid;
    }
    return hi;
}

namespace {

// Mean of v over a (2r+1)^2 box around every pixel (clipped at the borders), by a summed-area
// table.
std::vector<double> box_mean(const std::vector<double>& v, int w, int h, int r) {
    std::vector<double> sat(std::size_t(w + 1) * (h + 1), 0.0);
    for (int y = 0; y < h; ++y)
        for (int x = 0; x < w; ++x)
            sat[std::size_t(y + 1) * (w + 1) + x + 1] =
                v[std::size_t(y) * w + x] + sat[std::size_t(y) * (w + 1) + x + 1] +
                sat[std::size_t(y + 1) * (w + 1) + x] - sat[std::size_t(y) * (w + 1) + x];
    std::vector<double> out(v.size());
    for (int y = 0; y < h; ++y)
        for (int x = 0; x < w; ++x) {
            const int x0 = std::max(0, x - r), x1 = std::min(w, x + r + 1), y0 = std::max(0, y - r),
                      y1 = std::min(h, y + r + 1);
            const double sum =
                sat[std::size_t(y1) * (w + 1) + x1] - sat[std::size_t(y0) * (w + 1) + x1] -
                sat[std::size_t(y1) * (w + 1) + x0] + sat[std::size_t(y0) * (w + 1) + x0];
            out[std::size_t(y) * w + x] = sum / double((x1 - x0) * (y1 - y0));
        }
    return out;
}

}  // namespace

double choose_gamma_for_points(const std::vector<double>& values, int width, int height,
                               std::size_t points) {
    // Where the dots are far apart in pixels (a photograph of many megapixels: 76 pixels at 4096
    // points on 6000 x 4000), the box is measured on the density's means over blocks of b
    // pixels, b = r / 8 (the box still spans 17 or more blocks): the contrast the dots can show
    // is the same, and 26 evaluations over 24 million pixels took most of a minute. Boxes of
    // under 33 pixels (every preset) are measured on the pixels, as before.
    if (const int r = static_cast<int>(std::floor(
            std::sqrt(double(width) * height / double(std::max<std::size_t>(points, 1))) / 2));
        r >= kBlockedGammaRadius) {
        const int b = r / 8, w = (width + b - 1) / b, h = (height + b - 1) / b;
        std::vector<double> sum(std::size_t(w) * h, 0.0), count(sum.size(), 0.0);
        for (int y = 0; y < height; ++y)
            for (int x = 0; x < width; ++x) {
                const std::size_t block = std::size_t(y / b) * w + std::size_t(x / b);
                sum[block] += values[std::size_t(y) * width + x];
                count[block] += 1;
            }
        for (std::size_t i = 0; i < sum.size(); ++i) sum[i] /= count[i];
        return choose_gamma_for_points(sum, w, h, points);
    }
    // the pixels of the densest and the sparsest tenth, by the density itself
    std::vector<std::size_t> order(values.size());
    for (std::size_t i = 0; i < order.size(); ++i) order[i] = i;
    std::stable_sort(order.begin(), order.end(),
                     [&](std::size_t a, std::size_t b) { return values[a] < values[b]; });
    const std::size_t k = std::max<std::size_t>(1, values.size() / 10);
    const double spacing =
        std::sqrt(double(width) * height / double(std::max<std::size_t>(points, 1)));
    const int r = static_cast<int>(std::floor(spacing / 2));
    auto contrast = [&](double gamma) {
        std::vector<double> g(values.size());
        for (std::size_t i = 0; i < g.size(); ++i) g[i] = std::pow(values[i], gamma);
        const std::vector<double> seen = r > 0 ? box_mean(g, width, height, r) : g;
        double low = 0, high = 0;
        for (std::size_t i = 0; i < k; ++i) {
            low += seen[order[i]];
            high += seen[order[values.size() - 1 - i]];
        }
        return low > 0 ? high / low : std::numeric_limits<double>::infinity();
    };
    if (contrast(1.0) >= kAutoGammaContrast) return 1.0;
    if (contrast(kMaxAutoGamma) <= kAutoGammaContrast) return kMaxAutoGamma;
    double lo = 1.0, hi = kMaxAutoGamma;
    for (int it = 0; it < 24; ++it) {
        const double mid = 0.5 * (lo + hi);
        (contrast(mid) >= kAutoGammaContrast ? hi : lo) = mid;
    }
    return hi;
}

double channel_value(const Image& img, int x, int y, ImageChannel channel, const ToneReport& levels,
                     const std::string& name) {
    const int nc = img.channels;
    auto c = [&](int k) {
        return leveled(static_cast<double>(img.at(x, y, std::min(k, nc - 1))), levels);
    };
    const bool rgb = nc >= 3;
    double r = c(0), g = rgb ? c(1) : r, b = rgb ? c(2) : r;
    double k = 1 - std::max({r, g, b});
    auto cmy = [&](double v) { return k >= 1 ? 0.0 : (1 - v - k) / (1 - k); };
    switch (channel) {
    case ImageChannel::Luminance: return rgb ? 0.2126 * r + 0.7152 * g + 0.0722 * b : r;
    case ImageChannel::R: return r;
    case ImageChannel::G: return g;
    case ImageChannel::B: return b;
    case ImageChannel::Alpha:  // coverage, not colour: levels do not apply
        if (nc != 2 && nc != 4) throw Error("image '" + name + "' has no alpha channel");
        return img.at(x, y, nc - 1);
    case ImageChannel::C: return cmy(r);
    case ImageChannel::M: return cmy(g);
    case ImageChannel::Y: return cmy(b);
    case ImageChannel::K: return k;
    }
    return 0;
}

bool density_is_ink(const TargetSpec& spec) {
    switch (spec.channel) {
    case ImageChannel::C:
    case ImageChannel::M:
    case ImageChannel::Y:
    case ImageChannel::K: return !spec.invert;
    case ImageChannel::Alpha: return false;
    default: return spec.invert;  // luminance, r, g, b: light, unless inverted
    }
}

ToneDensity tone_density(const Image& file_image, const TargetSpec& spec, const std::string& name) {
    // ink is drawn on white: transparent areas are paper; light on black: they are black already
    const bool on_white = density_is_ink(spec) && has_alpha(file_image);
    const Image composited = on_white ? on_white_paper(file_image) : Image{};
    const Image& image = on_white ? composited : file_image;
    ToneDensity d;
    d.width = image.width;
    d.height = image.height;
    d.report = resolve_levels(image, spec.levels);
    const bool ink = density_is_ink(spec) && spec.channel != ImageChannel::Alpha;
    d.values.resize(std::size_t(d.width) * d.height);
    for (int y = 0; y < d.height; ++y)
        for (int x = 0; x < d.width; ++x) {
            if (ink && !(d.report.black != 0 || d.report.white != 1))
                for (int c = 0; c < std::min(image.channels, 3); ++c)
                    if (const float raw = image.at(x, y, c); raw > 1)
                        throw Error("image '" + name + "': pixel (" + std::to_string(x) + ", " +
                                    std::to_string(y) + ") has value " + short_number(raw) +
                                    ", above 1 (a high dynamic range image): levels auto or "
                                    "black and white points map it to ink");
            double v = channel_value(image, x, y, spec.channel, d.report, name);
            if (std::isnan(v))
                throw Error("image '" + name + "': NaN at pixel (" + std::to_string(x) + ", " +
                            std::to_string(y) + ")");
            if (spec.invert) v = 1 - v;
            if (v < 0)
                throw Error("image '" + name + "': negative density at pixel (" +
                            std::to_string(x) + ", " + std::to_string(y) + ")" +
                            (spec.invert ? " (inverting a value above 1)" : ""));
            d.values[std::size_t(y) * d.width + x] = v;
        }
    d.report.auto_gamma = spec.auto_gamma;
    d.report.gamma = spec.auto_gamma ? choose_gamma(d.values) : spec.gamma;
    if (d.report.gamma != 1.0)
        for (double& v : d.values) v = std::pow(v, d.report.gamma);
    d.report.contrast = tenth_contrast(d.values);
    return d;
}

}  // namespace fsot
