// The label-swap pass (core/label_swaps.h): a move's loss change is exact, swaps never raise the
// loss and leave the union's positions as they were, and a bad labelling of a well-spread set
// comes out with bluer classes.
#include <algorithm>
#include <numeric>

#include "core/analysis/power_spectrum.h"
#include "core/analysis/projected_target.h"
#include "core/analysis/scene_loss.h"
#include "core/analysis/sliced_wasserstein.h"
#include "core/analysis/subset.h"
#include "core/label_swaps.h"
#include "core/neighbour_pairs.h"
#include "core/philox.h"
#include "core/sampling_presets.h"
#include "core/sorted_projections.h"
#include "tests/catch.h"

using namespace fsot;

namespace {

// A jittered 32 x 32 grid (well spread: its points' LFP is low), points in a random order.
PointSet shuffled_jittered_grid(std::uint64_t seed) {
    constexpr int g = 32;
    PointSet grid(g * g, 2);
    Philox rng(seed, 0, 0);
    std::vector<std::size_t> order(g * g);
    std::iota(order.begin(), order.end(), 0);
    for (std::size_t i = order.size() - 1; i > 0; --i)
        std::swap(order[i], order[static_cast<std::size_t>(rng.uniform() * (i + 1)) % (i + 1)]);
    for (int c = 0; c < g * g; ++c) {
        grid.at(order[c], 0) = (c % g + 0.25 + 0.5 * rng.uniform()) / g;
        grid.at(order[c], 1) = (c / g + 0.25 + 0.5 * rng.uniform()) / g;
    }
    return grid;
}

// `colours` index ranges of equal size and their union (placement's classes at 1024 points).
Scene colour_scene(int colours) {
    Scene s = placement_preset();
    s.points.count = 1024;
    s.classes.resize(colours);
    for (int k = 0; k < colours; ++k) {
        std::vector<ControlPoint> steps;
        if (k > 0) steps.push_back({0, 0.5});
        steps.push_back({double(k) / colours, 1});
        if (k + 1 < colours) steps.push_back({double(k + 1) / colours, 0.5});
        s.classes[k].function = ClassFunction::staircase(steps);
    }
    s.validate();
    return s;
}

double colour_lfp(const Scene& s, const PointSet& p, int k) {
    return low_frequency_power(
        power_spectrum(gather(p, select_subset(s, SubsetSpec::subclass(s, k, 0.75)))));
}

std::vector<double> sorted_coords(const PointSet& p) {
    std::vector<double> c = p.coords;
    std::sort(c.begin(), c.end());
    return c;
}

}  // namespace

TEST_CASE("a sorted projection's move cost is the change of its cost", "[label_swaps]") {
    const PointSet points = shuffled_jittered_grid(5);
    std::vector<std::size_t> members;
    for (std::size_t i = 0; i < points.size(); i += 3) members.push_back(i);
    const std::vector<double> directions = stratified_directions(2, 16);
    SortedProjections sorted(members, points, directions, ProjectedTarget::uniform(2));
    std::vector<double> v(16);
    for (std::size_t target : {std::size_t(1), std::size_t(500), std::size_t(1000)}) {
        for (int l = 0; l < 16; ++l)
            v[l] = directions[2 * l] * points.at(target, 0) +
                   directions[2 * l + 1] * points.at(target, 1);
        const double before = sorted.cost();
        const double predicted = sorted.move_cost(members[7], v.data());
        sorted.move(members[7], v.data());
        CHECK(sorted.cost() - before == Approx(predicted).margin(1e-12));
    }
}

TEST_CASE("label swaps lower the loss, keep the union and make a bad labelling bluer",
          "[label_swaps]") {
    for (std::uint64_t seed : {1u, 2u, 3u}) {
        const Scene s = colour_scene(4);
        PointSet points = shuffled_jittered_grid(seed);
        std::vector<ProjectedTarget> targets(4, ProjectedTarget::uniform(2));
        // the pass's own directions are stratified_directions(2, 256); these are others
        SlicedWassersteinOptions other;
        other.directions = 97;
        const double loss_before = scene_sliced_loss(s, points, targets, other);
        std::vector<double> lfp_before;
        for (int k = 0; k < 4; ++k) lfp_before.push_back(colour_lfp(s, points, k));
        const std::vector<double> union_before = sorted_coords(points);

        const LabelSwapReport report = swap_labels(s, points);
        INFO("seed " << seed << ": " << report.swaps << " swaps in " << report.sweeps);
        CHECK(report.swaps > 0);
        CHECK(report.loss_change < 0);
        CHECK(sorted_coords(points) == union_before);
        CHECK(scene_sliced_loss(s, points, targets, other) < loss_before);
        for (int k = 0; k < 4; ++k) {
            // a random quarter of a jittered grid is white (LFP near 0.75); the pass makes it blue
            INFO("colour " << k << ": " << lfp_before[k] << " -> " << colour_lfp(s, points, k));
            CHECK(lfp_before[k] > 0.4);
            CHECK(colour_lfp(s, points, k) < 0.25 * lfp_before[k]);
        }
    }
}

TEST_CASE("label swaps refuse what they cannot do", "[label_swaps]") {
    Scene s = colour_scene(2);
    PointSet points = shuffled_jittered_grid(1);
    s.domain.boundary = Boundary::Toroidal;
    CHECK_THROWS_WITH(swap_labels(s, points), contains_text("bounded domains only"));
    s = colour_scene(2);
    PointSet wrong(10, 2);
    CHECK_THROWS_WITH(swap_labels(s, wrong), contains_text("not the scene's"));
}

TEST_CASE("neighbour pairs hold each point's nearest", "[label_swaps]") {
    const PointSet points = shuffled_jittered_grid(4);
    const auto pairs = neighbour_pairs(points, 4);
    for (std::uint32_t a : {0u, 100u, 777u}) {
        std::uint32_t nearest = a == 0 ? 1 : 0;
        auto d2 = [&](std::uint32_t b) {
            const double x = points.at(a, 0) - points.at(b, 0),
                         y = points.at(a, 1) - points.at(b, 1);
            return x * x + y * y;
        };
        for (std::uint32_t b = 0; b < points.size(); ++b)
            if (b != a && d2(b) < d2(nearest)) nearest = b;
        const std::pair<std::uint32_t, std::uint32_t> pair{std::min(a, nearest),
                                                           std::max(a, nearest)};
        CHECK(std::binary_search(pairs.begin(), pairs.end(), pair));
    }
}
