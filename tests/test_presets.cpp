// The built-in presets: every one is a valid scene that round-trips through its scene file,
// `fsot presets --show NAME` prints exactly that file, and assets/scenes/NAME.json is the same
// text (so the built-in and the shipped scene cannot drift apart).
#include <unistd.h>

#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <sstream>

#include "core/error.h"
#include "core/presets.h"
#include "core/scene_json.h"
#include "tests/catch.h"

using namespace fsot;

namespace {

std::string read_text(const std::string& path) {
    std::ifstream in(path, std::ios::binary);
    std::stringstream ss;
    ss << in.rdbuf();
    return ss.str();
}

}  // namespace

TEST_CASE("every preset round-trips through its scene text, which assets/scenes ships") {
    for (const Preset& p : list_presets()) {
        INFO(p.name);
        const Scene s = make_preset(p.name);
        const std::string text = scene_text(s);
        const Scene back = scene_from_text(text, p.name);
        CHECK(scene_to_json(back) == scene_to_json(s));
        CHECK(read_text(std::string(FSOT_SOURCE_DIR) + "/assets/scenes/" + p.name + ".json") ==
              text);
    }
}

TEST_CASE("fsot presets --show prints the preset's scene; an unknown name is one clear error") {
    const std::string out = "/tmp/fsot_presets_" + std::to_string(::getpid());
    REQUIRE(std::system((std::string(FSOT_CLI) + " presets --show two-class > " + out).c_str()) ==
            0);
    CHECK(read_text(out) == scene_text(make_preset("two-class")));
    const int status = std::system(
        (std::string(FSOT_CLI) + " presets --show nope > " + out + " 2> " + out + ".err").c_str());
    CHECK(status != 0);
    CHECK(read_text(out + ".err")
              .rfind("fsot: error: unknown preset 'nope' (known: blue-noise, two-class", 0) == 0);
    std::remove(out.c_str());
    std::remove((out + ".err").c_str());
}
