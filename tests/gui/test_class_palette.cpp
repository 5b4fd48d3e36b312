// Classes named after a colour are drawn in that colour, and the paper's scenes stay readable:
// the placement preset's seven colours are told apart on the canvas.
#include <cmath>
#include <string>

#include "core/sampling_presets.h"
#include "tests/catch.h"
#include "ui/class_palette.h"

using namespace fsot;

namespace {
double distance(ui::Rgb a, ui::Rgb b) {
    return std::sqrt((a.r - b.r) * (a.r - b.r) + (a.g - b.g) * (a.g - b.g) +
                     (a.b - b.b) * (a.b - b.b));
}
}  // namespace

TEST_CASE("a class named after a colour gets that colour, whatever its index or case",
          "[class_palette]") {
    const ui::Rgb violet = ui::class_color("violet", 6);
    CHECK(violet.b > violet.g);  // violet is not the palette's teal (index 6)
    CHECK(violet.r > violet.g);
    CHECK(distance(ui::class_color("Violet", 0), violet) == 0);
    CHECK(distance(ui::class_color("red", 3), ui::class_color("RED", 5)) == 0);
    // an unnamed class takes the palette by index
    CHECK(distance(ui::class_color("class 1", 1), ui::class_color("other", 1)) == 0);
    CHECK(distance(ui::class_color("class 1", 1), ui::class_color("class 2", 2)) > 0.2);
}

TEST_CASE("the placement preset's seven colours are told apart", "[class_palette]") {
    const Scene s = placement_preset();
    REQUIRE(s.classes.size() >= 7);
    for (std::size_t a = 0; a < s.classes.size(); ++a)
        for (std::size_t b = a + 1; b < s.classes.size(); ++b) {
            INFO(s.classes[a].name << " / " << s.classes[b].name);
            CHECK(distance(ui::class_color(s.classes[a].name, int(a)),
                           ui::class_color(s.classes[b].name, int(b))) > 0.15);
        }
}
