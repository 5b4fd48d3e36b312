// The label-swap pass (core/label_swaps.h): a move's loss change is exact, swaps never raise the
// loss and leave the union's positions as they were, and a bad labelling of a well-spread set
// comes out with bluer classes.
#include <algorithm>
#include <cmath>
#include <complex>
#include <numeric>

#include "app/backend/backend.h"
#include "core/analysis/point_measures.h"
#include "core/analysis/power_spectrum.h"
#include "core/analysis/subset.h"
#include "core/label_swapping_optimizer.h"
#include "core/label_swaps.h"
#include "core/low_frequency_sums.h"
#include "core/neighbour_pairs.h"
#include "core/numbers.h"
#include "core/optimizer.h"
#include "core/philox.h"
#include "core/sampling_presets.h"
#include "core/scene_json.h"
#include "tests/catch.h"
#include "tests/gpu_test_support.h"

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

// Colour k of colour_scene() or of the placement preset: class k above its union level.
double colour_lfp(const Scene& s, const PointSet& p, int k) {
    return low_frequency_power(
        power_spectrum(gather(p, select_subset(s, SubsetSpec::subclass(s, k, 0.9)))));
}

double colour_nn(const Scene& s, const PointSet& p, int k) {
    return nearest_neighbour_distance(gather(p, select_subset(s, SubsetSpec::subclass(s, k, 0.9))),
                                      false)
        .min;
}

std::vector<double> sorted_coords(const PointSet& p) {
    std::vector<double> c = p.coords;
    std::sort(c.begin(), c.end());
    return c;
}

}  // namespace

// The tapered power of low_frequency_sums.h from its definition: every grid frequency of the
// window (the whole plane), its periodogram times the taper, averaged in rings round(|k|).
double tapered_power_direct(const PointSet& p, const std::vector<std::size_t>& members) {
    const double m = double(members.size()), limit = LowFrequencySums::kWindow * std::sqrt(m);
    const int r = int(std::floor(limit));
    std::vector<double> ring_sum(r + 2, 0.0), ring_count(r + 2, 0.0);
    for (int ky = -r; ky <= r; ++ky)
        for (int kx = -r; kx <= r; ++kx) {
            const double k = std::hypot(kx, ky);
            if (k == 0 || k >= limit) continue;
            std::complex<double> sum = 0;
            for (std::size_t i : members) {
                const double phase = -2 * kPi * (kx * p.coords[2 * i] + ky * p.coords[2 * i + 1]);
                sum += std::polar(1.0, phase);
            }
            const double t = 1 - (k / limit) * (k / limit);
            ring_sum[std::lround(k)] += t * t * std::norm(sum) / m;
            ring_count[std::lround(k)] += 1;
        }
    double total = 0, rings = 0;
    for (std::size_t q = 0; q < ring_sum.size(); ++q)
        if (ring_count[q] > 0) total += ring_sum[q] / ring_count[q], rings += 1;
    return total / rings;
}

TEST_CASE("low-frequency sums give the tapered power and a move's change exactly",
          "[label_swaps]") {
    const PointSet points = shuffled_jittered_grid(5);
    std::vector<std::size_t> members;
    for (std::size_t i = 0; i < points.size(); i += 3) members.push_back(i);
    const PositionPhasors phasors(points, LowFrequencySums::radius_for(points.size()));
    LowFrequencySums sums(phasors, members);
    CHECK(sums.power() == Approx(tapered_power_direct(points, members)).epsilon(1e-9));
    // member 21 goes to the positions of non-members 1, 500, 1000 in turn
    std::size_t at = members[7];
    for (std::size_t to : {std::size_t(1), std::size_t(500), std::size_t(1000)}) {
        const double before = sums.power();
        const double predicted = sums.move_cost(at, to);
        sums.move(at, to);
        std::replace(members.begin(), members.end(), at, to);
        at = to;
        CHECK(sums.power() - before == Approx(predicted).margin(1e-12));
        CHECK(sums.power() == Approx(tapered_power_direct(points, members)).epsilon(1e-9));
    }
}

TEST_CASE(
    "label swaps keep the union and its classes' nearest pairs, and make a bad labelling "
    "bluer",
    "[label_swaps]") {
    for (std::uint64_t seed : {1u, 2u, 3u}) {
        const Scene s = colour_scene(4);
        PointSet points = shuffled_jittered_grid(seed);
        std::vector<double> lfp_before, nn_before;
        for (int k = 0; k < 4; ++k) {
            lfp_before.push_back(colour_lfp(s, points, k));
            nn_before.push_back(colour_nn(s, points, k));
        }
        const std::vector<double> union_before = sorted_coords(points);

        const LabelSwapReport report = swap_labels(s, points);
        INFO("seed " << seed << ": " << report.swaps << " swaps in " << report.sweeps);
        CHECK(report.swaps > 0);
        CHECK(report.power_after < report.power_before);
        CHECK(sorted_coords(points) == union_before);
        for (int k = 0; k < 4; ++k) {
            // a random quarter of a jittered grid is white (LFP near 0.75); the pass makes it blue
            INFO("colour " << k << ": " << lfp_before[k] << " -> " << colour_lfp(s, points, k));
            CHECK(lfp_before[k] > 0.4);
            CHECK(colour_lfp(s, points, k) < 0.25 * lfp_before[k]);
            CHECK(colour_nn(s, points, k) >= nn_before[k]);
        }
    }
}

TEST_CASE("label swaps refuse what they cannot do", "[label_swaps]") {
    Scene s = colour_scene(2);
    PointSet points = shuffled_jittered_grid(1);
    s.domain.boundary = Boundary::Toroidal;
    CHECK_THROWS_WITH(swap_labels(s, points), contains_text("bounded domains only"));
    s.optimizer.label_swaps = true;
    CHECK_THROWS_WITH(s.validate(), "optimizer.label_swaps: bounded domains only");
    s = colour_scene(2);
    s.classes[1].target = TargetSpec::image("x.png");
    CHECK_THROWS_WITH(swap_labels(s, points), contains_text("uniform targets only"));
    s = colour_scene(2);
    s.points.count = kMaxLabelSwapPoints + 1;
    s.optimizer.label_swaps = true;
    CHECK_THROWS_WITH(s.validate(), contains_text("label_swaps: at most 32768 points"));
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

TEST_CASE("points within a radius are all the points nearer than it", "[label_swaps]") {
    const PointSet points = shuffled_jittered_grid(6);
    const double radius = 0.05;
    const auto within = points_within(points, radius);
    for (std::uint32_t a : {0u, 333u, 1023u}) {
        std::vector<std::uint32_t> expected;
        for (std::uint32_t b = 0; b < points.size(); ++b) {
            const double x = points.at(a, 0) - points.at(b, 0),
                         y = points.at(a, 1) - points.at(b, 1);
            if (b != a && x * x + y * y < radius * radius) expected.push_back(b);
        }
        CHECK(within[a] == expected);
    }
}

TEST_CASE("a scene's label swaps run once its iterations are done, on the same positions",
          "[label_swaps]") {
    Scene s = placement_preset();
    s.points.count = 1024;
    s.optimizer.iterations = 96;
    s.optimizer.projections = 64;
    s.optimizer.threads = 2;
    s.validate();
    auto plain = make_cpu_optimizer(s);
    plain->step(s.optimizer.iterations);
    s.optimizer.label_swaps = true;
    CHECK(scene_from_json(scene_to_json(s), "").optimizer.label_swaps);
    auto swapping = with_label_swaps(make_cpu_optimizer(s), s);
    const auto& report = dynamic_cast<const LabelSwappingOptimizer&>(*swapping).last_swaps();
    swapping->step(s.optimizer.iterations - 1);
    CHECK(report.pairs == 0);  // not yet
    swapping->step(1);
    CHECK(report.swaps > 0);
    CHECK(report.power_after < report.power_before);
    const PointSet a = plain->points(), b = swapping->points();
    CHECK(sorted_coords(a) == sorted_coords(b));
    double worst_before = 0, worst_after = 0;
    for (int k = 0; k < 7; ++k) {
        REQUIRE(select_subset(s, SubsetSpec::subclass(s, k, 0.9)).size() < 150);  // not the union
        worst_before = std::max(worst_before, colour_lfp(s, a, k));
        worst_after = std::max(worst_after, colour_lfp(s, b, k));
    }
    INFO("the colours' worst LFP " << worst_before << " -> " << worst_after);
    CHECK(worst_after < 0.9 * worst_before);
    CHECK(&backend_optimizer(*swapping) != swapping.get());
}

TEST_CASE("gpu: the CUDA backend's points get the scene's label swaps", "[gpu][label_swaps]") {
    FSOT_REQUIRE_GPU_OR_SKIP();
    Scene s = placement_preset();
    s.points.count = 1024;
    s.optimizer.iterations = 96;
    s.optimizer.projections = 64;
    s.optimizer.backend = BackendChoice::Cuda;
    s.optimizer.label_swaps = false;  // the preset swaps by default
    s.validate();
    auto plain = make_optimizer(s);
    REQUIRE(&backend_optimizer(*plain) == plain.get());
    plain->step(s.optimizer.iterations);
    s.optimizer.label_swaps = true;
    auto swapping = make_optimizer(s);
    CHECK(runs_on_gpu(*swapping));
    swapping->step(s.optimizer.iterations);
    const auto& report = dynamic_cast<const LabelSwappingOptimizer&>(*swapping).last_swaps();
    CHECK(report.swaps > 0);
    CHECK(report.power_after < report.power_before);
    // the device's run is deterministic: the same positions, other labels
    CHECK(sorted_coords(swapping->points()) == sorted_coords(plain->points()));
    CHECK(swapping->points().coords != plain->points().coords);
}
