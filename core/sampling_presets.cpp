#include "core/sampling_presets.h"

#include <cmath>
#include <string>

namespace fsot {

ClassSpec uniform_class(std::string name, ClassFunction f) {
    ClassSpec c;
    c.name = std::move(name);
    c.function = std::move(f);
    return c;
}

namespace {

Scene index_scene(const char* name, std::size_t count) {
    Scene s;
    s.name = name;
    s.points.count = count;
    return s;
}

// Falling and rising linear ramps over the index range from 1 down to `floor`: thresholding the
// falling one at z > floor keeps the first (1 - z) / (1 - floor) of the points, the rising one
// the same share of the last ones, and z < floor (a share `floor` of the draws) all points.
ClassFunction falling_ramp(double floor = 0) { return ClassFunction::linear({{0, 1}, {1, floor}}); }
ClassFunction rising_ramp(double floor = 0) { return ClassFunction::linear({{0, floor}, {1, 1}}); }

// Fig. 11's two ramps: the split at index k leaves the prefix (left ramp) and the suffix (right
// ramp) as subclasses. The ramps stop at 0.4: the whole set gets 40% of the draws (ramps to 0:
// its LFP 0.032, NN 0.04; to 1/4: 0.015 to 0.016, NN 0.32 to 0.44). The subclasses grow over
// the first half of the run (threshold_growth.h), from both ends inwards, the whole set last.
// With 2048 iterations the whole set reaches 0.007 to 0.009 (NN 0.46 to 0.51) and the sides at
// the splits 512, 1024, 1536 0.067 to 0.089 (before: 0.070 to 0.090; docs/algorithm.md
// "Application presets").
Scene two_ramps(const char* name) {
    Scene s = index_scene(name, 2048);
    s.classes.push_back(uniform_class("left", falling_ramp(0.4)));
    s.classes.push_back(uniform_class("right", rising_ramp(0.4)));
    // unit: a subclass of k points pulls as hard as the whole set; with kept_fraction the short
    // sides (k/n) hardly count (docs/algorithm.md "Application presets")
    s.optimizer.offset_scale = OffsetScale::Unit;
    s.optimizer.iterations = 2048;
    s.optimizer.projections = 256;
    s.optimizer.step_size = 1.0;
    s.optimizer.growth = 0.5;
    return s;
}

}  // namespace

ClassFunction log2_staircase(int levels, double power) {
    std::vector<double> share;  // draw probability of each level, smallest prefix first
    double total = 0;
    for (int j = 0; j < levels; ++j) {
        share.push_back(std::pow(2.0, power * j));
        total += share.back();
    }
    std::vector<ControlPoint> points;
    double w = 1;  // the levels at or above this range's own, summed
    for (int j = 0; j < levels; ++j) {
        const double begin = j == 0 ? 0.0 : std::ldexp(1.0, j - levels);  // m_{j-1} / n
        points.push_back({begin, w});
        w -= share[j] / total;
    }
    return ClassFunction::staircase(points);
}

// The linear ramp of section 7 (Fig. 15, pink): the subclass of threshold z > 0.1 is the prefix
// of (1 - z) / 0.9 n points, so every prefix size is drawn alike, and z < 0.1 (a tenth of the
// draws) keeps all points: the ramp to 0 drew the last points almost never (the whole set's LFP
// 0.063 to 0.069, NN 0.06 to 0.19; with the tenth 0.037, NN 0.39 to 0.44). The prefixes grow
// over the first half of the run (threshold_growth.h): the first points settle before later
// ones join (the worst of 256, 384, ..., 4096 from 0.094-0.122 to 0.073-0.078). Offsets at unit
// scale, so a prefix of 256 points pulls as hard as the whole set (kept_fraction leaves the
// first prefixes at a sixteenth of the pull and their LFP at 0.1 to 0.2).
Scene progressive_preset() {
    Scene s = index_scene("progressive", 4096);
    s.classes.push_back(uniform_class("all", falling_ramp(0.1)));
    s.optimizer.offset_scale = OffsetScale::Unit;
    s.optimizer.iterations = 1536;  // 1024: prefixes up to 0.08 to 0.10 at 2/3 of the time
    s.optimizer.projections = 256;
    s.optimizer.step_size = 1.0;
    s.optimizer.growth = 0.5;
    return s;
}

// Fig. 15's staircases: 5 prefixes of 256, 512, ..., 4096 points. Drawing the levels in
// proportion to m^(1/4) (0.16 of the draws for 256 points, 0.32 for all 4096) balances them:
// equal shares left the larger prefixes at 0.03, kept_fraction (shares as m) the smaller ones.
Scene progressive_steps_preset() {
    Scene s = index_scene("progressive-steps", 4096);
    s.classes.push_back(uniform_class("all", log2_staircase(5, 0.25)));
    s.optimizer.offset_scale = OffsetScale::Unit;
    s.optimizer.iterations = 1024;
    s.optimizer.projections = 256;
    s.optimizer.step_size = 1.0;
    return s;
}

Scene ramp_split_preset() { return two_ramps("ramp-split"); }

// Fig. 13: ramp-split's set, its class coordinate c read as the objects' colour or size
// (`fsot run -o trees.svg --colour-by coordinate`, the CSV's c column).
Scene placement_continuous_preset() { return two_ramps("placement-continuous"); }

// Fig. 1 middle: 7 colours in sevenths of the index range, each colour's staircase 1 on its own
// seventh and kUnion elsewhere: a projection keeps all points (the union) with probability
// kUnion and one colour with (1 - kUnion) / 7. Offsets at unit scale, so that a colour's 585
// points pull as hard as the union's 4096. The share trades the two (1/2: union 0.0135, colours
// 0.010 to 0.013; 0.72 at 1536 iterations: union 0.0052 to 0.0056, colours' worst 0.018 to
// 0.023); the label swaps after the last iteration (core/label_swaps.h) make the colours bluer
// without moving the union: 0.74 at 1280 iterations leaves the union at 0.0052 to 0.0055 and
// the colours at most 0.0171 to 0.0189 (seeds 133742, 21, 22, 1, 2; without the swaps 0.023;
// docs/algorithm.md "Label swaps").
Scene placement_preset() {
    Scene s = index_scene("placement", 4096);
    static const char* names[] = {"red", "orange", "yellow", "green", "cyan", "blue", "violet"};
    constexpr int kColours = 7;
    constexpr double kUnion = 0.74;
    for (int k = 0; k < kColours; ++k) {
        std::vector<ControlPoint> steps;
        if (k > 0) steps.push_back({0, kUnion});
        steps.push_back({double(k) / kColours, 1});
        if (k + 1 < kColours) steps.push_back({double(k + 1) / kColours, kUnion});
        s.classes.push_back(uniform_class(names[k], ClassFunction::staircase(steps)));
    }
    s.optimizer.offset_scale = OffsetScale::Unit;
    // 1280 iterations and the swaps take 20 to 21 CPU s on 2 threads
    s.optimizer.iterations = 1280;
    s.optimizer.projections = 256;  // 128 left the colours at 0.027 to 0.030
    s.optimizer.step_size = 2.0;
    s.optimizer.axis_probability = kFaceAxisProbability;
    s.optimizer.label_swaps = true;
    return s;
}

}  // namespace fsot
