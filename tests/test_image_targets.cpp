#include <unistd.h>
#include <utime.h>

#include <algorithm>
#include <cmath>
#include <ctime>
#include <fstream>
#include <utility>
#include <vector>

#include "core/density_image.h"
#include "core/error.h"
#include "core/optimizer.h"
#include "core/scene_json.h"
#include "core/target_distribution.h"
#include "tests/catch.h"

using namespace fsot;

namespace {

// A W x H greyscale PGM whose value is f(x, y) for pixel centres (row 0 at the top).
std::string write_pgm(const std::string& name, int W, int H, double (*f)(double, double)) {
    std::string path = "/tmp/fsot_img_" + std::to_string(::getpid()) + "_" + name + ".pgm";
    std::ofstream out(path, std::ios::binary);
    out << "P5\n" << W << " " << H << "\n255\n";
    for (int r = 0; r < H; ++r)
        for (int c = 0; c < W; ++c)
            out.put(static_cast<char>(std::lround(255 * f((c + 0.5) / W, (r + 0.5) / H))));
    return path;
}

Scene image_scene(const std::string& path, std::size_t n) {
    Scene s;
    s.points.count = n;
    s.classes.push_back(ClassSpec{"ink", 1.0, ClassFunction::box(0, 1), TargetSpec::image(path)});
    s.optimizer.projections = 32;
    s.optimizer.threads = 2;
    s.optimizer.step_size = 1.5;
    return s;
}

}  // namespace

TEST_CASE("zero-density regions: offsets stay finite and points leave the empty half") {
    // right half white (density 1), left half black (density 0)
    std::string path =
        write_pgm("half", 32, 32, [](double x, double) { return x < 0.5 ? 0.0 : 1.0; });
    auto opt = make_cpu_optimizer(image_scene(path, 400));
    opt->step(150);
    PointSet p = opt->points();
    std::size_t left = 0;
    bool finite = true;
    for (std::size_t i = 0; i < p.size(); ++i) {
        finite = finite && std::isfinite(p.at(i, 0)) && std::isfinite(p.at(i, 1));
        left += p.at(i, 0) < 0.49;
    }
    CHECK(finite);
    CHECK(left <= 2);  // white-noise start had ~200 there
    std::remove(path.c_str());
}

TEST_CASE("a linear ramp density puts points in proportion to it") {
    // density 2x on [0,1]: expected mass below x = 0.5 is 1/4
    std::string path = write_pgm("ramp", 64, 8, [](double x, double) { return x; });
    for (bool stratified : {true, false}) {
        Scene s = image_scene(path, 2000);
        s.optimizer.stratified_targets = stratified;
        auto opt = make_cpu_optimizer(s);
        opt->step(100);
        PointSet p = opt->points();
        double below = 0;
        for (std::size_t i = 0; i < p.size(); ++i) below += p.at(i, 0) < 0.5;
        INFO("stratified " << stratified);
        CHECK(below / p.size() == Approx(0.25).margin(0.02));
    }
    std::remove(path.c_str());
}

TEST_CASE("image target errors name the file and the problem") {
    std::string black = write_pgm("black", 4, 4, [](double, double) { return 0.0; });
    Scene s = image_scene(black, 10);
    CHECK_THROWS_WITH(make_cpu_optimizer(s),
                      "classes[0].target.path: image '" + black +
                          "': channel luminance has zero total density: nothing to sample");
    s.classes[0].target.path = "/nonexistent/image.png";
    CHECK_THROWS_WITH(make_cpu_optimizer(s),
                      Catch::Matchers::StartsWith(
                          "classes[0].target.path: cannot read image '/nonexistent/image.png'"));
    std::remove(black.c_str());
}

TEST_CASE("CMYK channels follow the naive conversion") {
    // pixel 0 = (0.2, 0.6, 0.4): K = 0.4, C = 2/3, M = 0, Y = 1/3. Pixel 1 has value 1 in the
    // channel under test, so pixel 0's share of the mass is v / (v + 1).
    struct Case {
        ImageChannel channel;
        float reference[3];
        double value;
    } cases[] = {{ImageChannel::C, {0, 1, 1}, 2.0 / 3.0},
                 {ImageChannel::M, {1, 0, 1}, 0.0},
                 {ImageChannel::Y, {1, 1, 0}, 1.0 / 3.0},
                 {ImageChannel::K, {0, 0, 0}, 0.4},
                 {ImageChannel::G, {0, 1, 0}, 0.6}};
    for (const auto& c : cases) {
        Image img;
        img.width = 2;
        img.height = 1;
        img.channels = 3;
        img.pixels = {0.2f, 0.6f, 0.4f, c.reference[0], c.reference[1], c.reference[2]};
        DensityImage d = make_density_image(img, c.channel, false, 1.0, "test");
        INFO(to_string(c.channel));
        CHECK(d.mass(0, 0) == Approx(c.value / (c.value + 1)).margin(1e-6));
    }
}

TEST_CASE("the example stippling scene loads its image relative to the scene file") {
#ifndef FSOT_HAVE_OIIO
    WARN("skipped: this build has no OpenImageIO to read assets/images/camera.png");
    return;
#endif
    Scene s = load_scene(std::string(FSOT_SOURCE_DIR) + "/assets/scenes/stipple-camera.json");
    s.points.count = 500;
    s.optimizer.projections = 8;
    auto opt = make_cpu_optimizer(s);
    opt->step(3);
    CHECK(opt->points().size() == 500);
}

TEST_CASE("stress: a single bright pixel and huge steps keep every coordinate finite") {
    // all mass in one pixel of 64 x 64: bins of zero length everywhere (gamma at its bound)
    std::string path = write_pgm("dot", 64, 64, [](double x, double y) {
        return (std::fabs(x - 0.5) < 0.01 && std::fabs(y - 0.5) < 0.01) ? 1.0 : 0.0;
    });
    for (Boundary b : {Boundary::Bounded, Boundary::Toroidal})
        for (double step : {1.0, kMaxStepSize}) {
            Scene s = image_scene(path, 300);
            s.domain.boundary = b;
            s.optimizer.step_size = step;
            auto opt = make_cpu_optimizer(s);
            opt->step(40);
            PointSet p = opt->points();
            bool ok = true;
            for (double x : p.coords) ok = ok && std::isfinite(x) && x >= 0 && x <= 1;
            INFO(to_string(b) << ", step " << step);
            CHECK(ok);
            if (step == 1.0 && b == Boundary::Bounded) {
                // and the points gather on the dot
                std::size_t near = 0;
                for (std::size_t i = 0; i < p.size(); ++i)
                    near +=
                        std::fabs(p.at(i, 0) - 0.5) < 0.05 && std::fabs(p.at(i, 1) - 0.5) < 0.05;
                CHECK(near > 270);
            }
        }
    std::remove(path.c_str());
}

TEST_CASE("live edits reuse loaded images until the file or its settings change") {
    std::string path = write_pgm("cached", 8, 8, [](double x, double) { return x; });
    DensityImageCache cache;
    TargetSpec spec = TargetSpec::image(path);
    auto first = TargetDistribution::build(spec, 2, "", "t", &cache).components()[0].image;
    auto again = TargetDistribution::build(spec, 2, "", "t", &cache).components()[0].image;
    CHECK(first == again);  // not read twice
    spec.invert = true;
    auto inverted = TargetDistribution::build(spec, 2, "", "t", &cache).components()[0].image;
    CHECK(inverted != first);
    spec.invert = false;
    // a rewritten file (later modification time) is read again
    write_pgm("cached", 8, 8, [](double, double y) { return y; });
    struct utimbuf later {
        0, ::time(nullptr) + 10
    };
    REQUIRE(::utime(path.c_str(), &later) == 0);
    auto reread = TargetDistribution::build(spec, 2, "", "t", &cache).components()[0].image;
    CHECK(reread != first);
    CHECK(reread->mass(7, 0) < first->mass(7, 0));  // top-right pixel: dense in x, sparse in y
    std::remove(path.c_str());
}

TEST_CASE(
    "image targets keep their aspect ratio: stipples fill the image's rectangle, isotropically") {
    // a uniform 64 x 32 image covers [0,1] x [0,1/2]; a 16 x 48 one [0,1/3] x [0,1]
    struct Case {
        int w, h;
        double ex, ey;
    } cases[] = {{64, 32, 1.0, 0.5}, {16, 48, 1.0 / 3.0, 1.0}};
    for (const Case& c : cases) {
        std::string path = write_pgm("aspect", c.w, c.h, [](double, double) { return 1.0; });
        Scene s = image_scene(path, 600);
        s.optimizer.step_size = 1.0;
        auto opt = make_cpu_optimizer(s);
        opt->step(200);
        PointSet p = opt->points();
        std::size_t outside = 0;
        // second moments of the offsets to each point's 6 nearest neighbours: equal in x and y
        // for isotropic blue noise (and for lattices), in the ratio of the squared aspect for
        // points spread over the square and then drawn at the image's proportions
        double xx = 0, yy = 0;
        for (std::size_t i = 0; i < p.size(); ++i) {
            outside += p.at(i, 0) > c.ex + 0.01 || p.at(i, 1) > c.ey + 0.01;
            std::vector<std::pair<double, std::size_t>> near;
            for (std::size_t j = 0; j < p.size(); ++j) {
                const double dx = p.at(j, 0) - p.at(i, 0), dy = p.at(j, 1) - p.at(i, 1);
                if (j != i) near.push_back({dx * dx + dy * dy, j});
            }
            std::partial_sort(near.begin(), near.begin() + 6, near.end());
            for (int k = 0; k < 6; ++k) {
                const std::size_t j = near[k].second;
                xx += (p.at(j, 0) - p.at(i, 0)) * (p.at(j, 0) - p.at(i, 0));
                yy += (p.at(j, 1) - p.at(i, 1)) * (p.at(j, 1) - p.at(i, 1));
            }
        }
        INFO(c.w << " x " << c.h << ": x/y second moment ratio " << xx / yy);
        CHECK(outside <= 3);
        CHECK(xx / yy > 0.75);
        CHECK(xx / yy < 1.33);
        std::remove(path.c_str());
    }
}
