#include "tests/catch.h"

#include "core/presets.h"
#include "core/scene_json.h"

using namespace fsot;

TEST_CASE("presets round-trip through JSON") {
    for (const auto& p : list_presets()) {
#ifndef FSOT_HAVE_OIIO
        if (p.name.find("stipple") != std::string::npos) continue;  // their images are PNG
#endif
        Scene s = make_preset(p.name);
        Scene back = scene_from_json(scene_to_json(s));
        CHECK(scene_to_json(back) == scene_to_json(s));
    }
}
