#include <cstdio>

#include "app/studio/scene_document.h"
#include "core/error.h"
#include "core/presets.h"
#include "core/scene_json.h"
#include "tests/catch.h"

using namespace fsot;
using fsot::studio::SceneDocument;

TEST_CASE("scene edits are validated like a scene file and refused edits change nothing") {
    SceneDocument doc(make_preset("two-class"));
    const auto rev = doc.revision();
    Scene bad = doc.scene();
    bad.classes[0].function.points[0].w = 0.4;  // maximum below 1
    REQUIRE_THROWS_AS(doc.apply(bad, "edit"), Error);
    CHECK(doc.revision() == rev);
    CHECK(doc.scene().classes[0].function.points[0].w == 1.0);
    CHECK_FALSE(doc.can_undo());

    Scene good = doc.scene();
    good.classes[1].weight = 2.5;
    doc.apply(good, "weight");
    CHECK(doc.revision() == rev + 1);
    CHECK(doc.scene().classes[1].weight == 2.5);
    CHECK(doc.modified());
}

TEST_CASE("an edit that changes nothing is not recorded") {
    SceneDocument doc(make_preset("two-class"));
    doc.apply(doc.scene(), "nothing");
    CHECK_FALSE(doc.can_undo());
}

TEST_CASE("one drag is one undo entry, and undo and redo walk the history") {
    SceneDocument doc(make_preset("two-class"));
    const Scene original = doc.scene();
    for (double w : {0.45, 0.4, 0.35}) {
        Scene s = doc.scene();
        s.classes[0].function.points[1].w = w;
        doc.apply(s, "move control point", "curve.1");
    }
    Scene s = doc.scene();
    s.classes[0].weight = 3;
    doc.apply(s, "weight", "weight.1");
    CHECK(doc.undo_label() == "weight");
    doc.undo();
    CHECK(doc.scene().classes[0].weight == 1);
    CHECK(doc.scene().classes[0].function.points[1].w == 0.35);
    CHECK(doc.undo_label() == "move control point");
    doc.undo();
    CHECK(scene_to_json(doc.scene()) == scene_to_json(original));
    CHECK_FALSE(doc.can_undo());
    doc.redo();
    CHECK(doc.scene().classes[0].function.points[1].w == 0.35);
    doc.redo();
    CHECK(doc.scene().classes[0].weight == 3);
    CHECK_FALSE(doc.can_redo());
}

TEST_CASE("modified means different from the file: an undone edit is no change, a save clears it") {
    SceneDocument doc(make_preset("two-class"));
    CHECK_FALSE(doc.modified());
    Scene s = doc.scene();
    s.classes[0].weight = 2;
    doc.apply(s, "weight");
    CHECK(doc.modified());
    doc.undo();
    CHECK_FALSE(doc.modified());
    doc.redo();
    CHECK(doc.modified());
    const std::string path = "studio_test_modified.json";
    doc.save(path);
    CHECK_FALSE(doc.modified());  // same revision as before the save: not a cached answer
    doc.undo();
    CHECK(doc.modified());  // now it differs from the file
    std::remove(path.c_str());
}

TEST_CASE("saving writes the CLI's scene format") {
    SceneDocument doc(make_preset("three-class"));
    Scene s = doc.scene();
    s.classes[2].name = "cobalt";
    doc.apply(s, "rename");
    const std::string path = "studio_test_scene.json";
    doc.save(path);
    CHECK_FALSE(doc.modified());
    CHECK(doc.path() == path);
    Scene back = load_scene(path);
    CHECK(back.classes[2].name == "cobalt");
    CHECK(scene_to_json(back) == scene_to_json(doc.scene()));
    std::remove(path.c_str());
}
