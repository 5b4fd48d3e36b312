#include "core/presets.h"

#include <cstdlib>

#include "core/error.h"
#include "core/error_tile_presets.h"
#include "core/sampling_presets.h"
#include "core/stipple_scene.h"

namespace fsot {
namespace {

Scene blue_noise() {
    Scene s;
    s.name = "blue-noise";
    s.points.count = 4096;
    s.classes.push_back(uniform_class("all", ClassFunction::box(0, 1)));
    s.optimizer.iterations = 1024;
    s.optimizer.projections = 64;
    s.optimizer.step_size = 0.5;  // bounded rule: a single class is noise-limited, so a half step
    s.optimizer.axis_probability = kFaceAxisProbability;
    return s;
}

// Paper Fig. 2 / 8: red = first half, blue = second half, and their union. Each class function
// is 1 on its own half and 1/2 on the other, so a projection optimises the union with
// probability 1/2 and each half with 1/4: the weighting of the authors' code, which this preset
// is benchmarked against (docs/bench-cpu.md).
Scene two_class() {
    Scene s;
    s.name = "two-class";
    s.points.count = 1024;
    s.classes.push_back(uniform_class("red", ClassFunction::staircase({{0, 1}, {0.5, 0.5}})));
    s.classes.push_back(uniform_class("blue", ClassFunction::staircase({{0, 0.5}, {0.5, 1}})));
    s.optimizer.iterations =
        1024;  // the authors' code needs 4096 for its quality; 512 reach it here
    s.optimizer.projections = 256;
    s.optimizer.step_size = 2.0;
    s.optimizer.axis_probability = kFaceAxisProbability;
    return s;
}

// Paper Fig. 9: three colours in thirds of the index range; each colour's staircase nests its
// own third in its pair with the next colour, in all points: R, G, B, RG, GB, BR and RGB. The
// levels (1 on the own third, 4/7 on the pair's other third, 1/7 on the rest) give each of the
// seven subsets the same weight 1/7: threshold z < 1/7 keeps all points, z < 4/7 the pair.
Scene three_class() {
    Scene s;
    s.name = "three-class";
    s.points.count = 2049;
    const double a = 1.0 / 3.0, b = 2.0 / 3.0, pair = 4.0 / 7.0, rest = 1.0 / 7.0;
    s.classes.push_back(
        uniform_class("red", ClassFunction::staircase({{0, 1}, {a, pair}, {b, rest}})));
    s.classes.push_back(
        uniform_class("green", ClassFunction::staircase({{0, rest}, {a, 1}, {b, pair}})));
    s.classes.push_back(
        uniform_class("blue", ClassFunction::staircase({{0, pair}, {a, rest}, {b, 1}})));
    s.optimizer.iterations = 2048;
    s.optimizer.projections = 256;
    s.optimizer.step_size = 1.0;
    s.optimizer.axis_probability = kFaceAxisProbability;
    return s;
}

// The project's scene folder: $FSOT_ASSETS_DIR/scenes when set (an installed or copied build),
// else the source tree's assets/scenes. Presets that read images name them from there
// (../images/NAME), so the preset's text is also the shipped assets/scenes/PRESET.json.
std::string asset_scenes() {
    if (const char* dir = std::getenv("FSOT_ASSETS_DIR"); dir && *dir)
        return std::string(dir) + "/scenes";
#ifdef FSOT_ASSETS_DIR
    return std::string(FSOT_ASSETS_DIR) + "/scenes";
#else
    return "assets/scenes";
#endif
}

// Stippling with the defaults of `fsot stipple` (core/stipple_scene.h, docs/stippling.md).
Scene stipple_preset(const std::string& image, const std::string& colours,
                     const std::string& name) {
    StippleSettings settings = default_stipple_settings("../images/" + image, colours);
    settings.base_dir = asset_scenes();
    Scene s = make_stipple_scene(settings).scene;
    s.name = name;
    return s;
}

Scene stipple() { return stipple_preset("camera.png", "mono", "stipple"); }
Scene cmyk_stipple() { return stipple_preset("astronaut.png", "cmyk", "cmyk-stipple"); }

struct Entry {
    Preset info;
    Scene (*make)();
};

const std::vector<Entry>& registry() {
    static const std::vector<Entry> entries = {
        {{"blue-noise", "one uniform class, 4096 points"}, blue_noise},
        {{"two-class", "paper Fig. 2/8: two halves and their union, 1024 points"}, two_class},
        {{"three-class", "paper Fig. 9: three colours, 7 subclasses, 2049 points"}, three_class},
        {{"stipple",
          "assets/images/camera.png stippled in black, 4096 points, auto levels and gamma"},
         stipple},
        {{"cmyk-stipple",
          "paper Fig. 10: assets/images/astronaut.png in CMYK, 15 classes, 4096 points"},
         cmyk_stipple},
        {{"progressive",
          "paper Fig. 15 (ramp): every prefix of the point order is blue noise, 4096 points"},
         progressive_preset},
        {{"progressive-steps", "paper Fig. 15 (staircase): prefixes of 256, 512, ..., 4096 points"},
         progressive_steps_preset},
        {{"ramp-split",
          "paper Fig. 11: two linear ramps, split anywhere into two blue-noise sides, 2048 points"},
         ramp_split_preset},
        {{"placement", "paper Fig. 1 middle: 7 colours of objects and their union, 4096 points"},
         placement_preset},
        {{"placement-continuous",
          "paper Fig. 13: ramp-split's set, its class coordinate the objects' colour or size"},
         placement_continuous_preset},
    };
    return entries;
}

}  // namespace

std::vector<Preset> list_presets() {
    std::vector<Preset> out;
    for (const auto& e : registry()) out.push_back(e.info);
    for (const auto& p : error_tile_presets()) out.push_back(p);
    return out;
}

Scene make_preset(const std::string& name) {
    if (is_error_tile_preset(name)) {
        Scene s = make_error_tile_preset(name);
        s.validate();
        return s;
    }
    for (const auto& e : registry())
        if (e.info.name == name) {
            Scene s = e.make();
            s.validate();
            return s;
        }
    std::string known;
    for (const auto& p : list_presets()) known += (known.empty() ? "" : ", ") + p.name;
    throw Error("unknown preset '" + name + "' (known: " + known + ")");
}

}  // namespace fsot
