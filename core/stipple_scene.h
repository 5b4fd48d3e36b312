#pragma once
// Stippling scenes generated from an image and a list of channels (paper section 7.1, "Color
// stippling"): one index range per channel, sized by its ink, and every union of 2 to k
// channels as a class whose target is the ink-weighted mixture of its channels (15 classes for
// CMYK). docs/stippling.md says how the defaults were chosen.
#include <array>
#include <optional>
#include <string>
#include <vector>

#include "point_set.h"
#include "scene.h"
#include "target.h"
#include "tone.h"

namespace fsot {

class DensityImageCache;

inline constexpr int kMaxStippleChannels = 8;

// One channel of a stippling: the image channel that is its density and the colour of its dots.
struct StippleChannel {
    std::string
        name;  // class name and CSV class: "C", "M", "Y", "K", "R", "G", "B", or the channel's
    ImageChannel channel;
    bool invert;                   // luminance in mono: dark = dense
    std::array<double, 3> colour;  // sRGB of the ink (or light) in [0,1]
};

// Inks are drawn dark on white paper (multiplied); lights (r, g, b) add up on black.
enum class Paper { White, Black };

struct StippleColours {
    std::vector<StippleChannel> channels;
    Paper paper = Paper::White;
};

// "mono" (inverted luminance, black ink), "cmyk", "rgb" (lights on black), or a comma-separated
// list of distinct channel names (luminance, r, g, b, alpha, c, m, y, k; luminance is inverted).
// A list of only r, g, b is drawn as lights on black, any other on white paper. Throws an Error
// naming the problem.
StippleColours parse_stipple_colours(const std::string& spec);

struct StippleSettings {
    std::string image;  // path, as the scene will hold it (relative to base_dir)
    std::string base_dir = ".";
    StippleColours colours;
    std::size_t points = 4096;
    Levels levels = Levels::automatic();
    double gamma = 1.0;
    // `fsot stipple` turns it on for one channel only (per-ink gammas would shift hues): gamma is
    // then chosen for the channel's dots (choose_gamma_for_points) and written as a number
    bool auto_gamma = false;
    // kappa of a class that is the union of j channels is order_weights[j - 1] (missing orders
    // take the last); the default is the measured trade-off of docs/stippling.md.
    std::vector<double> order_weights;
};

// What `fsot stipple IMAGE --colors COLOURS` stipples when no other option is given: 4096 points,
// auto levels, auto gamma for one channel (1 for colour: one gamma per ink would shift the
// hues), the default weights. The presets and the studio start from these too.
StippleSettings default_stipple_settings(const std::string& image,
                                         const std::string& colours = "mono");

// kappa per union order used when StippleSettings::order_weights is empty.
std::vector<double> default_order_weights(int channels);
// The optimizer settings stippling scenes start from (docs/stippling.md).
OptimizerSettings default_stipple_optimizer(std::size_t points, int classes);

struct StippleScene {
    Scene scene;
    StippleColours colours;             // the channels kept (those with ink), in index-range order
    std::vector<int> channel_of_class;  // single-channel classes: their channel; unions: -1
    std::vector<double> ink;            // per channel: its total density (before normalisation)
    // per channel: the SW2 x sqrt(m) that no set of its m points can go below (stipple_bound.h)
    std::vector<double> sw2_bound;
    std::vector<std::size_t>
        range_begin;                 // per channel: first index of its range (then the next's)
    int width = 0, height = 0;       // the image
    std::vector<double> density;     // per pixel (row 0 at the top): the channels' densities summed
    std::vector<ToneDensity> tones;  // per channel: its density and the tone chosen
    std::vector<std::string> notices;  // channels dropped for having no ink, the tone chosen
};

// Where a stippling starts: each channel's points drawn from its own density, stratified by
// mass (every pixel gets its share up to one point), from the scene's seed. The optimizer then
// only spreads them into blue noise instead of first carrying white noise over the unit square
// into the image (docs/stippling.md measures the difference).
PointSet initial_stipple_points(const StippleScene& stipple);

// Reads the image once per channel (through `cache` when given) to size the index ranges.
StippleScene make_stipple_scene(const StippleSettings& settings,
                                DensityImageCache* cache = nullptr);

// The settings that make_stipple_scene would turn into `scene`'s classes, when it is a generated
// stippling scene (its first classes one image target per channel, of one image, with one levels
// and gamma; then the unions, mixtures of those targets; 2^k - 1 classes): lets the studio show
// and change a stippling scene's channels and tone, also one read from a file. Gamma is the
// number the scene holds (auto_gamma off). Nothing (no image is read) for any other scene.
std::optional<StippleSettings> stipple_settings_of(const Scene& scene);
// The channel list that parse_stipple_colours reads back to `colours` ("mono", "cmyk", "rgb",
// else the channels' names, lower case, comma-separated).
std::string stipple_colours_spec(const StippleColours& colours);

}  // namespace fsot
