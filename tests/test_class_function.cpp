#include <cmath>

#include "core/class_members.h"
#include "core/error.h"
#include "core/optimizer/kept_points.h"
#include "core/presets.h"
#include "tests/catch.h"

using namespace fsot;

namespace {
Scene index_scene(std::size_t n, ClassFunction f) {
    Scene s;
    s.points.count = n;
    ClassSpec c;
    c.function = std::move(f);
    s.classes.push_back(c);
    return s;
}
}  // namespace

TEST_CASE("two-class staircases select the union with weight 1/2 and each half with 1/4") {
    Scene s = make_preset("two-class");
    ClassMembers red = build_class_members(s, s.classes[0]);
    REQUIRE(red.index.size() == 1024);
    // The kept set is a prefix: first the red half (w = 1), then the blue half (w = 1/2).
    for (std::size_t r = 0; r < 512; ++r) CHECK(red.index[r] == r);
    // z below 1/2 keeps all points, above keeps the red half: lambda = 1/2 each, so with
    // kappa = 1/2 per class the union gets 1/2 of all draws and each half 1/4.
    int all = 0, half = 0;
    for (int k = 0; k < 3000; ++k) {
        double z = (k + 0.5) / 3000;
        std::size_t m = red.kept_entries(z);
        if (m == 1024)
            ++all;
        else if (m == 512)
            ++half;
        else
            FAIL("unexpected kept size " << m);
    }
    CHECK(all == 1500);
    CHECK(half == 1500);
}

TEST_CASE("a piecewise-linear ramp keeps exactly the points above the threshold") {
    Scene s = index_scene(1000, ClassFunction::linear({{0, 1}, {1, 0}}));
    ClassMembers m = build_class_members(s, s.classes[0]);
    for (double z : {0.0, 0.1, 0.25, 0.5, 0.9, 0.999}) {
        std::size_t expect = 0;
        for (std::size_t i = 0; i < 1000; ++i)
            expect += s.classes[0].function(s.index_coordinate(i)) > z;
        CHECK(m.kept_entries(z) == expect);
        // and they are the lowest indices
        for (std::size_t r = 0; r < m.kept_entries(z); ++r) CHECK(m.index[r] < expect);
    }
}

TEST_CASE("a staircase with zero steps gives a non-contiguous support") {
    // 1 on [0, 0.2), 0 on [0.2, 0.6), 1/2 on [0.6, 0.8), 0 after: two index ranges
    Scene s = index_scene(100, ClassFunction::staircase({{0, 1}, {0.2, 0}, {0.6, 0.5}, {0.8, 0}}));
    ClassMembers m = build_class_members(s, s.classes[0]);
    CHECK(m.index.size() == 40);
    CHECK(m.kept_entries(0.0) == 40);
    CHECK(m.kept_entries(0.5) == 20);
    for (std::uint32_t i : m.index) CHECK(((i < 20) || (i >= 60 && i < 80)));
}

TEST_CASE("smooth curves interpolate monotonically without overshoot") {
    ClassFunction f = ClassFunction::smooth({{0, 0}, {0.3, 0.9}, {0.5, 1}, {1, 1}});
    double prev = -1;
    for (int i = 0; i <= 1000; ++i) {
        double v = f(i / 1000.0);
        CHECK(v >= prev - 1e-12);
        CHECK(v <= 1.0);
        prev = v;
    }
    CHECK(f(0.3) == Approx(0.9));
}

TEST_CASE("pixel kernels: Gaussian weights, ordered offsets, toroidal kept sets") {
    Scene s;
    s.points.coordinate = ClassCoordinate::Pixel;
    s.points.tile = 8;
    s.points.spp = 2;
    s.points.count = 8 * 8 * 2;
    ClassSpec c;
    c.function = ClassFunction::pixel_gaussian(1.0);
    s.classes.push_back(c);
    s.validate();
    ClassMembers m = build_class_members(s, s.classes[0]);
    REQUIRE(m.pixel);
    CHECK(m.instances == 64);
    CHECK(m.dx[0] == 0);
    CHECK(m.dy[0] == 0);
    CHECK(m.weight[0] == 1.0);
    for (std::size_t e = 1; e < m.weight.size(); ++e) CHECK(m.weight[e] <= m.weight[e - 1]);
    // threshold just below exp(-1/2): the pixel and its 4 edge neighbours, 2 samples each
    std::vector<std::uint32_t> scratch;
    KeptSet k = kept_set(m, s.points, std::exp(-0.5) - 1e-9, /*pixel (0,0)*/ 0, scratch);
    REQUIRE(k.size == 10);
    std::vector<std::uint32_t> got(k.index, k.index + k.size);
    std::sort(got.begin(), got.end());
    // pixels (0,0)=0, (1,0)=1, (7,0)=7, (0,1)=8, (0,7)=56; samples 2p, 2p+1
    std::vector<std::uint32_t> expect = {0, 1, 2, 3, 14, 15, 16, 17, 112, 113};
    CHECK(got == expect);
}

TEST_CASE("perceptual kernel is wider than its reconstruction kernel and peaks at 1") {
    ClassFunction r = ClassFunction::pixel_gaussian(1.0);
    ClassFunction p = ClassFunction::pixel_gaussian_perceptual(1.0, 1.5);
    CHECK(p.pixel_weight(0, 0) == Approx(1.0));
    CHECK(p.pixel_weight(2, 0) > r.pixel_weight(2, 0));
    CHECK(p.pixel_radius() > r.pixel_radius());
}

TEST_CASE("the perceptual kernel's separable form is the 2D discrete convolution it stands for") {
    ClassFunction p = ClassFunction::pixel_gaussian_perceptual(1.3, 2.2);
    auto g = [](double r2, double s) { return std::exp(-r2 / (2 * s * s)); };
    const int rp = static_cast<int>(std::ceil(3 * 2.2));
    auto conv = [&](int x, int y) {  // the definition: a sum over the (2 rp + 1)^2 grid
        double s = 0;
        for (int v = -rp; v <= rp; ++v)
            for (int u = -rp; u <= rp; ++u)
                s += g(double(u) * u + double(v) * v, 2.2) *
                     g(double(x - u) * (x - u) + double(y - v) * (y - v), 1.3);
        return s;
    };
    const int r = p.pixel_radius();
    const std::vector<double> table = p.pixel_weights(r + 2);
    const int side = 2 * (r + 2) + 1;
    for (int y = -r - 2; y <= r + 2; ++y)
        for (int x = -r - 2; x <= r + 2; ++x) {
            INFO(x << ", " << y);
            const double expect =
                std::abs(x) > r || std::abs(y) > r ? 0.0 : conv(x, y) / conv(0, 0);
            CHECK(p.pixel_weight(x, y) == Approx(expect).margin(1e-14).epsilon(1e-12));
            CHECK(table[(y + r + 2) * side + (x + r + 2)] ==
                  p.pixel_weight(x, y));  // one value, two paths
        }
    // the other kernels' tables are their weights too
    ClassFunction q = ClassFunction::pixel_gaussian(1.5, 3);
    const std::vector<double> tq = q.pixel_weights(4);
    CHECK(tq[(1 + 4) * 9 + (-2 + 4)] == q.pixel_weight(-2, 1));
    CHECK(tq[0] == 0.0);  // (-4, -4) is outside radius 3
}

TEST_CASE("class function validation names the offending field") {
    auto message = [](const ClassFunction& f) {
        try {
            f.validate("classes[0].function");
        } catch (const Error& e) { return std::string(e.what()); }
        return std::string("no error");
    };
    CHECK(message(ClassFunction::staircase({{0, 0.5}}))
              .find("classes[0].function.points: maximum value is 0.5") == 0);
    CHECK(message(ClassFunction::linear({{0.5, 1}, {0.2, 0}})) ==
          "classes[0].function.points[1].c: control points must have strictly increasing c");
    CHECK(message(ClassFunction::linear({{0, 1.5}})) ==
          "classes[0].function.points[0].w: must be in [0, 1]");
    CHECK(message(ClassFunction::box(0.6, 0.2)).find("classes[0].function.lo") == 0);
    CHECK(message(ClassFunction::pixel_gaussian(-1)) ==
          "classes[0].function.sigma: must be in (0, 64] pixels");
}

TEST_CASE(
    "a class that gives every point one weight keeps every point in index order, listing "
    "none") {
    for (double level : {1.0, 0.25}) {
        Scene s = index_scene(1000, ClassFunction::box(0, 1));
        s.classes[0].function = ClassFunction::staircase({{0, level}});
        ClassMembers m = build_class_members(s, s.classes[0]);
        INFO("level " << level);
        CHECK(m.every_point == 1000);
        CHECK(m.index.empty());  // 12 bytes a point saved (docs/bench.md "Memory")
        CHECK(m.weight.empty());
        CHECK(m.entries() == 1000);
        // the same prefixes as a search over the listed weights
        const std::vector<double> w = m.listed_weight();
        const std::vector<std::uint32_t> index = m.listed_index();
        REQUIRE(w.size() == 1000);
        REQUIRE(index.size() == 1000);
        for (double z : {0.0, 0.2, level - 1e-12, level, 0.999})
            CHECK(m.kept_entries(z) == kept_entry_count(w.data(), w.size(), z));
        std::vector<std::uint32_t> scratch;
        KeptSet k = kept_set(m, s.points, 0.0, 0, scratch);
        REQUIRE(k.size == 1000);
        for (std::size_t r = 0; r < k.size; ++r) CHECK(k.point(r) == index[r]);
        CHECK(index[999] == 999);
    }
    // some points with another weight: listed
    Scene s = index_scene(1000, ClassFunction::staircase({{0, 1}, {0.99, 0.5}}));
    ClassMembers m = build_class_members(s, s.classes[0]);
    CHECK(m.every_point == 0);
    CHECK(m.index.size() == 1000);
}
