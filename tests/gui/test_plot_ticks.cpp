#include <set>

#include "tests/catch.h"
#include "ui/plot_ticks.h"

using namespace fsot::ui;

namespace {

bool labels_distinct(const std::vector<Tick>& ticks) {
    std::set<std::string> seen;
    for (const Tick& t : ticks)
        if (!seen.insert(t.label).second) return false;
    return true;
}

}  // namespace

TEST_CASE("a single iteration after a reset shows 0 to 1, never a negative axis") {
    const AxisRange r = axis_range(0, 0, false, true, true);
    CHECK(r.lo == 0);
    CHECK(r.hi >= 1);
    for (const Tick& t : axis_ticks(r, false, true, 5)) CHECK(t.at >= 0);
}

TEST_CASE("ticks over a narrow iteration range are whole and distinct (not 971 971 971)") {
    AxisRange r = axis_range(971, 971.4, false, true, true);
    CHECK(r.hi - r.lo >= 1);
    auto ticks = axis_ticks(r, false, true, 5);
    REQUIRE(ticks.size() >= 1);
    CHECK(labels_distinct(ticks));
    for (const Tick& t : ticks) CHECK(t.at == std::round(t.at));

    // A non-integer axis over a narrow range gets the decimals it needs.
    ticks = axis_ticks({971.0, 972.0}, false, false, 5);
    REQUIRE(ticks.size() >= 4);
    CHECK(labels_distinct(ticks));
    CHECK(ticks[1].label == "971.2");
}

TEST_CASE("tick labels of very small and very large values stay distinct") {
    CHECK(labels_distinct(axis_ticks({1.2e-6, 1.6e-6}, false, false, 5)));
    CHECK(labels_distinct(axis_ticks({100000, 100400}, false, true, 5)));
    auto decades = axis_ticks({-6, -2}, true, false, 5);
    REQUIRE(decades.size() == 5);
    CHECK(decades[0].label == "1e-06");
    CHECK(decades[4].label == "0.01");
    auto within = axis_ticks({-0.31, 0.5}, true, false, 6);
    CHECK(labels_distinct(within));
    CHECK(within.front().label == "0.5");
}
