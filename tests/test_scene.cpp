// Scene files round trip: every field the format holds, set to a value other than the one a
// reader falls back to, comes back from the file as it went in. The comparison is field by
// field on the Scene (not on the writer's output), so a reader that drops or misreads a key
// fails here.
#include <unistd.h>

#include <cstdio>
#include <set>
#include <string>
#include <utility>
#include <vector>

#include "core/presets.h"
#include "core/scene_json.h"
#include "tests/catch.h"

using namespace fsot;

namespace {

using Fields = std::vector<std::pair<std::string, bool>>;  // key path, equal in both scenes

bool same_points(const std::vector<ControlPoint>& a, const std::vector<ControlPoint>& b) {
    if (a.size() != b.size()) return false;
    for (std::size_t k = 0; k < a.size(); ++k)
        if (a[k].c != b[k].c || a[k].w != b[k].w) return false;
    return true;
}

// The fields a file holds for a function of a's kind.
void compare(const ClassFunction& a, const ClassFunction& b, const std::string& at, Fields& f) {
    f.push_back({at + ".type", a.kind == b.kind});
    switch (a.kind) {
    case ClassFunctionKind::Box:
        f.push_back({at + ".lo", a.lo == b.lo});
        f.push_back({at + ".hi", a.hi == b.hi});
        break;
    case ClassFunctionKind::Staircase:
    case ClassFunctionKind::Linear:
    case ClassFunctionKind::Smooth:
        f.push_back({at + ".points", same_points(a.points, b.points)});
        break;
    case ClassFunctionKind::PixelGaussianPerceptual:
        f.push_back({at + ".perceptual_sigma", a.perceptual_sigma == b.perceptual_sigma});
        [[fallthrough]];
    case ClassFunctionKind::PixelGaussian:
        f.push_back({at + ".sigma", a.sigma == b.sigma});
        [[fallthrough]];
    case ClassFunctionKind::PixelBox: f.push_back({at + ".radius", a.radius == b.radius}); break;
    }
}

void compare(const TargetSpec& a, const TargetSpec& b, const std::string& at, Fields& f) {
    f.push_back({at + ".type", a.kind == b.kind});
    if (a.kind == TargetKind::Image) {
        f.push_back({at + ".path", a.path == b.path});
        f.push_back({at + ".channel", a.channel == b.channel});
        f.push_back({at + ".invert", a.invert == b.invert});
        f.push_back({at + ".gamma (auto)", a.auto_gamma == b.auto_gamma});
        if (!a.auto_gamma) f.push_back({at + ".gamma", a.gamma == b.gamma});
        f.push_back({at + ".levels", a.levels == b.levels});
    } else if (a.kind == TargetKind::Mixture) {
        f.push_back({at + ".components (count)", a.components.size() == b.components.size()});
        for (std::size_t k = 0; k < a.components.size() && k < b.components.size(); ++k) {
            const std::string c = at + ".components[" + std::to_string(k) + "]";
            f.push_back({c + ".weight", a.components[k].weight == b.components[k].weight});
            compare(a.components[k].target, b.components[k].target, c + ".target", f);
        }
    }
}

// Every field of a scene file, by its key path.
Fields compare(const Scene& a, const Scene& b) {
    Fields f;
    f.push_back({"name", a.name == b.name});
    f.push_back({"domain.dimension", a.domain.dim == b.domain.dim});
    f.push_back({"domain.boundary", a.domain.boundary == b.domain.boundary});
    f.push_back({"points.count", a.points.count == b.points.count});
    f.push_back({"points.coordinate", a.points.coordinate == b.points.coordinate});
    if (a.points.coordinate == ClassCoordinate::Pixel) {
        f.push_back({"points.tile", a.points.tile == b.points.tile});
        f.push_back({"points.spp", a.points.spp == b.points.spp});
    }
    f.push_back({"classes (count)", a.classes.size() == b.classes.size()});
    for (std::size_t t = 0; t < a.classes.size() && t < b.classes.size(); ++t) {
        const std::string at = "classes[" + std::to_string(t) + "]";
        f.push_back({at + ".name", a.classes[t].name == b.classes[t].name});
        f.push_back({at + ".weight", a.classes[t].weight == b.classes[t].weight});
        compare(a.classes[t].function, b.classes[t].function, at + ".function", f);
        compare(a.classes[t].target, b.classes[t].target, at + ".target", f);
    }
    const OptimizerSettings &x = a.optimizer, &y = b.optimizer;
    f.push_back({"optimizer.iterations", x.iterations == y.iterations});
    f.push_back({"optimizer.projections", x.projections == y.projections});
    f.push_back({"optimizer.step_size", x.step_size == y.step_size});
    f.push_back({"optimizer.rule", x.rule == y.rule});
    f.push_back({"optimizer.momentum", x.momentum == y.momentum});
    f.push_back({"optimizer.anneal", x.anneal == y.anneal});
    f.push_back({"optimizer.growth", x.growth == y.growth});
    f.push_back({"optimizer.adam_beta1", x.adam_beta1 == y.adam_beta1});
    f.push_back({"optimizer.adam_beta2", x.adam_beta2 == y.adam_beta2});
    f.push_back({"optimizer.adam_epsilon", x.adam_epsilon == y.adam_epsilon});
    f.push_back({"optimizer.target_oversampling", x.target_oversampling == y.target_oversampling});
    f.push_back({"optimizer.min_target_samples", x.min_target_samples == y.min_target_samples});
    f.push_back({"optimizer.stratified_targets", x.stratified_targets == y.stratified_targets});
    f.push_back({"optimizer.offset_correction", x.offset_correction == y.offset_correction});
    f.push_back(
        {"optimizer.max_offset_correction", x.max_offset_correction == y.max_offset_correction});
    f.push_back({"optimizer.offset_scale", x.offset_scale == y.offset_scale});
    f.push_back({"optimizer.axis_probability", x.axis_probability == y.axis_probability});
    f.push_back({"optimizer.seed", x.seed == y.seed});
    f.push_back({"optimizer.threads", x.threads == y.threads});
    f.push_back({"optimizer.backend", x.backend == y.backend});
    return f;
}

std::vector<std::string> differing(const Fields& f) {
    std::vector<std::string> keys;
    for (const auto& [key, same] : f)
        if (!same) keys.push_back(key);
    return keys;
}

// What a reader gives where a scene's keys are missing: the same classes, functions and
// targets of the same kinds, every other value its default.
Scene reader_defaults(const Scene& s) {
    Scene d;
    d.points.coordinate = s.points.coordinate;
    for (const ClassSpec& c : s.classes) {
        ClassSpec dc;
        dc.name = "class " + std::to_string(d.classes.size());
        dc.function.kind = c.function.kind;
        dc.function.radius = c.function.kind == ClassFunctionKind::PixelBox ? 0 : -1;
        dc.target.kind = c.target.kind;
        dc.target.components.resize(c.target.components.size());
        d.classes.push_back(dc);
    }
    return d;
}

OptimizerSettings unusual_optimizer() {
    OptimizerSettings o;
    o.iterations = 333;
    o.projections = 17;
    o.step_size = 2.5;
    o.rule = StepRule::Adam;
    o.momentum = 0.5;
    o.anneal = 0.25;
    o.growth = 0.375;
    o.adam_beta1 = 0.75;
    o.adam_beta2 = 0.875;
    o.adam_epsilon = 1e-6;
    o.target_oversampling = 5;
    o.min_target_samples = 12345;
    o.stratified_targets = false;
    o.offset_correction = false;
    o.max_offset_correction = 8;
    o.offset_scale = OffsetScale::Unit;
    o.axis_probability = 0.125;
    o.seed = 987654321012345;
    o.threads = 3;
    o.backend = BackendChoice::Cpu;
    return o;
}

TargetSpec image_target(std::string path, ImageChannel channel, bool invert, double gamma,
                        Levels levels) {
    TargetSpec t = TargetSpec::image(std::move(path), channel, invert, gamma);
    t.levels = levels;
    return t;
}

// Index coordinates: every index function kind, image targets (fixed and automatic gamma and
// levels), nested mixtures.
Scene unusual_index_scene() {
    Scene s;
    s.name = "every field";
    s.domain = {3, Boundary::Toroidal};
    s.points.count = 777;
    TargetSpec auto_image = image_target("b.pgm", ImageChannel::K, false, 1.0, Levels::automatic());
    auto_image.auto_gamma = true;
    TargetSpec inner, mixture;
    inner.kind = mixture.kind = TargetKind::Mixture;
    inner.components = {{2.0, TargetSpec::image("d.pgm")}};
    mixture.components = {{0.5, TargetSpec::image("c.pgm", ImageChannel::Alpha)},
                          {4.0, TargetSpec::uniform()},
                          {1.5, inner}};
    s.classes = {
        {"box", 0.25, ClassFunction::box(0.125, 0.75),
         image_target("a.png", ImageChannel::G, true, 2.5, Levels::fixed(0.125, 0.875))},
        {"stairs", 2.0, ClassFunction::staircase({{0, 0.5}, {0.5, 1}}), auto_image},
        {"ramp", 3.0, ClassFunction::linear({{0.25, 1}, {0.75, 0.25}}), mixture},
        {"smooth", 0.5, ClassFunction::smooth({{0, 0.25}, {0.5, 1}, {1, 0.5}}),
         TargetSpec::uniform()},
    };
    s.optimizer = unusual_optimizer();
    return s;
}

// Pixel coordinates: every pixel kernel.
Scene unusual_pixel_scene() {
    Scene s;
    s.name = "pixels";
    s.domain = {4, Boundary::Toroidal};
    s.points = {128, ClassCoordinate::Pixel, 8, 2};
    s.classes = {
        {"perceptual", 0.75, ClassFunction::pixel_gaussian_perceptual(1.5, 2.5, 5),
         image_target("e.pgm", ImageChannel::R, true, 0.5, Levels::none())},
        {"gaussian", 1.25, ClassFunction::pixel_gaussian(0.75, 3), TargetSpec::uniform()},
        {"box", 2.0, ClassFunction::pixel_box(2), TargetSpec::uniform()},
    };
    s.optimizer = unusual_optimizer();
    return s;
}

// A key without its indices, as the field of an object of the format: "target.invert" for
// "classes[2].target.components[0].target.invert".
std::string field_of(const std::string& key) {
    std::string plain;
    for (std::size_t i = 0; i < key.size(); ++i) {
        if (key[i] == '[')
            i = key.find(']', i);
        else
            plain += key[i];
    }
    const std::size_t last = plain.rfind('.');
    const std::size_t before =
        last == std::string::npos ? std::string::npos : plain.rfind('.', last - 1);
    return before == std::string::npos ? plain : plain.substr(before + 1);
}

}  // namespace

TEST_CASE("the round-trip scenes set every field to a value a reader would not fall back to") {
    // Each field of the format, somewhere in the two scenes, holds a value other than the one a
    // reader gives when the key is missing (types, counts and the coordinate are chosen by the
    // other fields' presence, so they are left out).
    std::set<std::string> fields, set_somewhere;
    for (const Scene& s : {unusual_index_scene(), unusual_pixel_scene()}) {
        s.validate();
        for (const auto& [key, same] : compare(s, reader_defaults(s))) {
            const std::string field = field_of(key);
            if (field.find(".type") != std::string::npos ||
                field.find("(count)") != std::string::npos || field == "points.coordinate")
                continue;
            fields.insert(field);
            if (!same) set_somewhere.insert(field);
        }
    }
    std::vector<std::string> defaulted;
    for (const std::string& f : fields)
        if (!set_somewhere.count(f)) defaulted.push_back(f);
    CHECK(defaulted == std::vector<std::string>{});
    CHECK(fields.size() == 41);  // every key of docs/scene-format.md but the types
}

TEST_CASE("a scene with every field set comes back from its file field for field") {
    const std::string path = "/tmp/fsot_scene_round_trip_" + std::to_string(::getpid()) + ".json";
    for (const Scene& s : {unusual_index_scene(), unusual_pixel_scene()}) {
        INFO("scene " << s.name);
        const Scene from_text = scene_from_text(scene_text(s), "round trip");
        CHECK(differing(compare(s, from_text)) == std::vector<std::string>{});
        save_scene(s, path);
        const Scene from_file = load_scene(path);
        CHECK(differing(compare(s, from_file)) == std::vector<std::string>{});
        CHECK(from_file.base_dir == "/tmp");
    }
    std::remove(path.c_str());
}

TEST_CASE("presets come back from their scene text field for field") {
    for (const auto& p : list_presets()) {
#ifndef FSOT_HAVE_OIIO
        if (p.name.find("stipple") != std::string::npos) continue;  // their images are PNG
#endif
        INFO("preset " << p.name);
        const Scene s = make_preset(p.name);
        CHECK(differing(compare(s, scene_from_text(scene_text(s), p.name))) ==
              std::vector<std::string>{});
    }
}
