#include "core/target.h"

#include "core/error.h"

namespace fsot {
namespace {
constexpr const char* kChannelNames[] = {"luminance", "r", "g", "b", "alpha", "c", "m", "y", "k"};
}

const char* to_string(ImageChannel channel) { return kChannelNames[static_cast<int>(channel)]; }

ImageChannel image_channel_from_string(const std::string& name) {
    for (int i = 0; i < 9; ++i)
        if (name == kChannelNames[i]) return static_cast<ImageChannel>(i);
    throw Error("unknown image channel '" + name +
                "' (known: luminance, r, g, b, alpha, c, m, y, k)");
}

TargetSpec TargetSpec::image(std::string path, ImageChannel channel, bool invert, double gamma) {
    TargetSpec t;
    t.kind = TargetKind::Image;
    t.path = std::move(path);
    t.channel = channel;
    t.invert = invert;
    t.gamma = gamma;
    return t;
}

bool TargetSpec::is_uniform() const {
    if (kind == TargetKind::Uniform) return true;
    if (kind == TargetKind::Image) return false;
    for (const auto& c : components)
        if (c.weight > 0 && !c.target.is_uniform()) return false;
    return true;
}

}  // namespace fsot
