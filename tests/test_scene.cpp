#include "tests/catch.h"

#include "core/presets.h"
#include "core/scene_json.h"

using namespace fsot;

TEST_CASE("presets round-trip through JSON") {
    for (const auto& p : list_presets()) {
        Scene s = make_preset(p.name);
        Scene back = scene_from_json(scene_to_json(s));
        CHECK(scene_to_json(back) == scene_to_json(s));
    }
}
