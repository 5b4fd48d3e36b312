#pragma once
// The scenes `fsot bench` runs (docs/bench.md), one line each in bench_cases.cpp, and the figures
// of other programs quoted beside them.
#include <cmath>
#include <limits>
#include <string>
#include <vector>

#include "core/scene.h"

namespace fsot::cli {

// A figure of another program, quoted (not measured by this benchmark): its time and quality
// where the source gives them (NaN where it does not), and where and how it was measured.
struct QuotedFigure {
    std::string label;
    double seconds = std::numeric_limits<double>::quiet_NaN();
    double quality = std::numeric_limits<double>::quiet_NaN();  // in the case's headline measure
    int iterations = 0, projections = 0;  // its work, where known (0: not known)
    std::string source;
};

struct BenchCase {
    std::string name;
    // Where the scene comes from, tried in order; the first available is used:
    // "preset:NAME" (a built-in preset), "scene:FILE" (assets/scenes/FILE), "builtin:NAME"
    // (a scene defined in bench_cases.cpp for when neither exists yet).
    std::vector<std::string> sources;
    std::size_t points = 0;  // 0: the scene's
    int iterations = 0;      // 0: the scene's
    double step_size = 0;    // 0: the scene's
    // Subsets measured: "default" (fsot analyze's: the union and each class's subclasses) or
    // "prefixes" (the first n/16, n/8, n/4, n/2 and n points: progressive sets).
    std::string subsets = "default";
    // The headline measure, the worst over the subsets: "lfp" (low-frequency power),
    // "sw2_sqrt_m" (sliced W2 to the target times sqrt(m)), "error_power" (error tiles). Goal and
    // quoted qualities are in this measure.
    std::string measure = "lfp";
    double goal = 0;        // the stated quality: the headline measure at most this
    std::string goal_text;  // why this value
    std::vector<QuotedFigure> quoted;
};

const std::vector<BenchCase>& bench_cases();
const BenchCase& bench_case(const std::string& name);  // throws an Error listing the names

// The case's scene, with its overrides, from its first available source; `source` receives
// which one. `quick` shrinks it to seconds (at most 1024 points and 16 iterations). Throws an
// Error when no source is available (the message lists what was tried).
Scene resolve_case(const BenchCase& c, const std::string& assets_dir, bool quick,
                   std::string* source);

}  // namespace fsot::cli
