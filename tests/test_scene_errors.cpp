#include <fstream>

#include "core/error.h"
#include "core/presets.h"
#include "core/scene_json.h"
#include "tests/catch.h"

using namespace fsot;
using json = nlohmann::json;

namespace {
std::string error_of(const std::string& text) {
    try {
        scene_from_json(json::parse(text));
    } catch (const Error& e) { return e.what(); }
    return "no error";
}
const char* kMinimal = R"({"fsot_scene": 1, "classes": [{}]})";
}  // namespace

TEST_CASE("a minimal scene takes the documented defaults") {
    Scene s = scene_from_json(json::parse(kMinimal));
    CHECK(s.domain.dim == 2);
    CHECK(s.points.count == 1024);
    CHECK(s.classes.size() == 1);
    CHECK(s.classes[0].function.kind == ClassFunctionKind::Box);
    CHECK(s.classes[0].target.kind == TargetKind::Uniform);
}

TEST_CASE("bad scene files name the offending key") {
    CHECK(error_of(R"({"classes": [{}]})") ==
          "scene fsot_scene: missing (the format version, currently 1)");
    CHECK(error_of(R"({"fsot_scene": 2, "classes": [{}]})")
              .find("scene fsot_scene: version 2 is not supported") == 0);
    CHECK(error_of(R"({"fsot_scene": 1, "classes": [{}], "colour": 1})") ==
          "scene colour: unknown key");
    CHECK(error_of(R"({"fsot_scene": 1, "classes": [{"wieght": 1}]})") ==
          "scene classes[0].wieght: unknown key");
    CHECK(error_of(R"({"fsot_scene": 1, "classes": [{"weight": "a"}]})") ==
          "scene classes[0].weight: must be a number");
    CHECK(error_of(R"({"fsot_scene": 1, "classes": [{"weight": -1}]})") ==
          "scene classes[0].weight: must be in [0, 1e+06]");
    CHECK(error_of(R"({"fsot_scene": 1, "domain": {"dimension": 9}, "classes": [{}]})") ==
          "scene domain.dimension: 9 is out of range (1 to 8)");
    CHECK(error_of(R"({"fsot_scene": 1, "domain": {"boundary": "round"}, "classes": [{}]})") ==
          "scene domain.boundary: unknown boundary 'round' (known: bounded, toroidal)");
    CHECK(
        error_of(
            R"({"fsot_scene": 1, "classes": [{"function": {"type": "staircase", "points": [[0, 0.5]]}}]})")
            .find("scene classes[0].function.points: maximum value is 0.5") == 0);
    CHECK(
        error_of(
            R"({"fsot_scene": 1, "classes": [{"function": {"type": "linear", "points": [[0, 1], 3]}}]})") ==
        "scene classes[0].function.points[1]: must be a [c, w] pair of numbers");
    CHECK(error_of(R"({"fsot_scene": 1, "classes": [{"target": {"type": "image"}}]})") ==
          "scene classes[0].target.path: an image target needs a file path");
    CHECK(
        error_of(
            R"({"fsot_scene": 1, "classes": [{"target": {"type": "mixture", "components": [{"weight": 0, "target": {}}]}}]})") ==
        "scene classes[0].target.components: the weights sum to zero");
    CHECK(error_of(R"({"fsot_scene": 1, "classes": [{"weight": 0}]})") ==
          "scene classes: all class weights are zero");
    CHECK(error_of(R"({"fsot_scene": 1, "classes": [{}], "optimizer": {"projections": 0}})") ==
          "scene optimizer.projections: 0 is out of range (1 to 1048576)");
    CHECK(error_of(R"({"fsot_scene": 1, "classes": [{}], "optimizer": {"rule": "lbfgs"}})") ==
          "scene optimizer.rule: unknown optimizer 'lbfgs' (known: bounded, sgd, adam)");
    CHECK(
        error_of(
            R"({"fsot_scene": 1, "points": {"coordinate": "pixel", "tile": 4, "count": 10}, "classes": [{"function": {"type": "pixel_box"}}]})") ==
        "scene points.count: pixel coordinates need count = tile * tile * spp = 16");
    CHECK(error_of(R"([1, 2])") == "scene (top level): the file must hold a JSON object");
}

TEST_CASE("scene files that cannot be read or parsed say so") {
    CHECK_THROWS_WITH(
        load_scene("/nonexistent/scene.json"),
        "cannot read scene file '/nonexistent/scene.json': No such file or directory");
    std::string path = "/tmp/fsot_bad_scene.json";
    std::ofstream(path) << "{ not json";
    CHECK_THROWS_WITH(load_scene(path),
                      Catch::Matchers::StartsWith("/tmp/fsot_bad_scene.json: not valid JSON"));
}
