#include "core/scene_json.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <set>
#include <sstream>
#include <vector>

#include "core/atomic_file.h"
#include "core/error.h"
#include "core/read_file.h"
#include "core/strict_json.h"

namespace fsot {
namespace {

using json = nlohmann::json;

// Walks one JSON object, remembering its key path for error messages and refusing keys that
// nobody read (typos must not be silently ignored).
class Reader {
  public:
    Reader(const json& j, std::string path) : j_(j), path_(std::move(path)) {
        if (!j_.is_object())
            fail("", path_.empty() ? "the file must hold a JSON object" : "must be an object");
    }
    ~Reader() noexcept(false) {
        if (std::uncaught_exceptions()) return;
        for (auto it = j_.begin(); it != j_.end(); ++it)
            if (!seen_.count(it.key())) fail(it.key(), "unknown key");
    }
    [[noreturn]] void fail(const std::string& key, const std::string& what) const {
        throw Error("scene " + (key.empty() ? (path_.empty() ? "(top level)" : path_) : at(key)) +
                    ": " + what);
    }
    std::string at(const std::string& key) const { return path_.empty() ? key : path_ + "." + key; }
    bool has(const std::string& key) {
        seen_.insert(key);
        return j_.contains(key);
    }
    const json& get(const std::string& key) {
        seen_.insert(key);
        return j_.at(key);
    }

    double number(const std::string& key, double fallback) {
        if (!has(key)) return fallback;
        const json& v = j_.at(key);
        if (!v.is_number()) fail(key, "must be a number");
        double x = v.get<double>();
        if (!std::isfinite(x)) fail(key, "must be a finite number");
        return x;
    }
    // An integer in [lo, hi], checked before it is narrowed to the caller's type.
    long long integer(const std::string& key, long long fallback, long long lo, long long hi) {
        if (!has(key)) return fallback;
        const json& v = j_.at(key);
        const std::string range = "(" + std::to_string(lo) + " to " + std::to_string(hi) + ")";
        if (v.is_number_unsigned()) {
            auto u = v.get<std::uint64_t>();
            if (u > static_cast<std::uint64_t>(hi) || static_cast<long long>(u) < lo)
                fail(key, std::to_string(u) + " is out of range " + range);
            return static_cast<long long>(u);
        }
        if (v.is_number_integer()) {
            auto x = v.get<long long>();
            if (x < lo || x > hi) fail(key, std::to_string(x) + " is out of range " + range);
            return x;
        }
        fail(key, "must be an integer " + range);
    }
    bool boolean(const std::string& key, bool fallback) {
        if (!has(key)) return fallback;
        const json& v = j_.at(key);
        if (!v.is_boolean()) fail(key, "must be true or false");
        return v.get<bool>();
    }
    std::string string(const std::string& key, const std::string& fallback) {
        if (!has(key)) return fallback;
        const json& v = j_.at(key);
        if (!v.is_string()) fail(key, "must be a string");
        return v.get<std::string>();
    }
    // A string mapped through a parser that throws an Error with a bare message.
    template <class F>
    auto choice(const std::string& key, const std::string& fallback, F parse) {
        std::string s = string(key, fallback);
        try {
            return parse(s);
        } catch (const Error& e) { fail(key, e.what()); }
    }

  private:
    const json& j_;
    std::string path_;
    std::set<std::string> seen_;
};

Boundary parse_boundary(const std::string& s) {
    if (s == "bounded") return Boundary::Bounded;
    if (s == "toroidal") return Boundary::Toroidal;
    throw Error("unknown boundary '" + s + "' (known: bounded, toroidal)");
}
ClassCoordinate parse_coordinate(const std::string& s) {
    if (s == "index") return ClassCoordinate::Index;
    if (s == "pixel") return ClassCoordinate::Pixel;
    throw Error("unknown class coordinate '" + s + "' (known: index, pixel)");
}
StepRule parse_rule(const std::string& s) {
    if (s == "bounded") return StepRule::Bounded;
    if (s == "sgd") return StepRule::Sgd;
    if (s == "adam") return StepRule::Adam;
    throw Error("unknown optimizer '" + s + "' (known: bounded, sgd, adam)");
}
OffsetScale parse_offset_scale(const std::string& s) {
    if (s == "kept_fraction") return OffsetScale::KeptFraction;
    if (s == "unit") return OffsetScale::Unit;
    throw Error("unknown offset_scale '" + s + "' (known: kept_fraction, unit)");
}
TargetKind parse_target_kind(const std::string& s) {
    if (s == "uniform") return TargetKind::Uniform;
    if (s == "image") return TargetKind::Image;
    if (s == "mixture") return TargetKind::Mixture;
    throw Error("unknown target type '" + s + "' (known: uniform, image, mixture)");
}
const char* to_string(TargetKind k) {
    return k == TargetKind::Uniform ? "uniform" : k == TargetKind::Image ? "image" : "mixture";
}

std::vector<ControlPoint> read_control_points(const json& j, const std::string& path) {
    if (!j.is_array()) throw Error("scene " + path + ": must be an array of [c, w] pairs");
    std::vector<ControlPoint> points;
    for (std::size_t k = 0; k < j.size(); ++k) {
        const json& p = j[k];
        if (!p.is_array() || p.size() != 2 || !p[0].is_number() || !p[1].is_number())
            throw Error("scene " + path + "[" + std::to_string(k) +
                        "]: must be a [c, w] pair of numbers");
        points.push_back({p[0].get<double>(), p[1].get<double>()});
    }
    return points;
}

ClassFunction read_function(const json& j, const std::string& path) {
    Reader r(j, path);
    ClassFunction f;
    f.kind = r.choice("type", "box", class_function_kind_from_string);
    switch (f.kind) {
    case ClassFunctionKind::Box:
        f.lo = r.number("lo", 0.0);
        f.hi = r.number("hi", 1.0);
        break;
    case ClassFunctionKind::Staircase:
    case ClassFunctionKind::Linear:
    case ClassFunctionKind::Smooth:
        if (!r.has("points")) r.fail("points", "missing (a list of [c, w] control points)");
        f.points = read_control_points(r.get("points"), r.at("points"));
        break;
    case ClassFunctionKind::PixelGaussianPerceptual:
        f.perceptual_sigma = r.number("perceptual_sigma", 1.0);
        [[fallthrough]];
    case ClassFunctionKind::PixelGaussian: f.sigma = r.number("sigma", 1.0); [[fallthrough]];
    case ClassFunctionKind::PixelBox:
        f.radius = static_cast<int>(r.integer(
            "radius", f.kind == ClassFunctionKind::PixelBox ? 0 : -1, -1, kMaxPixelRadius));
        break;
    }
    return f;
}

// "none", "auto" or [black, white].
Levels read_levels(const json& j, const std::string& path) {
    if (j == "none") return Levels::none();
    if (j == "auto") return Levels::automatic();
    if (j.is_array() && j.size() == 2 && j[0].is_number() && j[1].is_number())
        return Levels::fixed(j[0].get<double>(), j[1].get<double>());
    throw Error("scene " + path + ": must be \"none\", \"auto\" or [black, white]");
}
json write_levels(const Levels& l) {
    if (l.mode == Levels::Mode::None) return "none";
    if (l.mode == Levels::Mode::Auto) return "auto";
    return json::array({l.black, l.white});
}

TargetSpec read_target(const json& j, const std::string& path) {
    Reader r(j, path);
    TargetSpec t;
    t.kind = r.choice("type", "uniform", parse_target_kind);
    if (t.kind == TargetKind::Image) {
        t.path = r.string("path", "");
        t.channel = r.choice("channel", "luminance", image_channel_from_string);
        t.invert = r.boolean("invert", false);
        if (r.has("gamma") && r.get("gamma") == "auto")
            t.auto_gamma = true;
        else
            t.gamma = r.number("gamma", 1.0);
        if (r.has("levels")) t.levels = read_levels(r.get("levels"), r.at("levels"));
    } else if (t.kind == TargetKind::Mixture) {
        if (!r.has("components")) r.fail("components", "missing");
        const json& comps = r.get("components");
        if (!comps.is_array()) r.fail("components", "must be an array");
        for (std::size_t k = 0; k < comps.size(); ++k) {
            std::string at = r.at("components") + "[" + std::to_string(k) + "]";
            Reader c(comps[k], at);
            TargetSpec::Component comp;
            comp.weight = c.number("weight", 1.0);
            if (!c.has("target")) c.fail("target", "missing");
            comp.target = read_target(c.get("target"), c.at("target"));
            t.components.push_back(std::move(comp));
        }
    }
    return t;
}

json write_target(const TargetSpec& t) {
    json j = {{"type", to_string(t.kind)}};
    if (t.kind == TargetKind::Image) {
        j["path"] = t.path;
        j["channel"] = to_string(t.channel);
        j["invert"] = t.invert;
        j["gamma"] = t.auto_gamma ? json("auto") : json(t.gamma);
        j["levels"] = write_levels(t.levels);
    } else if (t.kind == TargetKind::Mixture) {
        j["components"] = json::array();
        for (const auto& c : t.components)
            j["components"].push_back({{"weight", c.weight}, {"target", write_target(c.target)}});
    }
    return j;
}

json write_function(const ClassFunction& f) {
    json j = {{"type", to_string(f.kind)}};
    switch (f.kind) {
    case ClassFunctionKind::Box:
        j["lo"] = f.lo;
        j["hi"] = f.hi;
        break;
    case ClassFunctionKind::Staircase:
    case ClassFunctionKind::Linear:
    case ClassFunctionKind::Smooth:
        j["points"] = json::array();
        for (const auto& p : f.points) j["points"].push_back({p.c, p.w});
        break;
    case ClassFunctionKind::PixelGaussianPerceptual:
        j["perceptual_sigma"] = f.perceptual_sigma;
        [[fallthrough]];
    case ClassFunctionKind::PixelGaussian: j["sigma"] = f.sigma; [[fallthrough]];
    case ClassFunctionKind::PixelBox: j["radius"] = f.radius; break;
    }
    return j;
}

}  // namespace

Scene scene_from_json(const json& j, const std::string& base_dir) {
    Scene s;
    s.base_dir = base_dir;
    {
        Reader r(j, "");
        if (!r.has("fsot_scene")) r.fail("fsot_scene", "missing (the format version, currently 1)");
        const json& v = r.get("fsot_scene");
        if (!v.is_number_integer() && !v.is_number_unsigned())
            r.fail("fsot_scene", "must be the integer format version (this build reads " +
                                     std::to_string(kSceneVersion) + ")");
        const std::string version = v.dump();
        if (version != std::to_string(kSceneVersion))
            r.fail("fsot_scene", "version " + version + " is not supported (this build reads " +
                                     std::to_string(kSceneVersion) + ")");
        s.name = r.string("name", "");
        if (r.has("domain")) {
            Reader d(r.get("domain"), "domain");
            s.domain.dim = static_cast<int>(d.integer("dimension", 2, 1, kMaxDimension));
            s.domain.boundary = d.choice("boundary", "bounded", parse_boundary);
        }
        if (r.has("points")) {
            Reader p(r.get("points"), "points");
            long long count =
                p.integer("count", static_cast<long long>(s.points.count), 1, kMaxPoints);
            s.points.count = static_cast<std::size_t>(count);
            s.points.coordinate = p.choice("coordinate", "index", parse_coordinate);
            s.points.tile = static_cast<int>(p.integer("tile", 0, 0, kMaxTile));
            s.points.spp = static_cast<int>(p.integer("spp", 1, 1, kMaxSpp));
        }
        if (!r.has("classes")) r.fail("classes", "missing (a list of classes)");
        const json& classes = r.get("classes");
        if (!classes.is_array()) r.fail("classes", "must be an array");
        for (std::size_t t = 0; t < classes.size(); ++t) {
            std::string at = "classes[" + std::to_string(t) + "]";
            Reader c(classes[t], at);
            ClassSpec cls;
            cls.name = c.string("name", "class " + std::to_string(t));
            cls.weight = c.number("weight", 1.0);
            if (c.has("function"))
                cls.function = read_function(c.get("function"), at + ".function");
            if (c.has("target")) cls.target = read_target(c.get("target"), at + ".target");
            s.classes.push_back(std::move(cls));
        }
        if (r.has("optimizer")) {
            Reader o(r.get("optimizer"), "optimizer");
            OptimizerSettings& x = s.optimizer;
            x.iterations =
                static_cast<int>(o.integer("iterations", x.iterations, 0, kMaxIterations));
            x.projections =
                static_cast<int>(o.integer("projections", x.projections, 1, kMaxProjections));
            x.step_size = o.number("step_size", x.step_size);
            x.rule = o.choice("rule", to_string(x.rule), parse_rule);
            x.momentum = o.number("momentum", x.momentum);
            x.anneal = o.number("anneal", x.anneal);
            x.growth = o.number("growth", x.growth);
            x.adam_beta1 = o.number("adam_beta1", x.adam_beta1);
            x.adam_beta2 = o.number("adam_beta2", x.adam_beta2);
            x.adam_epsilon = o.number("adam_epsilon", x.adam_epsilon);
            x.target_oversampling = o.number("target_oversampling", x.target_oversampling);
            x.min_target_samples =
                o.integer("min_target_samples", x.min_target_samples, 0, kMaxTargetSamples);
            x.stratified_targets = o.boolean("stratified_targets", x.stratified_targets);
            x.offset_correction = o.boolean("offset_correction", x.offset_correction);
            x.max_offset_correction = o.number("max_offset_correction", x.max_offset_correction);
            x.offset_scale =
                o.choice("offset_scale", to_string(x.offset_scale), parse_offset_scale);
            x.axis_probability = o.number("axis_probability", x.axis_probability);
            x.label_swaps = o.boolean("label_swaps", x.label_swaps);
            long long seed = o.integer("seed", static_cast<long long>(x.seed), 0, kMaxSeed);
            x.seed = static_cast<std::uint64_t>(seed);
            x.threads = static_cast<int>(o.integer("threads", x.threads, 0, kMaxThreads));
            x.backend = o.choice("backend", to_string(x.backend), backend_from_string);
        }
    }
    try {
        s.validate();
    } catch (const Error& e) { throw Error(std::string("scene ") + e.what()); }
    return s;
}

json scene_to_json(const Scene& s) {
    json j;
    j["fsot_scene"] = kSceneVersion;
    if (!s.name.empty()) j["name"] = s.name;
    j["domain"] = {{"dimension", s.domain.dim}, {"boundary", to_string(s.domain.boundary)}};
    j["points"] = {
        {"count", s.points.count},
        {"coordinate", s.points.coordinate == ClassCoordinate::Index ? "index" : "pixel"}};
    if (s.points.coordinate == ClassCoordinate::Pixel) {
        j["points"]["tile"] = s.points.tile;
        j["points"]["spp"] = s.points.spp;
    }
    j["classes"] = json::array();
    for (const auto& c : s.classes)
        j["classes"].push_back({{"name", c.name},
                                {"weight", c.weight},
                                {"function", write_function(c.function)},
                                {"target", write_target(c.target)}});
    const OptimizerSettings& o = s.optimizer;
    j["optimizer"] = {{"iterations", o.iterations},
                      {"projections", o.projections},
                      {"step_size", o.step_size},
                      {"rule", to_string(o.rule)},
                      {"momentum", o.momentum},
                      {"anneal", o.anneal},
                      {"adam_beta1", o.adam_beta1},
                      {"adam_beta2", o.adam_beta2},
                      {"adam_epsilon", o.adam_epsilon},
                      {"target_oversampling", o.target_oversampling},
                      {"stratified_targets", o.stratified_targets},
                      {"offset_correction", o.offset_correction},
                      {"max_offset_correction", o.max_offset_correction},
                      {"offset_scale", to_string(o.offset_scale)},
                      {"axis_probability", o.axis_probability},
                      {"seed", o.seed},
                      {"threads", o.threads},
                      {"backend", to_string(o.backend)}};
    // only when on: the scenes written before the growth read and write back unchanged
    if (o.growth > 0) j["optimizer"]["growth"] = o.growth;
    if (o.min_target_samples > 0) j["optimizer"]["min_target_samples"] = o.min_target_samples;
    if (o.label_swaps) j["optimizer"]["label_swaps"] = true;
    return j;
}

Scene scene_from_text(const std::string& text, const std::string& origin,
                      const std::string& base_dir) {
    const json j = parse_strict_json(text, origin);
    try {
        return scene_from_json(j, base_dir);
    } catch (const Error& e) { throw Error(origin + ": " + e.what()); }
}

Scene load_scene(const std::string& path) {
    const std::string text = read_text_file(path, "scene file", kMaxSceneFileBytes);
    std::string dir = ".";
    auto slash = path.find_last_of('/');
    if (slash != std::string::npos) dir = path.substr(0, slash == 0 ? 1 : slash);
    return scene_from_text(text, path, dir);
}

namespace {

bool is_flat(const json& j) {  // scalars, or an array of scalars or of arrays of scalars
    if (!j.is_array()) return !j.is_object();
    for (const json& e : j)
        if (e.is_object() || (e.is_array() && !std::all_of(e.begin(), e.end(), [](const json& x) {
                                  return x.is_primitive();
                              })))
            return false;
    return true;
}

void write_readable(std::ostream& out, const json& j, int indent) {
    const std::string pad(indent + 2, ' ');
    if (is_flat(j)) {
        out << j.dump();
    } else if (j.is_array()) {
        out << "[\n";
        for (std::size_t i = 0; i < j.size(); ++i) {
            out << pad;
            write_readable(out, j[i], indent + 2);
            out << (i + 1 < j.size() ? ",\n" : "\n");
        }
        out << std::string(indent, ' ') << "]";
    } else {
        out << "{\n";
        std::size_t i = 0;
        for (auto it = j.begin(); it != j.end(); ++it, ++i) {
            out << pad << json(it.key()).dump() << ": ";
            write_readable(out, it.value(), indent + 2);
            out << (i + 1 < j.size() ? ",\n" : "\n");
        }
        out << std::string(indent, ' ') << "}";
    }
}

}  // namespace

std::string scene_text(const Scene& scene) {
    const json j = scene_to_json(scene);
    std::ostringstream out;
    out << "{\n";
    const char* order[] = {"fsot_scene", "name", "domain", "points", "classes", "optimizer"};
    bool first = true;
    std::vector<std::string> keys(std::begin(order), std::end(order));
    for (auto it = j.begin(); it != j.end(); ++it)  // any key the list does not name, after it
        if (std::find(keys.begin(), keys.end(), it.key()) == keys.end()) keys.push_back(it.key());
    for (const std::string& key : keys) {
        if (!j.contains(key)) continue;
        out << (first ? "" : ",\n") << "  " << json(key).dump() << ": ";
        write_readable(out, j[key], 2);
        first = false;
    }
    out << "\n}\n";
    return out.str();
}

void save_scene(const Scene& scene, const std::string& path) {
    write_file_atomically(path,
                          [&](std::ostream& out) { out << scene_to_json(scene).dump(2) << "\n"; });
}

}  // namespace fsot
