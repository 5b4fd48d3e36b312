// Generated stippling scenes (core/stipple_scene.h), the CSV class column, and drawings
// (app/render/stipple_drawing.h).
#include <unistd.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "app/render/stipple_drawing.h"
#include "core/error.h"
#include "core/finest_class.h"
#include "core/image.h"
#include "core/optimizer/kept_points.h"
#include "core/optimizer/optimizer_setup.h"
#include "core/point_io.h"
#include "core/stipple_scene.h"
#include "tests/catch.h"

using namespace fsot;

namespace {

std::string temp(const std::string& name) {
    return "/tmp/fsot_stipple_" + std::to_string(::getpid()) + "_" + name;
}

// A 40 x 20 RGB image: left half pure cyan (C = 1), right half 50% grey (K = 0.5).
std::string cyan_and_grey() {
    const int w = 40, h = 20;
    std::vector<unsigned char> px;
    for (int y = 0; y < h; ++y)
        for (int x = 0; x < w; ++x) {
            const bool left = x < w / 2;
            for (int c = 0; c < 3; ++c) px.push_back(left ? (c == 0 ? 0 : 255) : 128);
        }
    const std::string path = temp("cg.ppm");
    write_image_8bit(path, w, h, 3, px);
    return path;
}

StippleSettings settings(const std::string& image, const std::string& colours, std::size_t n) {
    StippleSettings s;
    s.image = image;
    s.colours = parse_stipple_colours(colours);
    s.points = n;
    s.levels = Levels::none();
    return s;
}

}  // namespace

TEST_CASE("a CMYK stippling of a photograph-sized image: its unions' weights stay in range") {
    // 2200 x 1000, the left half cyan, the right half black: each ink sums to 1.1e6 over its
    // half, above the scene's weight limit (1e6: a 6000 x 4000 photograph was refused with
    // 'classes[4].target.components[0].weight: must be in [0, 1e+06]')
    const int w = 2200, h = 1000;
    std::vector<unsigned char> px;
    px.reserve(std::size_t(w) * h * 3);
    for (int y = 0; y < h; ++y)
        for (int x = 0; x < w; ++x)
            for (int c = 0; c < 3; ++c) px.push_back(x < w / 2 ? (c == 0 ? 0 : 255) : 0);
    const std::string path = temp("big.ppm");
    write_image_8bit(path, w, h, 3, px);
    StippleScene st = make_stipple_scene(settings(path, "cmyk", 1000));
    std::remove(path.c_str());
    REQUIRE(st.scene.classes.size() == 3);
    CHECK(st.ink[0] == Approx(1.1e6));
    const auto& mix = st.scene.classes[2].target.components;
    CHECK(mix[0].weight == Approx(0.5));
    CHECK(mix[1].weight == Approx(0.5));
}

TEST_CASE("channel lists: mono, cmyk, rgb and lists of distinct channels") {
    CHECK(parse_stipple_colours("mono").channels.size() == 1);
    CHECK(parse_stipple_colours("mono").channels[0].invert);
    const StippleColours cmyk = parse_stipple_colours("cmyk");
    REQUIRE(cmyk.channels.size() == 4);
    CHECK(cmyk.channels[3].name == "K");
    CHECK(cmyk.paper == Paper::White);
    CHECK(parse_stipple_colours("rgb").paper == Paper::Black);
    CHECK(parse_stipple_colours("k,c").channels[1].channel == ImageChannel::C);
    CHECK_THROWS_WITH(parse_stipple_colours("c,c"), "channel 'c' is listed twice");
    CHECK_THROWS_WITH(parse_stipple_colours("cmy"),
                      "unknown image channel 'cmy' (known: luminance, r, g, b, alpha, c, m, y, k); "
                      "or mono, cmyk, rgb");
}

TEST_CASE(
    "a CMYK stippling: ranges sized by ink, 15 classes, unions follow the ink-weighted mixture") {
    const std::string image = cyan_and_grey();
    // C = 1 on the left half; K = 0.5 on the right half; M = Y = 0 everywhere: dropped
    StippleScene st = make_stipple_scene(settings(image, "cmyk", 3000));
    REQUIRE(st.colours.channels.size() == 2);
    CHECK(st.colours.channels[0].name == "C");
    CHECK(st.colours.channels[1].name == "K");
    CHECK(st.ink[0] == Approx(2 * st.ink[1]).epsilon(0.01));
    const std::size_t b = st.range_begin[1];  // C gets 2/3 of the points (K is 1 - 128/255)
    CHECK(b == Approx(2000).margin(5));
    REQUIRE(st.scene.classes.size() == 3);
    CHECK(st.scene.classes[2].name == "CK");
    CHECK(st.scene.classes[2].target.kind == TargetKind::Mixture);
    // weighted by ink per pixel
    CHECK(st.scene.classes[2].target.components[0].weight == Approx(st.ink[0] / (40 * 20)));
    CHECK(st.scene.classes[2].target.components[1].weight == Approx(st.ink[1] / (40 * 20)));
    const ClassFunction& k = st.scene.classes[1].function;
    CHECK(k(st.scene.index_coordinate(b - 1)) == 0);
    CHECK(k(st.scene.index_coordinate(b)) == 1);
    int dropped = 0;
    for (const auto& n : st.notices) dropped += n.find("has no ink") != std::string::npos;
    CHECK(dropped == 2);
    // the full 15 classes where every ink is present
    Image img;
    img.width = 4;
    img.height = 1;
    img.channels = 3;
    img.pixels = {0.2f, 0.6f, 0.9f, 0.9f, 0.1f, 0.5f, 0.5f, 0.7f, 0.2f, 0.3f, 0.3f, 0.3f};
    std::vector<unsigned char> px;
    for (float v : img.pixels) px.push_back(static_cast<unsigned char>(std::lround(v * 255)));
    const std::string four = temp("four.ppm");
    write_image_8bit(four, 4, 1, 3, px);
    StippleScene full = make_stipple_scene(settings(four, "cmyk", 1000));
    CHECK(full.scene.classes.size() == 15);
    CHECK(full.scene.classes.back().name == "CMYK");
    CHECK(full.scene.classes.back().function.kind == ClassFunctionKind::Box);
    std::remove(image.c_str());
    std::remove(four.c_str());
}

TEST_CASE("eight channels make 255 classes; weights per union order") {
#ifndef FSOT_HAVE_OIIO
    WARN("skipped: an alpha channel needs a PNG, and this build has no OpenImageIO");
    return;
#endif
    // four RGBA pixels in which every channel has some ink
    const std::vector<unsigned char> px = {51,  153, 230, 255, 230, 25, 128, 128,
                                           128, 178, 51,  200, 77,  77, 77,  30};
    const std::string image = temp("rgba.png");
    write_image_8bit(image, 4, 1, 4, px);
    StippleSettings s = settings(image, "luminance,alpha,c,m,y,k,r,g", 2000);
    s.order_weights = {4, 2, 1};
    StippleScene st = make_stipple_scene(s);
    REQUIRE(st.colours.channels.size() == 8);
    CHECK(st.scene.classes.size() == 255);
    CHECK(st.scene.classes[0].weight == 4);    // a single channel
    CHECK(st.scene.classes[8].weight == 2);    // a pair
    CHECK(st.scene.classes[254].weight == 1);  // the union of all: the last weight holds on
    CHECK(st.scene.classes[254].name == "luminance+alpha+C+M+Y+K+R+G");
    CHECK_THROWS_WITH(parse_stipple_colours("luminance,alpha,c,m,y,k,r,g,b"), "at most 8 channels");
    std::remove(image.c_str());
}

TEST_CASE("a stippling scene gives back the settings that make it; other scenes give none") {
    const std::string image = cyan_and_grey();
    for (const char* colours : {"mono", "cmyk", "k,c"}) {
        INFO(colours);
        StippleSettings s = settings(image, colours, 1500);
        s.levels = Levels::fixed(0.1, 0.9);
        s.gamma = 1.5;
        if (std::string(colours) == "k,c") s.order_weights = {3, 1};
        const Scene scene = make_stipple_scene(s).scene;
        const std::optional<StippleSettings> back = stipple_settings_of(scene);
        REQUIRE(back);
        CHECK(back->image == image);
        CHECK(back->points == 1500);
        CHECK(back->levels == s.levels);
        CHECK(back->gamma == 1.5);
        CHECK(back->order_weights == s.order_weights);
        // the same classes again: the channels kept (cmyk: C and K), in the same order
        const Scene again = make_stipple_scene(*back).scene;
        REQUIRE(again.classes.size() == scene.classes.size());
        for (std::size_t t = 0; t < scene.classes.size(); ++t)
            CHECK(again.classes[t].name == scene.classes[t].name);
    }
    CHECK(stipple_colours_spec(parse_stipple_colours("mono")) == "mono");
    CHECK(stipple_colours_spec(parse_stipple_colours("c,m,y,k")) == "cmyk");
    CHECK(stipple_colours_spec(parse_stipple_colours("k,c")) == "k,c");
    Scene plain;
    plain.classes.push_back(ClassSpec{});
    CHECK_FALSE(stipple_settings_of(plain));
    // an image target that is not a stippling's: one class, luminance not inverted
    plain.classes[0].target = TargetSpec::image(image);
    CHECK_FALSE(stipple_settings_of(plain));
    plain.classes[0].target.invert = true;
    CHECK(stipple_settings_of(plain));
    std::remove(image.c_str());
}

TEST_CASE("small inks: every class is matched with the whole set's samples; too few are told") {
    // 50% grey with two pure cyan pixels far apart: C holds 0.5% of the ink
    const int w = 40, h = 20;
    std::vector<unsigned char> px;
    for (int y = 0; y < h; ++y)
        for (int x = 0; x < w; ++x) {
            const bool cyan = y == 10 && (x == 5 || x == 35);
            for (int c = 0; c < 3; ++c) px.push_back(cyan ? (c == 0 ? 0 : 255) : 128);
        }
    const std::string image = temp("specks.ppm");
    write_image_8bit(image, w, h, 3, px);
    const StippleScene st = make_stipple_scene(settings(image, "cmyk", 250));
    REQUIRE(st.colours.channels.size() == 2);
    const OptimizerSettings& o = st.scene.optimizer;
    CHECK(o.min_target_samples == std::lround(o.target_oversampling * 250));
    // every class (C: 1 point, K, CK) gets c n samples: a small ink's target is drawn as finely
    // as the whole set's
    const OptimizerSetup setup = build_optimizer_setup(st.scene, nullptr);
    REQUIRE(setup.classes.size() == 3);
    CHECK(setup.classes[0].most_kept == 1);
    for (const ActiveClass& a : setup.classes) {
        CHECK(a.pool_size == std::size_t(o.min_target_samples));
        CHECK(target_sample_count(a.oversampling, a.most_kept, a.pool_size) == a.pool_size);
    }
    // one point between two specks 0.75 apart: 0.375 |cos| from either, so SW2 x sqrt(1) is
    // 0.375 sqrt(1/2), above the goal, and the generator says so
    CHECK(st.sw2_bound[0] == Approx(0.375 * std::sqrt(0.5)).epsilon(1e-3));
    int told = 0;
    for (const auto& n : st.notices)
        told += n.rfind("channel C: no set of 1 point can draw its density within 0.08", 0) == 0;
    CHECK(told == 1);
    // two points can sit on the specks: no notice
    const StippleScene more = make_stipple_scene(settings(image, "cmyk", 400));
    CHECK(more.range_begin[1] == 2);
    CHECK(more.sw2_bound[0] == Approx(0).margin(1e-3));
    for (const auto& n : more.notices) CHECK(n.find("no set of") == std::string::npos);
    // mono is the whole set: its c m samples unchanged
    const StippleScene mono = make_stipple_scene(settings(image, "mono", 250));
    CHECK(mono.scene.optimizer.min_target_samples == 0);
    std::remove(image.c_str());
}

TEST_CASE("CSV files name each point's finest class; readers skip the column") {
    const std::string image = cyan_and_grey();
    StippleScene st = make_stipple_scene(settings(image, "cmyk", 30));
    PointSet p = white_noise(30, 2, 7);
    const std::vector<int> finest = finest_classes(st.scene);
    CHECK(finest[0] == 0);   // C
    CHECK(finest[29] == 1);  // K, not the union CK
    const std::string csv = temp("classes.csv");
    st.scene.classes[1].name = "K, \"key\"";  // quoted as CSV needs
    write_points(csv, p, st.scene);
    std::ifstream in(csv);
    std::string header, first, last, line;
    std::getline(in, header);
    std::getline(in, first);
    while (std::getline(in, line)) last = line;
    CHECK(header == "index,c,x,y,class");
    CHECK(first.substr(first.size() - 2) == ",C");
    const std::string quoted = ",\"K, \"\"key\"\"\"";
    CHECK(last.substr(last.size() - quoted.size()) == quoted);
    PointSet back = read_points(csv);
    CHECK(back.coords == p.coords);
    std::remove(csv.c_str());
    std::remove(image.c_str());
}

TEST_CASE("the adaptive dot: 0.8 of the hexagonal spacing where the points are densest") {
    // uniform density: n points over the unit square have spacing sqrt(2 / (sqrt(3) n))
    const std::vector<double> flat(100 * 100, 0.5);
    CHECK(adaptive_dot_diameter(flat, 100, 100, 1000) ==
          Approx(0.8 * std::sqrt(2 / (std::sqrt(3.0) * 1000))));
    // a landscape image holds its points in half the area: the spacing shrinks by sqrt(2)
    const std::vector<double> wide(100 * 50, 0.5);
    CHECK(adaptive_dot_diameter(wide, 100, 50, 1000) ==
          Approx(0.8 * std::sqrt(2 / (std::sqrt(3.0) * 2000))));
    // ink on fewer than 1% of the pixels (the 99th percentile is paper): the dots are sized
    // where the ink is, not infinite
    std::vector<double> speck(100 * 100, 0.0);
    speck[5050] = 1.0;
    // all 1000 points in one pixel of side 1/100
    CHECK(adaptive_dot_diameter(speck, 100, 100, 1000) ==
          Approx(0.8 * std::sqrt(2 / (std::sqrt(3.0) * 1000 * 100 * 100))));
}

TEST_CASE("drawings: dots in ink colours at the image's aspect ratio, multiplied on white") {
    if (!can_render_stipples()) {
        WARN("skipped: this build has no cairo");
        return;
    }
    const std::string image = cyan_and_grey();
    StippleScene st = make_stipple_scene(settings(image, "c,y", 4));  // C on the left; Y has no ink
    REQUIRE(st.colours.channels.size() == 1);
    // put a yellow ink in by hand to see the blend: points 0, 1 cyan, 2, 3 yellow
    st.colours.channels.push_back(parse_stipple_colours("y").channels[0]);
    st.range_begin = {0, 2};
    PointSet p(4, 2);
    p.coords = {0.25, 0.25, 0.5,  0.25,
                0.5,  0.25, 0.75, 0.25};  // cyan and yellow overlap at (0.5, 0.25)
    StippleDrawing d = make_stipple_drawing(st, p, 1.0);
    d.dot_diameter = 0.1;
    const std::string png = temp("dots.png"), svg = temp("dots.svg"), pdf = temp("dots.pdf");
    render_stipples(png, d, p, 200);
    render_stipples(svg, d, p);
    render_stipples(pdf, d, p);
#ifdef FSOT_HAVE_OIIO
    Image out = read_image(png);
    CHECK(out.width == 200);
    CHECK(out.height == 100);  // the image is 2:1
    auto rgb = [&](double x, double y) {
        const int col = int(x * 200), row = int(100 - y * 200);
        return std::vector<float>{out.at(col, row, 0), out.at(col, row, 1), out.at(col, row, 2)};
    };
    CHECK(rgb(0.1, 0.4)[0] == 1.0f);    // paper
    CHECK(rgb(0.25, 0.25)[0] < 0.1f);   // cyan: no red
    CHECK(rgb(0.25, 0.25)[2] > 0.8f);   // ... but blue
    const auto green = rgb(0.5, 0.25);  // cyan x yellow = green
    CHECK(green[0] < 0.1f);
    CHECK(green[1] > 0.6f);
    CHECK(green[2] < 0.1f);
    CHECK(rgb(0.75, 0.25)[2] < 0.1f);  // yellow: no blue
#endif
    std::ifstream s(svg), f(pdf);
    std::string a, b;
    std::getline(s, a);
    std::getline(f, b);
    CHECK(a.rfind("<?xml", 0) == 0);
    std::stringstream all;
    all << s.rdbuf();
    const std::string text = all.str();
    CHECK(text.find("mix-blend-mode:multiply") !=
          std::string::npos);  // vector dots, blended as inks
    CHECK(text.find("<image") == std::string::npos);
    std::size_t circles = 0;
    for (auto at = text.find("<circle"); at != std::string::npos; at = text.find("<circle", at + 1))
        ++circles;
    CHECK(circles == 4);
    CHECK(b.rfind("%PDF", 0) == 0);
    for (const auto& x : {png, svg, pdf, image}) std::remove(x.c_str());
}

namespace {

int run_cli(const std::string& args, std::string* err = nullptr) {
    const std::string err_path = temp("cli_err");
    const int raw = std::system(
        (std::string(FSOT_CLI) + " " + args + " 2>" + err_path + " >/dev/null").c_str());
    std::ifstream in(err_path);
    std::stringstream ss;
    ss << in.rdbuf();
    if (err) *err = ss.str();
    std::remove(err_path.c_str());
    return raw;
}

}  // namespace

// The report's lines of classes ("  NAME  m = M  SW2"), in order.
std::vector<std::string> report_lines(const std::string& err) {
    std::vector<std::string> lines;
    std::istringstream in(err);
    for (std::string line; std::getline(in, line);)
        if (line.find(" m = ") != std::string::npos) lines.push_back(line);
    return lines;
}

TEST_CASE("fsot stipple --report measures every class, the same on one thread and on three") {
    const std::string image = cyan_and_grey(), out = temp("report.txt");
    std::string one, three;
    // no iterations: the same points (the density draws) whatever the thread count
    const std::string args =
        "stipple " + image +
        " --colors cmyk --points 300 --iterations 0 --levels none --report -o " + out +
        " --threads ";
    REQUIRE(run_cli(args + "1", &one) == 0);
    REQUIRE(run_cli(args + "3", &three) == 0);
    const std::vector<std::string> lines = report_lines(one);
    CHECK(lines.size() == 3);  // C, K and their union (M and Y have no ink)
    CHECK(lines == report_lines(three));
    std::remove(out.c_str());
}

TEST_CASE(
    "fsot stipple writes points with classes, the density stippled, and refuses bad outputs "
    "first") {
    const std::string image = cyan_and_grey();
    const std::string csv = temp("out.csv"), pfm = temp("density.pfm"), scene = temp("scene.json");
    std::string err;
    REQUIRE(run_cli("stipple " + image +
                        " --colors cmyk --points 300 --iterations 8 --levels none -o " + csv +
                        " --density-out " + pfm + " --scene-out " + scene,
                    &err) == 0);
    INFO(err);
    CHECK(err.find("channel M has no ink in this image: left out") != std::string::npos);
    PointSet p = read_points(csv);
    CHECK(p.size() == 300);
    for (double y : {p.at(0, 1), p.at(299, 1)}) CHECK(y <= 0.5);  // the 2:1 image's rectangle
    // one density file per channel kept: C and K, linear values as stippled
    const std::string c_file = temp("density-C.pfm"), k_file = temp("density-K.pfm");
    Image c = read_image(c_file), k = read_image(k_file);
    CHECK(c.width == 40);
    CHECK(c.at(0, 0, 0) == Approx(1.0));
    CHECK(k.at(39, 19, 0) == Approx(1 - 128.0 / 255).margin(1e-6));
    // the scene file reruns with `fsot run`
    CHECK(run_cli("run " + scene + " --iterations 2 -o " + csv) == 0);
    // bad outputs fail before any work and leave nothing behind
    const std::string bad = temp("bad.xyz");
    CHECK(run_cli("stipple " + image + " -o " + bad, &err) != 0);
    CHECK(err.rfind("fsot: error: -o: " + bad + ": unknown point file extension 'xyz'", 0) == 0);
    CHECK(run_cli("stipple " + image + " --levels 0.8:0.2 -o " + csv, &err) != 0);
    CHECK(err ==
          "fsot: error: --levels: LO:HI needs 0 <= LO < HI (HI may be above 1 for a high dynamic "
          "range image)\n");
    CHECK_FALSE(std::ifstream(bad).good());
    for (const auto& f : {image, csv, c_file, k_file, scene}) std::remove(f.c_str());
}

namespace {

// The <g ...> openings of an SVG drawing (one per ink, with its colour and blend), each followed
// by its circles' count and their radii.
std::vector<std::string> svg_groups(const std::string& path) {
    std::ifstream in(path);
    std::vector<std::string> groups;
    std::string line;
    std::size_t circles = 0;
    std::string radii;
    auto close = [&] {
        if (!groups.empty()) groups.back() += " " + std::to_string(circles) + " circles r " + radii;
        circles = 0;
        radii.clear();
    };
    while (std::getline(in, line)) {
        if (line.rfind("<g ", 0) == 0) {
            close();
            groups.push_back(line);
        } else if (line.rfind("<circle", 0) == 0) {
            ++circles;
            const std::string r = line.substr(line.find(" r=\""));
            if (radii.find(r) == std::string::npos) radii += r;
        }
    }
    close();
    return groups;
}

}  // namespace

TEST_CASE(
    "fsot run draws a stippling scene as fsot stipple does, in its inks; placement options "
    "refused") {
    const std::string image = cyan_and_grey();
    const std::string scene = temp("run-scene.json"), by_stipple = temp("by-stipple.svg"),
                      by_run = temp("by-run.svg");
    std::string err;
    REQUIRE(run_cli("stipple " + image +
                        " --colors cmyk --points 300 --iterations 4 --levels none -q -o " +
                        by_stipple + " --scene-out " + scene,
                    &err) == 0);
    REQUIRE(run_cli("run " + scene + " --iterations 4 --threads 2 -q -o " + by_run, &err) == 0);
    INFO(err);
    const std::vector<std::string> stippled = svg_groups(by_stipple), ran = svg_groups(by_run);
    // C and K (M and Y have no ink): their colours, blended as inks, their share of the points, one
    // dot size
    REQUIRE(stippled.size() == 2);
    CHECK(stippled[0].find("mix-blend-mode:multiply") != std::string::npos);
    CHECK(ran == stippled);
    CHECK(run_cli("run " + scene + " --iterations 1 -q --colour-by coordinate -o " + by_run,
                  &err) != 0);
    CHECK(err ==
          "fsot: error: --colour-by: a stippling scene is drawn in its inks' colours (the option "
          "is for "
          "placements)\n");

    // mono: the shipped scene (its image found from the scene's folder), dots of the ink, of one
    // size
    const std::string mono = temp("mono.svg");
    REQUIRE(run_cli("run " FSOT_SOURCE_DIR
                    "/assets/scenes/stipple-camera.json --points 200 --iterations 1 -q -o " +
                        mono,
                    &err) == 0);
    const std::vector<std::string> black = svg_groups(mono);
    REQUIRE(black.size() == 1);
    const auto ink =
        parse_stipple_colours("mono").channels[0].colour;  // black ink, not a class colour
    char fill[64];
    std::snprintf(fill, sizeof fill,
                  "<g fill=\"#%02x%02x%02x\" style=", int(std::lround(ink[0] * 255)),
                  int(std::lround(ink[1] * 255)), int(std::lround(ink[2] * 255)));
    CHECK(black[0].rfind(std::string(fill) + "\"mix-blend-mode:normal\"> 200 circles r ", 0) == 0);
    CHECK(black[0].find(" r=", black[0].find(" r=") + 1) == std::string::npos);  // one radius
    for (const auto& f : {image, scene, by_stipple, by_run, mono}) std::remove(f.c_str());
}
