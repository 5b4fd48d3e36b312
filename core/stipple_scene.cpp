#include "core/stipple_scene.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numeric>
#include <sstream>

#include "core/dimension.h"
#include "core/error.h"
#include "core/image.h"
#include "core/philox.h"
#include "core/stipple_bound.h"
#include "core/target_distribution.h"
#include "core/tone.h"

namespace fsot {
namespace {

StippleChannel channel_named(const std::string& name) {
    const ImageChannel ch = image_channel_from_string(name);
    switch (ch) {
    case ImageChannel::Luminance: return {"luminance", ch, true, {0.1, 0.1, 0.1}};
    case ImageChannel::Alpha: return {"alpha", ch, false, {0.1, 0.1, 0.1}};
    case ImageChannel::R: return {"R", ch, false, {1.0, 0.0, 0.0}};
    case ImageChannel::G: return {"G", ch, false, {0.0, 1.0, 0.0}};
    case ImageChannel::B: return {"B", ch, false, {0.0, 0.0, 1.0}};
    case ImageChannel::C: return {"C", ch, false, {0.0, 0.68, 0.94}};  // process cyan
    case ImageChannel::M: return {"M", ch, false, {0.93, 0.0, 0.55}};  // process magenta
    case ImageChannel::Y: return {"Y", ch, false, {1.0, 0.95, 0.0}};   // process yellow
    case ImageChannel::K: return {"K", ch, false, {0.1, 0.1, 0.1}};
    }
    return {};
}

bool same_target(const TargetSpec& a, const TargetSpec& b) {
    return a.kind == b.kind && a.path == b.path && a.channel == b.channel && a.invert == b.invert &&
           a.gamma == b.gamma && a.auto_gamma == b.auto_gamma && a.levels == b.levels;
}

bool is_light(ImageChannel c) {
    return c == ImageChannel::R || c == ImageChannel::G || c == ImageChannel::B;
}

std::string union_name(const std::vector<StippleChannel>& channels, unsigned mask) {
    bool letters = true;
    for (const auto& c : channels) letters = letters && c.name.size() == 1;
    std::string name;
    for (std::size_t k = 0; k < channels.size(); ++k)
        if (mask >> k & 1u) name += (name.empty() || letters ? "" : "+") + channels[k].name;
    return name;
}

// Index ranges proportional to the inks, by largest remainder (they add up to n exactly).
std::vector<std::size_t> range_sizes(const std::vector<double>& ink, std::size_t n) {
    const double total = std::accumulate(ink.begin(), ink.end(), 0.0);
    std::vector<std::size_t> size(ink.size());
    std::vector<std::pair<double, std::size_t>> remainder;
    std::size_t given = 0;
    for (std::size_t k = 0; k < ink.size(); ++k) {
        const double exact = double(n) * ink[k] / total;
        size[k] = static_cast<std::size_t>(std::floor(exact));
        given += size[k];
        remainder.push_back({exact - std::floor(exact), k});
    }
    std::sort(remainder.begin(), remainder.end(), [](auto a, auto b) { return a.first > b.first; });
    for (std::size_t r = 0; given < n; ++r, ++given) ++size[remainder[r].second];
    return size;
}

// 1 on the index ranges of the channels in `mask`, else 0 (equal neighbours merged).
ClassFunction union_function(const std::vector<std::size_t>& begin, std::size_t n, unsigned mask) {
    std::vector<ControlPoint> points;
    for (std::size_t k = 0; k < begin.size(); ++k) {
        const double w = (mask >> k & 1u) ? 1.0 : 0.0;
        if (!points.empty() && points.back().w == w) continue;
        points.push_back({double(begin[k]) / double(n), w});
    }
    if (points.size() == 1 && points[0].c == 0) return ClassFunction::box(0, 1);
    return ClassFunction::staircase(points);
}

}  // namespace

StippleColours parse_stipple_colours(const std::string& spec) {
    StippleColours out;
    if (spec == "mono") {
        out.channels = {channel_named("luminance")};
        return out;
    }
    const std::string list = spec == "cmyk" ? "c,m,y,k" : spec == "rgb" ? "r,g,b" : spec;
    std::stringstream in(list);
    std::string name;
    int lights = 0;
    while (std::getline(in, name, ',')) {
        StippleChannel c;
        try {
            c = channel_named(name);
        } catch (const Error& e) { throw Error(std::string(e.what()) + "; or mono, cmyk, rgb"); }
        for (const auto& other : out.channels)
            if (other.channel == c.channel) throw Error("channel '" + name + "' is listed twice");
        lights += is_light(c.channel);
        out.channels.push_back(c);
    }
    if (out.channels.empty())
        throw Error("no channels in '" + spec + "' (mono, cmyk, rgb or a list such as c,m,y,k)");
    if (int(out.channels.size()) > kMaxStippleChannels)
        throw Error("at most " + std::to_string(kMaxStippleChannels) + " channels");
    out.paper = lights == int(out.channels.size()) ? Paper::Black : Paper::White;
    return out;
}

StippleSettings default_stipple_settings(const std::string& image, const std::string& colours) {
    StippleSettings s;
    s.image = image;
    s.colours = parse_stipple_colours(colours);
    s.auto_gamma = s.colours.channels.size() == 1;
    return s;
}

std::vector<double> default_order_weights(int channels) {
    (void)channels;
    return {1.0};  // every class alike: docs/stippling.md measures the alternatives
}

OptimizerSettings default_stipple_optimizer(std::size_t points, int classes) {
    OptimizerSettings o;
    o.iterations = classes > 1 ? 1024 : 512;
    o.projections = 32;
    o.step_size = 1.0;
    // Small inks: every class's target is matched with as many samples as the whole set's,
    // c n, not c m (docs/stippling.md, "Small inks"). One class (mono) is the whole set already.
    if (classes > 1)
        o.min_target_samples =
            static_cast<long long>(std::ceil(o.target_oversampling * double(points)));
    return o;
}

StippleScene make_stipple_scene(const StippleSettings& settings, DensityImageCache*) {
    const auto& all = settings.colours.channels;
    if (all.empty()) throw Error("stippling needs at least one channel");
    if (settings.points < all.size()) throw Error("points: need at least one point per channel");
    const std::string file = settings.image.empty() || settings.image[0] == '/' ||
                                     settings.base_dir.empty() || settings.base_dir == "."
                                 ? settings.image
                                 : settings.base_dir + "/" + settings.image;
    const Image image = read_image(file);
    StippleScene out;
    std::vector<StippleChannel> channels;
    std::vector<TargetSpec> specs;
    for (const auto& c : all) {
        TargetSpec spec = TargetSpec::image(settings.image, c.channel, c.invert, settings.gamma);
        spec.levels = settings.levels;
        if (settings.auto_gamma) {
            // chosen for the dots this channel will get (core/tone.h), then written as a number
            spec.gamma = 1.0;
            const ToneDensity plain = tone_density(image, spec, file);
            spec.gamma = choose_gamma_for_points(plain.values, plain.width, plain.height,
                                                 settings.points / all.size());
        }
        ToneDensity tone = tone_density(image, spec, file);
        tone.report.auto_gamma = settings.auto_gamma;
        const double ink = std::accumulate(tone.values.begin(), tone.values.end(), 0.0);
        const double share = ink / double(tone.values.size());
        if (!(ink > 0)) {
            out.notices.push_back("channel " + c.name + " has no ink in this image: left out");
            continue;
        }
        char mean[48];
        std::snprintf(mean, sizeof mean, "; mean density %.3f", share);
        out.notices.push_back(c.name + ": " + tone.report.describe() + mean);
        out.tones.push_back(tone);
        channels.push_back(c);
        specs.push_back(spec);
        out.ink.push_back(ink);
    }
    if (channels.empty()) throw Error("image '" + file + "': no channel has any ink");
    const std::size_t n = settings.points;
    std::vector<std::size_t> size = range_sizes(out.ink, n);
    // a channel whose ink is worth less than one point is left out (and the rest resized)
    for (std::size_t k = size.size(); k-- > 0;)
        if (size[k] == 0) {
            char share[160];
            std::snprintf(share, sizeof share,
                          "channel %s has %.2g of the ink, less than one of %zu points: left out",
                          channels[k].name.c_str(),
                          out.ink[k] / std::accumulate(out.ink.begin(), out.ink.end(), 0.0), n);
            out.notices.push_back(share);
            channels.erase(channels.begin() + long(k));
            specs.erase(specs.begin() + long(k));
            out.ink.erase(out.ink.begin() + long(k));
            out.tones.erase(out.tones.begin() + long(k));
        }
    size = range_sizes(out.ink, n);
    // an ink too concentrated for its dots: no set of its m points can reach the goal
    for (std::size_t k = 0; k < size.size(); ++k) {
        const ToneDensity& tone = out.tones[k];
        out.sw2_bound.push_back(stipple_sw2_bound(tone.values, tone.width, tone.height, size[k]));
        if (out.sw2_bound[k] > kStippleAccuracyGoal) {
            char bound[200];
            std::snprintf(bound, sizeof bound,
                          "channel %s: no set of %zu point%s can draw its density within %.2f "
                          "(sliced W2 x sqrt(m) of at least %.3f): its ink is too concentrated "
                          "for its share of the points",
                          channels[k].name.c_str(), size[k], size[k] == 1 ? "" : "s",
                          kStippleAccuracyGoal, out.sw2_bound[k]);
            out.notices.push_back(bound);
        }
    }
    out.density.assign(out.tones[0].values.size(), 0.0);
    for (const auto& tone : out.tones)
        for (std::size_t i = 0; i < tone.values.size(); ++i) out.density[i] += tone.values[i];
    std::vector<std::size_t> begin(size.size());
    for (std::size_t k = 1; k < size.size(); ++k) begin[k] = begin[k - 1] + size[k - 1];

    out.colours = {channels, settings.colours.paper};
    out.range_begin = begin;
    out.width = image.width;
    out.height = image.height;
    Scene& s = out.scene;
    const std::string stem = settings.image.substr(settings.image.find_last_of('/') + 1);
    s.name = "stipple-" + stem.substr(0, stem.find_last_of('.'));
    s.base_dir = settings.base_dir;
    s.points.count = n;
    const std::vector<double> weights = settings.order_weights.empty()
                                            ? default_order_weights(int(channels.size()))
                                            : settings.order_weights;
    const int k = static_cast<int>(channels.size());
    for (int order = 1; order <= k; ++order)
        for (unsigned mask = 1; mask < (1u << k); ++mask) {
            if (__builtin_popcount(mask) != order) continue;
            ClassSpec c;
            c.name = union_name(channels, mask);
            c.weight = weights[std::min<std::size_t>(order - 1, weights.size() - 1)];
            c.function = union_function(begin, n, mask);
            if (order == 1) {
                const int channel = __builtin_ctz(mask);
                c.target = specs[channel];
                out.channel_of_class.push_back(channel);
            } else {
                c.target.kind = TargetKind::Mixture;
                // weighted by ink per pixel (the mean density): the mixture normalises its
                // weights, and the ink's sum over the pixels passes a scene's weight limit (1e6)
                // on photographs of a few megapixels
                const double pixels = double(image.width) * double(image.height);
                for (int ch = 0; ch < k; ++ch)
                    if (mask >> ch & 1u)
                        c.target.components.push_back({out.ink[ch] / pixels, specs[ch]});
                out.channel_of_class.push_back(-1);
            }
            s.classes.push_back(std::move(c));
        }
    s.optimizer = default_stipple_optimizer(n, int(s.classes.size()));
    s.validate();
    return out;
}

std::optional<StippleSettings> stipple_settings_of(const Scene& scene) {
    const auto& classes = scene.classes;
    int k = 0;
    while (k < int(classes.size()) && classes[k].target.kind == TargetKind::Image) ++k;
    if (k == 0 || k > kMaxStippleChannels || classes.size() != (std::size_t(1) << k) - 1)
        return std::nullopt;
    if (scene.domain.dim != 2 || scene.points.coordinate != ClassCoordinate::Index)
        return std::nullopt;
    const TargetSpec& first = classes[0].target;
    std::string list;
    for (int c = 0; c < k; ++c) {
        const TargetSpec& t = classes[c].target;
        if (t.path != first.path || !(t.levels == first.levels) || t.gamma != first.gamma ||
            t.auto_gamma != first.auto_gamma)
            return std::nullopt;
        list += (c ? "," : "") + std::string(to_string(t.channel));
    }
    StippleSettings s;
    try {
        s.colours = parse_stipple_colours(
            k == 1 && first.channel == ImageChannel::Luminance && first.invert ? "mono" : list);
    } catch (const Error&) { return std::nullopt; }
    for (int c = 0; c < k; ++c)
        if (classes[c].target.invert != s.colours.channels[c].invert) return std::nullopt;
    // the unions, in make_stipple_scene's order: by order, then by mask
    std::size_t t = std::size_t(k);
    std::vector<double> weights = {classes[0].weight};
    for (int order = 2; order <= k; ++order)
        for (unsigned mask = 1; mask < (1u << k); ++mask) {
            if (__builtin_popcount(mask) != order) continue;
            const TargetSpec& u = classes[t].target;
            if (u.kind != TargetKind::Mixture || int(u.components.size()) != order)
                return std::nullopt;
            std::size_t j = 0;
            for (int ch = 0; ch < k; ++ch)
                if (mask >> ch & 1u && !same_target(u.components[j++].target, classes[ch].target))
                    return std::nullopt;
            if (__builtin_popcount(mask) == order && weights.size() < std::size_t(order))
                weights.push_back(classes[t].weight);
            ++t;
        }
    while (weights.size() > 1 && weights.back() == weights[weights.size() - 2]) weights.pop_back();
    s.image = first.path;
    s.base_dir = scene.base_dir;
    s.points = scene.points.count;
    s.levels = first.levels;
    s.gamma = first.gamma;
    if (!(weights.size() == 1 && weights[0] == 1.0)) s.order_weights = weights;
    return s;
}

std::string stipple_colours_spec(const StippleColours& colours) {
    std::string list;
    for (const auto& c : colours.channels)
        list += (list.empty() ? "" : ",") + std::string(to_string(c.channel));
    if (list == "luminance" && colours.channels[0].invert) return "mono";
    if (list == "c,m,y,k") return "cmyk";
    if (list == "r,g,b") return "rgb";
    return list;
}

PointSet initial_stipple_points(const StippleScene& st) {
    const Scene& s = st.scene;
    PointSet p(s.points.count, s.domain.dim);
    for (std::size_t t = 0; t < s.classes.size(); ++t) {
        const int channel = st.channel_of_class[t];
        if (channel < 0) continue;
        const std::size_t begin = st.range_begin[channel];
        const std::size_t end =
            channel + 1 < int(st.range_begin.size()) ? st.range_begin[channel + 1] : s.points.count;
        const TargetDistribution target =
            TargetDistribution::build(s.classes[t].target, s.domain.dim, s.base_dir,
                                      "classes[" + std::to_string(t) + "].target");
        const TargetSampler sampler = target.sampler();
        double shift[kMaxDimension];
        Philox shifts(s.optimizer.seed, stream_id(Stream::Init, 1),
                      (std::uint64_t(t) << 40) | (1ull << 39));
        for (int j = 0; j < s.domain.dim; ++j) shift[j] = shifts.uniform();
        const std::size_t m = end - begin;
        for (std::size_t q = 0; q < m; ++q) {
            Philox rng(s.optimizer.seed, stream_id(Stream::Init, 1), (std::uint64_t(t) << 40) | q);
            sampler.sample_stratified(rng, q, m, shift, p.point(begin + q));
        }
    }
    return p;
}

}  // namespace fsot
