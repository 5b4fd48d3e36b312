// Scene files as a careless or hostile editor writes them: every one refused with a message
// that names the file, the key and the accepted range.
#include <sys/stat.h>
#include <unistd.h>

#include <cstdio>
#include <fstream>

#include "core/error.h"
#include "core/scene_json.h"
#include "tests/catch.h"

using namespace fsot;

namespace {

std::string error_of_text(const std::string& text) {
    try {
        scene_from_text(text, "s.json");
    } catch (const Error& e) { return e.what(); }
    return "no error";
}

// A minimal valid scene with `extra` spliced into the top-level object.
std::string scene_with(const std::string& extra) {
    return R"({"fsot_scene": 1, "classes": [{}])" + (extra.empty() ? "" : ", " + extra) + "}";
}

std::string temp_path(const std::string& name) {
    return "/tmp/fsot_scene_file_" + std::to_string(::getpid()) + "_" + name;
}

}  // namespace

TEST_CASE("integer keys are range-checked before they are narrowed") {
    // 2^32 + 2 used to run as 2 (dimension) or 4 (iterations) after a silent cast to int
    CHECK(error_of_text(
              R"({"fsot_scene": 1, "domain": {"dimension": 4294967298}, "classes": [{}]})") ==
          "s.json: scene domain.dimension: 4294967298 is out of range (1 to 8)");
    CHECK(error_of_text(scene_with(R"("optimizer": {"iterations": 4294967300})")) ==
          "s.json: scene optimizer.iterations: 4294967300 is out of range (0 to 1073741824)");
    CHECK(error_of_text(scene_with(R"("optimizer": {"iterations": 18446744073709551615})")) ==
          "s.json: scene optimizer.iterations: 18446744073709551615 is out of range (0 to "
          "1073741824)");
    CHECK(error_of_text(scene_with(R"("optimizer": {"projections": -5})")) ==
          "s.json: scene optimizer.projections: -5 is out of range (1 to 1048576)");
    CHECK(error_of_text(scene_with(R"("optimizer": {"threads": 100000})")) ==
          "s.json: scene optimizer.threads: 100000 is out of range (0 to 256)");
    CHECK(error_of_text(scene_with(R"("optimizer": {"seed": -1})")) ==
          "s.json: scene optimizer.seed: -1 is out of range (0 to 4611686018427387904)");
    CHECK(error_of_text(scene_with(R"("points": {"count": 0})")) ==
          "s.json: scene points.count: 0 is out of range (1 to 2147483648)");
    CHECK(error_of_text(scene_with(R"("points": {"count": 2.5})")) ==
          "s.json: scene points.count: must be an integer (1 to 2147483648)");
    CHECK(error_of_text(scene_with(R"("points": {"spp": 65537})")) ==
          "s.json: scene points.spp: 65537 is out of range (1 to 65536)");
    CHECK(
        error_of_text(
            R"({"fsot_scene": 1, "points": {"coordinate": "pixel", "tile": 4097}, "classes": [{}]})") ==
        "s.json: scene points.tile: 4097 is out of range (0 to 4096)");
    CHECK(
        error_of_text(
            R"({"fsot_scene": 1, "points": {"coordinate": "pixel", "tile": 4}, "classes": [{"function": {"type": "pixel_box", "radius": 65}}]})") ==
        "s.json: scene classes[0].function.radius: 65 is out of range (-1 to 64)");
}

TEST_CASE("the format version is read as an integer whatever its size") {
    CHECK(error_of_text(R"({"fsot_scene": 18446744073709551615, "classes": [{}]})") ==
          "s.json: scene fsot_scene: version 18446744073709551615 is not supported (this build "
          "reads 1)");
    CHECK(error_of_text(R"({"fsot_scene": -1, "classes": [{}]})") ==
          "s.json: scene fsot_scene: version -1 is not supported (this build reads 1)");
    CHECK(error_of_text(R"({"fsot_scene": "1", "classes": [{}]})") ==
          "s.json: scene fsot_scene: must be the integer format version (this build reads 1)");
    CHECK(error_of_text(R"({"classes": [{}]})") ==
          "s.json: scene fsot_scene: missing (the format version, currently 1)");
}

TEST_CASE("numbers beyond a double are refused naming the key, not in the library's words") {
    const std::string e = error_of_text(scene_with(R"("optimizer": {"step_size": 1e400})"));
    CHECK(e ==
          "s.json: optimizer.step_size: number 1e400 is out of range (a double reaches about "
          "1.8e308) "
          "(line 1, column 63)");
    CHECK(error_of_text(R"({"fsot_scene": 1, "classes": [{"weight": 1}, {"weight": -1e999}]})")
              .find("s.json: classes[1].weight: number -1e999 is out of range") == 0);
}

TEST_CASE("duplicate keys, trailing data and a second document are refused") {
    CHECK(error_of_text(R"({"fsot_scene": 1, "classes": [{"weight": 1, "weight": 2}]})") ==
          "s.json: classes[0].weight: duplicate key");
    CHECK(error_of_text(R"({"fsot_scene": 1, "fsot_scene": 1, "classes": [{}]})") ==
          "s.json: fsot_scene: duplicate key");
    CHECK(
        error_of_text(scene_with("") + " x") ==
        "s.json: trailing data after the JSON document (one object per file) (line 1, column 36)");
    CHECK(error_of_text(scene_with("") + "\n" + scene_with("")) ==
          "s.json: trailing data after the JSON document (one object per file) (line 2, column 1)");
    // whitespace after the document is fine
    CHECK(error_of_text(scene_with("") + "\n\n  \n") == "no error");
}

TEST_CASE("syntax errors give the place and the key path in our words") {
    CHECK(error_of_text(R"({"fsot_scene": 1, "classes": [{"weight": 1,}]})") ==
          "s.json: not valid JSON: unexpected '}' in classes[0] (line 1, column 44)");
    CHECK(error_of_text(R"({"fsot_scene": 1, "classes": [)") ==
          "s.json: not valid JSON: unexpected end of file in classes[0] (line 1, column 31)");
    CHECK(error_of_text("") == "s.json: not valid JSON: unexpected end of file (line 1, column 1)");
    CHECK(error_of_text(std::string(R"({"fsot_scene": 1, "name": "a)") + '\0' +
                        R"(b", "classes": [{}]})")
              .find("s.json: not valid JSON: bad string \"a\\x00 (control characters must be "
                    "escaped") == 0);
    CHECK(error_of_text("{\"fsot_scene\": 1, \"name\": \"\xff\", \"classes\": [{}]}")
              .find("s.json: not valid JSON: bad string") == 0);
}

TEST_CASE("deep nesting is refused before it costs stack or time") {
    std::string deep = R"({"fsot_scene": 1, "classes": [{}], "name": )" + std::string(100000, '[');
    CHECK(error_of_text(deep).find("nested deeper than 64 levels") != std::string::npos);
    // mixtures inside mixtures stop at 8 levels
    std::string target = "{}";
    for (int k = 0; k < 10; ++k)
        target = R"({"type": "mixture", "components": [{"target": )" + target + "}]}";
    CHECK(error_of_text(R"({"fsot_scene": 1, "classes": [{"target": )" + target + "}]}")
              .find("mixtures nested deeper than 8 levels") != std::string::npos);
}

TEST_CASE("limits that exist are the limits the messages give") {
    CHECK(error_of_text(scene_with(R"("optimizer": {"step_size": 2e6})")) ==
          "s.json: scene optimizer.step_size: must be in (0, 1e+06]");
    CHECK(error_of_text(scene_with(R"("optimizer": {"step_size": 0})")) ==
          "s.json: scene optimizer.step_size: must be in (0, 1e+06]");
    CHECK(error_of_text(scene_with(R"("optimizer": {"step_size": 1e6})")) ==
          "no error");  // pixel scenes need such steps
    CHECK(
        error_of_text(R"({"fsot_scene": 1, "classes": [{"weight": 1e308}, {"weight": 1e308}]})") ==
        "s.json: scene classes[0].weight: must be in [0, 1e+06]");
    CHECK(
        error_of_text(
            R"({"fsot_scene": 1, "points": {"coordinate": "pixel", "tile": 8, "count": 64}, "classes": [{"function": {"type": "pixel_gaussian_perceptual", "perceptual_sigma": 1000}}]})") ==
        "s.json: scene classes[0].function.perceptual_sigma: must be in (0, 64] pixels");
    CHECK(
        error_of_text(
            R"({"fsot_scene": 1, "points": {"coordinate": "pixel", "tile": 8, "count": 64}, "classes": [{"function": {"type": "pixel_gaussian", "sigma": 65}}]})") ==
        "s.json: scene classes[0].function.sigma: must be in (0, 64] pixels");
    CHECK(
        error_of_text(
            R"({"fsot_scene": 1, "classes": [{"target": {"type": "image", "path": "a.png", "gamma": 1001}}]})") ==
        "s.json: scene classes[0].target.gamma: must be in (0, 1000]");
    CHECK(error_of_text(scene_with(R"("optimizer": {"max_offset_correction": 1e9})")) ==
          "s.json: scene optimizer.max_offset_correction: must be in [1, 1e+06]");
    CHECK(error_of_text(scene_with(R"("optimizer": {"adam_epsilon": 2})")) ==
          "s.json: scene optimizer.adam_epsilon: must be in (0, 1]");
    CHECK(error_of_text(scene_with(R"("optimizer": {"growth": 1.5})")) ==
          "s.json: scene optimizer.growth: must be in [0, 1]");
    std::string many = R"({"fsot_scene": 1, "classes": [{})";
    for (int k = 0; k < 4096; ++k) many += ", {}";
    CHECK(error_of_text(many + "]}") == "s.json: scene classes: 4097 classes, at most 4096");
}

TEST_CASE("scene files that are folders, missing, unreadable or huge are refused before parsing") {
    CHECK_THROWS_WITH(
        load_scene("/nonexistent/scene.json"),
        "cannot read scene file '/nonexistent/scene.json': No such file or directory");
    CHECK_THROWS_WITH(load_scene("/tmp"), "scene file '/tmp' is a folder, not a file");
    const std::string big = temp_path("big.json");
    {
        std::ofstream out(big);
        out << scene_with("");
        out << std::string(kMaxSceneFileBytes, ' ');
    }
    CHECK_THROWS_WITH(load_scene(big),
                      Catch::Matchers::StartsWith("scene file '" + big + "' is " +
                                                  std::to_string(kMaxSceneFileBytes + 34) +
                                                  " bytes; the limit is 16777216"));
    std::remove(big.c_str());
    if (::geteuid() != 0) {  // root reads anything
        const std::string locked = temp_path("locked.json");
        std::ofstream(locked) << scene_with("");
        ::chmod(locked.c_str(), 0);
        CHECK_THROWS_WITH(load_scene(locked),
                          "cannot read scene file '" + locked + "': Permission denied");
        std::remove(locked.c_str());
    }
    const std::string bad = temp_path("bad.json");
    std::ofstream(bad) << "{ not json";
    CHECK_THROWS_WITH(load_scene(bad),
                      bad + ": not valid JSON: unexpected 'not' (line 1, column 3)");
    std::remove(bad.c_str());
}
