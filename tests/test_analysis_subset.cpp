#include "core/analysis/subset.h"
#include "core/error.h"
#include "tests/analysis_fixtures.h"
#include "tests/catch.h"

using namespace fsot;

namespace {

std::vector<std::size_t> range(std::size_t begin, std::size_t end) {
    std::vector<std::size_t> out;
    for (std::size_t i = begin; i < end; ++i) out.push_back(i);
    return out;
}

// A 4 x 4 tile, 2 samples per pixel, one box kernel of radius 1.
Scene pixel_scene() {
    Scene s;
    s.points.coordinate = ClassCoordinate::Pixel;
    s.points.tile = 4;
    s.points.spp = 2;
    s.points.count = 32;
    ClassSpec c;
    c.name = "box";
    c.function = ClassFunction::pixel_box(1);
    s.classes.push_back(c);
    s.validate();
    return s;
}

}  // namespace

TEST_CASE("subclasses of a two-class scene select the halves the staircases say") {
    const Scene scene = test::two_halves_scene(1.0 / 3.0);  // red: 1 then 1/3; blue: 1/3 then 1
    const std::size_t n = scene.points.count, half = n / 2;
    CHECK(select_subset(scene, SubsetSpec::subclass(scene, 0, 0.5)) == range(0, half));
    CHECK(select_subset(scene, SubsetSpec::subclass(scene, 0, 1.0 / 3.0)) == range(0, half));
    CHECK(select_subset(scene, SubsetSpec::subclass(scene, 0, 0.0)) == range(0, n));
    CHECK(select_subset(scene, SubsetSpec::subclass(scene, 1, 0.9)) == range(half, n));
    CHECK(select_subset(scene, SubsetSpec::all()) == range(0, n));
    CHECK(select_subset(scene, SubsetSpec::prefix(100)) == range(0, 100));
    CHECK(select_subset(scene, SubsetSpec::index_range(10, 20)) == range(10, 20));
}

TEST_CASE("a pixel-kernel subclass keeps the samples of the pixels around pixel (0, 0)") {
    const Scene scene = pixel_scene();
    // Toroidal offsets within 1 of (0, 0) on a 4-pixel tile: columns and rows 3, 0 and 1.
    std::vector<std::size_t> expect;
    for (std::size_t i = 0; i < 32; ++i) {
        const std::size_t pixel = i / 2, px = pixel % 4, py = pixel / 4;
        if (px != 2 && py != 2) expect.push_back(i);
    }
    CHECK(expect.size() == 18);
    CHECK(select_subset(scene, SubsetSpec::subclass(scene, 0, 0.0)) == expect);
    // A kernel wider than the tile wraps onto itself: radius 2 on a 4-pixel tile keeps the same
    // pixels once each, as the optimizer does (offset 2 would be offset -2 again).
    Scene wide = scene;
    wide.classes[0].function = ClassFunction::pixel_box(2);
    CHECK(select_subset(wide, SubsetSpec::subclass(wide, 0, 0.0)) == expect);
}

TEST_CASE("subsets the scene cannot have are errors") {
    const Scene scene = test::two_halves_scene(1.0 / 3.0);
    CHECK_THROWS_AS(select_subset(scene, SubsetSpec::subclass(scene, 2, 0.0)), Error);
    CHECK_THROWS_AS(select_subset(scene, SubsetSpec::subclass(scene, 0, 1.0)), Error);
    CHECK_THROWS_AS(select_subset(scene, SubsetSpec::prefix(0)), Error);
    CHECK_THROWS_AS(select_subset(scene, SubsetSpec::prefix(scene.points.count + 1)), Error);
    CHECK_THROWS_AS(select_subset(scene, SubsetSpec::index_range(5, 5)), Error);
    CHECK_THROWS_AS(gather(PointSet(3, 2), {0, 3}), Error);
}

TEST_CASE("gather copies the selected points in index order") {
    PointSet p(4, 2);
    for (std::size_t i = 0; i < p.coords.size(); ++i) p.coords[i] = 0.1 * i;
    const PointSet g = gather(p, {1, 3});
    REQUIRE(g.size() == 2);
    CHECK(g.at(0, 0) == p.at(1, 0));
    CHECK(g.at(1, 1) == p.at(3, 1));
}

TEST_CASE("subset labels and command-line forms") {
    const Scene scene = test::two_halves_scene(1.0 / 3.0);
    CHECK(SubsetSpec::all().label() == "all");
    CHECK(SubsetSpec::subclass(scene, 1, 0.5).label() == "class1_blue_z0.5");
    CHECK(SubsetSpec::prefix(256).label() == "prefix_256");
    CHECK(SubsetSpec::index_range(3, 9).label() == "range_3_9");
    CHECK(parse_subclass(scene, "red:0.25").class_index == 0);
    CHECK(parse_subclass(scene, "1:0.25").threshold == 0.25);
    CHECK_THROWS_AS(parse_subclass(scene, "green:0"), Error);
    CHECK_THROWS_AS(parse_subclass(scene, "1"), Error);
    CHECK_THROWS_AS(parse_subclass(scene, "1:x"), Error);
    CHECK(parse_index_range("4:8").end == 8);
    CHECK_THROWS_AS(parse_index_range("4-8"), Error);
}

TEST_CASE("default subsets are the union and each staircase level, without duplicates") {
    const Scene scene = test::two_halves_scene(1.0 / 3.0);
    const auto subsets = default_subsets(scene);
    REQUIRE(subsets.size() == 3);  // red's and blue's supports are the union: left out
    CHECK(subsets[0].label() == "all");
    CHECK(select_subset(scene, subsets[1]) == range(0, 512));
    CHECK(select_subset(scene, subsets[2]) == range(512, 1024));
}
