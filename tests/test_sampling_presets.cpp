// The section 7 presets (core/sampling_presets.h) on reduced runs (1024 points, seconds): healthy
// points and the subsets each preset is for bluer than a bound, and the placement exports
// (drawings through `fsot run -o .svg`, the CSV's class and coordinate columns). Their full
// runs are measured in docs/algorithm.md "Application presets".
#include <unistd.h>

#include <algorithm>
#include <cstdio>
#include <fstream>
#include <sstream>
#include <utility>

#include "core/analysis/power_spectrum.h"
#include "core/analysis/scene_loss.h"
#include "core/analysis/subset.h"
#include "core/label_swapping_optimizer.h"
#include "core/optimizer.h"
#include "core/presets.h"
#include "core/sampling_presets.h"
#include "core/scene_json.h"
#include "tests/catch.h"
#include "tests/cli_run.h"
#include "tests/growth_check.h"
#include "tests/point_set_health.h"

using namespace fsot;
using namespace fsot::test;

namespace {

constexpr std::size_t kPoints = 1024;

PointSet reduced_run(const std::string& preset) {
    Scene s = make_preset(preset);
    s.points.count = kPoints;
    s.optimizer.iterations = 128;
    s.optimizer.projections = 64;
    s.optimizer.threads = 2;
    s.validate();
    auto opt = with_label_swaps(make_cpu_optimizer(s), s);  // the preset's swaps too
    opt->step(s.optimizer.iterations);
    return opt->points();
}

double lfp(const Scene& s, const PointSet& p, const SubsetSpec& subset) {
    return low_frequency_power(power_spectrum(gather(p, select_subset(s, subset))));
}

std::string read_text(const std::string& path) {
    std::ifstream in(path, std::ios::binary);
    std::stringstream ss;
    ss << in.rdbuf();
    return ss.str();
}

std::size_t count_of(const std::string& text, const std::string& what) {
    std::size_t n = 0;
    for (auto at = text.find(what); at != std::string::npos; at = text.find(what, at + 1)) ++n;
    return n;
}

}  // namespace

TEST_CASE("log2 staircase: levels at n / 2^k, drawn in proportion to m^power") {
    const ClassFunction f = log2_staircase(3, 1.0);  // prefixes n/4, n/2, n: shares 1/7, 2/7, 4/7
    REQUIRE(f.points.size() == 3);
    CHECK(f.points[1].c == 0.25);
    CHECK(f.points[2].c == 0.5);
    CHECK(f(0.1) == 1.0);
    CHECK(f(0.3) == Approx(6.0 / 7));
    CHECK(f(0.9) == Approx(4.0 / 7));
    const ClassFunction equal = log2_staircase(4, 0.0);
    CHECK(equal(0.99) == Approx(0.25));
}

TEST_CASE("progressive presets: every prefix the preset is for is blue on a reduced run") {
    // white noise: 1; 128 x 64 iterations reach 0.10 to 0.20 (ramp) and 0.014 to 0.09 (steps)
    const std::pair<const char*, double> presets[] = {{"progressive", 0.3},
                                                      {"progressive-steps", 0.15}};
    for (const auto& [name, bound] : presets) {
        INFO(name);
        const PointSet p = reduced_run(name);
        CHECK(point_set_health(p).healthy(1));
        Scene s = make_preset(name);
        s.points.count = kPoints;
        for (std::size_t k : {kPoints / 16, kPoints / 4, kPoints / 2, kPoints}) {
            INFO("prefix " << k);
            CHECK(lfp(s, p, SubsetSpec::prefix(k)) < bound);
        }
    }
}

// The growth (core/optimizer/threshold_growth.h) is a continuation: the ramp's first points
// settle among themselves before later ones join, and the run ends at a lower ramp loss
// (tests/growth_check.h).
TEST_CASE("subclass growth: a reduced progressive run reaches a lower ramp loss than without") {
    double ratio_sum = 0;
    for (std::uint64_t seed = 1; seed <= test::kGrowthSeeds; ++seed) {
        const test::GrowthLosses l = test::growth_losses(seed, make_cpu_optimizer);
        INFO("seed " << seed << ": loss without growth " << l.without << ", with " << l.with);
        CHECK(l.with < l.without);
        ratio_sum += l.with / l.without;
    }
    INFO("mean ratio with / without growth " << ratio_sum / test::kGrowthSeeds);
    CHECK(ratio_sum / test::kGrowthSeeds < test::kGrowthMeanRatio);
}

TEST_CASE("ramp-split: both sides of a split and the whole set are blue on a reduced run") {
    const PointSet p = reduced_run("ramp-split");
    CHECK(point_set_health(p).healthy(1));
    Scene s = make_preset("ramp-split");
    s.points.count = kPoints;
    for (std::size_t k : {kPoints / 4, kPoints / 2, 3 * kPoints / 4}) {
        INFO("split " << k);
        CHECK(lfp(s, p, SubsetSpec::prefix(k)) < 0.3);
        CHECK(lfp(s, p, SubsetSpec::index_range(k, kPoints)) < 0.3);
    }
    CHECK(lfp(s, p, SubsetSpec::all()) < 0.2);
    // the continuous-attribute placement is the same problem under its own name
    Scene c = make_preset("placement-continuous");
    c.name = s.name;
    c.points.count = kPoints;
    CHECK(scene_to_json(c) == scene_to_json(s));
}

TEST_CASE("placement: each of the 7 colours and their union are blue on a reduced run") {
    const PointSet p = reduced_run("placement");
    CHECK(point_set_health(p).healthy(1));
    Scene s = make_preset("placement");
    REQUIRE(s.classes.size() == 7);
    s.points.count = kPoints;
    for (int t = 0; t < 7; ++t) {
        INFO(s.classes[t].name);
        const SubsetSpec colour = SubsetSpec::subclass(s, t, 0.9);  // above the union level
        CHECK(select_subset(s, colour).size() == Approx(kPoints / 7.0).margin(1));
        CHECK(lfp(s, p, colour) < 0.2);
    }
    CHECK(lfp(s, p, SubsetSpec::all()) < 0.12);  // 0.065 measured; jittered sampling 0.24
}

TEST_CASE("placement exports: drawings by class or coordinate, the CSV's class and c columns") {
    const std::string base = "/tmp/fsot_placement_" + std::to_string(::getpid());
    const std::string run = "run --preset placement --points 350 --iterations 4 --threads 2 -q -o ";
    REQUIRE(run_cli(run + base + ".svg").status == 0);
    const std::string svg = read_text(base + ".svg");
    CHECK(count_of(svg, "<circle") == 350);
    CHECK(count_of(svg, "<g ") == 7);                    // one group per colour
    CHECK(count_of(svg, "mix-blend-mode:normal") == 7);  // objects cover, inks would blend

    REQUIRE(run_cli(run + base + "-c.svg --colour-by coordinate --size-by coordinate").status == 0);
    const std::string ramp = read_text(base + "-c.svg");
    CHECK(count_of(ramp, "<circle") == 350);
    CHECK(count_of(ramp, "<g ") == 32);  // kPlacementRampSteps
    // sized by c: the first point's object is the smallest, the last's the largest
    const auto radius = [&](std::size_t at) {
        return std::stod(ramp.substr(ramp.find(" r=\"", at) + 4));
    };
    CHECK(radius(ramp.find("<circle")) < radius(ramp.rfind("<circle")));

    REQUIRE(run_cli(run + base + ".csv").status == 0);
    const std::string csv = read_text(base + ".csv");
    CHECK(csv.rfind("index,c,x,y,class\n0,", 0) == 0);
    CHECK(count_of(csv, ",red\n") == 50);
    CHECK(count_of(csv, ",violet\n") == 50);

    const CliResult bad = run_cli(run + base + "-bad.svg --colour-by hue");
    CHECK(bad.status != 0);
    CHECK(bad.err.find("--colour-by: 'hue' is not a colouring (class or coordinate)") !=
          std::string::npos);
    CHECK_FALSE(std::ifstream(base + "-bad.svg").good());
    const CliResult tile =
        run_cli("run --preset error-tile-64 --iterations 1 -q -o " + base + "-tile.svg");
    CHECK(tile.status != 0);
    CHECK(tile.err.find("drawings are of index-coordinate scenes") != std::string::npos);
    for (const char* suffix : {".svg", "-c.svg", ".csv"}) std::remove((base + suffix).c_str());
}
