#pragma once
#include <string>
#include <vector>

namespace fsot {

// Which channel of an image becomes a density (CMYK by the usual naive RGB conversion:
// K = 1 - max(R,G,B), C = (1 - R - K) / (1 - K), ...).
enum class ImageChannel { Luminance, R, G, B, Alpha, C, M, Y, K };

const char* to_string(ImageChannel channel);
ImageChannel image_channel_from_string(const std::string& name);  // throws

enum class TargetKind { Uniform, Image, Mixture };

// Black and white points of an image target (a "levels" adjustment), applied to the colour
// values before the channel is taken: v' = clamp((v - black) / (white - black), 0, 1).
// `auto` takes them from the image's luminance percentiles (core/tone.h).
struct Levels {
    enum class Mode { None, Auto, Fixed };
    Mode mode = Mode::None;
    // Fixed: 0 <= black < white, white finite (above 1 for a high dynamic range image: EXR, PFM)
    double black = 0, white = 1;

    static Levels none() { return {}; }
    static Levels automatic() { return {Mode::Auto, 0, 1}; }
    static Levels fixed(double black, double white) { return {Mode::Fixed, black, white}; }
    bool operator==(const Levels& o) const {
        return mode == o.mode && (mode != Mode::Fixed || (black == o.black && white == o.white));
    }
};

// A target distribution mu as written in a scene file. Image targets give a density over the
// first two coordinates (x to the right, y upwards: image row 0 is the top, at y = 1) and are
// uniform over the others.
struct TargetSpec {
    TargetKind kind = TargetKind::Uniform;
    // Image
    std::string path;  // as written; resolved against the scene file's folder
    ImageChannel channel = ImageChannel::Luminance;
    bool invert = false;      // density = 1 - value (dark regions dense: stippling)
    double gamma = 1.0;       // density = value^gamma, applied after invert
    bool auto_gamma = false;  // choose gamma from the histogram instead (core/tone.h)
    Levels levels;            // applied first
    // Mixture
    struct Component;
    std::vector<Component> components;

    static TargetSpec uniform() { return {}; }
    static TargetSpec image(std::string path, ImageChannel channel = ImageChannel::Luminance,
                            bool invert = false, double gamma = 1.0);
    bool is_uniform() const;  // uniform, or a mixture of only uniform targets
};

struct TargetSpec::Component {
    double weight = 1.0;
    TargetSpec target;
};

}  // namespace fsot
