#include "app/cli/bench_cases.h"

#include <algorithm>
#include <fstream>

#include "core/error.h"
#include "core/presets.h"
#include "core/scene_json.h"

namespace fsot::cli {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

// Sources of the quoted figures (the project's notes; /work/shared/notes in the studio's
// sessions, summarised in docs/bench.md).
const char* kNotes =
    "reference-implementation.md: run on this project's 2-core development machine, Release, 2 "
    "threads";
const char* kTileNotes =
    "measurements.md: the paper's BNED code on this project's 2-core development machine";
const char* kPaper = "paper section 7.3: NVIDIA Quadro RTX 8000; quality not given";

// clang-format off
const std::vector<BenchCase> kCases = {
    // name, sources, points, iterations, step, subsets, measure, goal, goal_text, quoted figures
    {"blue-noise-4096", {"preset:blue-noise"}, 4096, 0, 0, "default", "lfp", 0.0059,
     "Paulin et al. 2020 at 4096 points (quoted)",
     {{"Paulin et al. 2020, 4096 it. x 32 directions", 30, 0.0059, 4096, 32, kNotes},
      {"paper's GPU code, 1 class", 40, kNaN, 0, 0, kPaper}}},
    {"two-class-1024", {"preset:two-class"}, 0, 0, 0, "default", "lfp", 0.0095,
     "the authors' code after 4096 iterations: 0.0095 per half, 0.006 union (quoted)",
     {{"authors' code, 4096 it. (fastest run)", 340, 0.0095, 4096, 256, kNotes},
      {"authors' code, 4096 it. (slowest run)", 430, 0.0095, 4096, 256, kNotes},
      {"authors' code, 1024 it.", 84, kNaN, 1024, 256, kNotes},
      {"authors' code, 512 it.", 44, kNaN, 512, 256, kNotes},
      {"authors' code, 128 it.", 12, kNaN, 128, 256, kNotes}}},
    {"three-class-4096", {"preset:three-class"}, 4096, 0, 0, "default", "lfp", 0.0095,
     "the authors' per-class figure for two classes (quoted)",
     {{"paper's GPU code, 7 classes", 71, kNaN, 0, 0, kPaper}}},
    {"stipple", {"preset:stipple", "scene:stipple-camera.json"}, 0, 0, 0, "default", "sw2_sqrt_m", 0.08,
     "the stippling accuracy goal (sliced W2 times sqrt(n), docs/stippling.md)", {}},
    {"progressive", {"preset:progressive", "scene:progressive.json", "builtin:linear-ramp"}, 0, 0, 0,
     "prefixes", "lfp", 0.03, "the progressive goal at every prefix",
     {{"Yuksel 2015 sample elimination, reordered (worst prefix)", kNaN, 0.10, 0, 0,
       "measurements.md: 4096 points, on this project's 2-core machine; time not given"}}},
    {"error-tile-64", {"preset:error-tile-64", "scene:error-tile-64.json"}, 0, 0, 0, "default", "error_power", 0.06,
     "the error-tile goal (the paper's code: 0.088)",
     {{"paper's BNED code, 4000 it. x 2048 directions", 170, 0.088, 4000, 2048, kTileNotes},
      {"paper's BNED code, 256 it. x 2048 directions", kNaN, 0.45, 256, 2048, kTileNotes}}},
    {"blue-noise-262144", {"preset:blue-noise"}, 262144, 2000, 2.0, "default", "lfp", 0.0059,
     "Paulin et al. 2020 at 4096 points (quoted)",
     {{"paper's GPU code, 1 class, 2000 it.", 3840, kNaN, 2000, 0, kPaper}}},
};
// clang-format on

// Scenes for cases whose preset is not built in yet.
Scene builtin_scene(const std::string& name) {
    if (name == "linear-ramp") {
        // Fully progressive: w(c) = 1 - c, so every threshold keeps a prefix of the order. The
        // best hand-tuned settings of docs/algorithm.md's table (offset scale unit, step 3, 2048 x
        // 256).
        Scene s;
        s.name = "linear-ramp";
        s.points.count = 4096;
        ClassSpec c;
        c.name = "ramp";
        c.function = ClassFunction::linear({{0, 1}, {1, 0}});
        s.classes.push_back(c);
        s.optimizer.iterations = 2048;
        s.optimizer.projections = 256;
        s.optimizer.step_size = 3;
        s.optimizer.offset_scale = OffsetScale::Unit;
        return s;
    }
    throw Error("bench: no built-in scene '" + name + "'");
}

bool has_preset(const std::string& name) {
    for (const Preset& p : list_presets())
        if (p.name == name) return true;
    return false;
}

// The scene of one source, or false when the source is not available.
bool scene_from(const std::string& source, const std::string& assets_dir, Scene* scene) {
    const std::size_t colon = source.find(':');
    const std::string kind = source.substr(0, colon), name = source.substr(colon + 1);
    if (kind == "preset") {
        if (!has_preset(name)) return false;
        *scene = make_preset(name);
        return true;
    }
    if (kind == "scene") {
        const std::string path = assets_dir + "/scenes/" + name;
        if (!std::ifstream(path)) return false;
        *scene = load_scene(path);
        return true;
    }
    if (kind == "builtin") {
        *scene = builtin_scene(name);
        return true;
    }
    throw Error("bench: bad case source '" + source + "'");
}

}  // namespace

const std::vector<BenchCase>& bench_cases() { return kCases; }

const BenchCase& bench_case(const std::string& name) {
    for (const BenchCase& c : kCases)
        if (c.name == name) return c;
    std::string known;
    for (const BenchCase& c : kCases) known += (known.empty() ? "" : ", ") + c.name;
    throw Error("--case: unknown case '" + name + "' (known: " + known + ")");
}

Scene resolve_case(const BenchCase& c, const std::string& assets_dir, bool quick,
                   std::string* source) {
    Scene s;
    std::string tried;
    bool found = false;
    for (const std::string& src : c.sources) {
        if (scene_from(src, assets_dir, &s)) {
            if (source) *source = src;
            found = true;
            break;
        }
        tried += (tried.empty() ? "" : ", ") + src;
    }
    if (!found)
        throw Error("case " + c.name + ": none of its sources is available (" + tried + ")");
    const bool pixel = s.points.coordinate == ClassCoordinate::Pixel;
    if (c.points && !pixel) s.points.count = c.points;
    if (c.iterations) s.optimizer.iterations = c.iterations;
    if (c.step_size > 0) s.optimizer.step_size = c.step_size;
    if (quick) {
        if (!pixel) s.points.count = std::min<std::size_t>(s.points.count, 1024);
        s.optimizer.iterations = std::min(s.optimizer.iterations, 16);
    }
    s.validate();
    return s;
}

}  // namespace fsot::cli
