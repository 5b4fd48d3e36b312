// Tone of image targets (core/tone.h): levels, auto levels, auto gamma, and the reading
// measure (core/analysis/tone_reading.h).
#include <cmath>
#include <ctime>

#include "core/analysis/tone_reading.h"
#include "core/density_image.h"
#include "core/error.h"
#include "core/scene_json.h"
#include "core/tone.h"
#include "tests/catch.h"

using namespace fsot;

namespace {

// A grey W x H image whose value is lo + (hi - lo) * (column + 0.5) / W.
Image ramp(int w, int h, double lo, double hi) {
    Image img;
    img.width = w;
    img.height = h;
    img.channels = 1;
    for (int y = 0; y < h; ++y)
        for (int x = 0; x < w; ++x) img.pixels.push_back(float(lo + (hi - lo) * (x + 0.5) / w));
    return img;
}

TargetSpec stipple_spec(Levels levels, bool auto_gamma, double gamma = 1.0) {
    TargetSpec t = TargetSpec::image("x", ImageChannel::Luminance, true, gamma);
    t.levels = levels;
    t.auto_gamma = auto_gamma;
    return t;
}

}  // namespace

TEST_CASE("fixed levels map the black point to 0 and the white point to 1, clamped") {
    Image img = ramp(100, 1, 0.0, 1.0);
    ToneDensity d = tone_density(img, stipple_spec(Levels::fixed(0.25, 0.75), false), "ramp");
    // density = 1 - clamp((v - 0.25) / 0.5)
    CHECK(d.values[10] == Approx(1.0));                       // v = 0.105: below black
    CHECK(d.values[50] == Approx(1 - (0.505 - 0.25) / 0.5));  // mid
    CHECK(d.values[90] == Approx(0.0));                       // v = 0.905: above white
}

TEST_CASE("a high dynamic range image: auto levels span its range, values above 1 are not white") {
    // luminance 0.5 to 8 left to right (an EXR), one channel
    const Image hdr = ramp(1000, 3, 0.5, 8.0);
    const ToneReport t = resolve_levels(hdr, Levels::automatic());
    CHECK(t.black == Approx(0.575).epsilon(0.01));
    CHECK(t.white == Approx(7.925).epsilon(0.01));  // was clamped to 1: everything above white
    const ToneDensity d = tone_density(hdr, stipple_spec(Levels::automatic(), false), "hdr.exr");
    // dark (dense) on the left, light on the right, and no two tenths alike
    CHECK(d.values[0] == Approx(1.0));
    CHECK(d.values[999] == Approx(0.0));
    CHECK(d.values[300] > d.values[600]);
    CHECK(d.values[600] > d.values[900]);
    // fixed levels above 1 too
    const ToneDensity f = tone_density(hdr, stipple_spec(Levels::fixed(0, 8), false), "hdr.exr");
    CHECK(f.values[999] == Approx(1 - (0.5 + 7.5 * 0.9995) / 8).margin(1e-6));
    // without levels an ink cannot be 1 - 8: the value, the pixel and the remedy, in one line
    CHECK_THROWS_WITH(tone_density(hdr, stipple_spec(Levels::none(), false), "hdr.exr"),
                      "image 'hdr.exr': pixel (67, 0) has value 1.006, above 1 (a high dynamic "
                      "range image): levels auto or black and white points map it to ink");
    CHECK_THROWS_WITH(tone_density(hdr, TargetSpec::image("x", ImageChannel::K, false, 1), "e"),
                      contains_text("has value 1.006, above 1"));
}

TEST_CASE("auto levels take the 1st and 99th luminance percentiles; flat images are left alone") {
    ToneReport t = resolve_levels(ramp(1000, 3, 0.3, 0.7), Levels::automatic());
    CHECK(t.auto_levels);
    CHECK_FALSE(t.levels_skipped);
    CHECK(t.black == Approx(0.304).margin(0.001));
    CHECK(t.white == Approx(0.696).margin(0.001));
    ToneReport flat = resolve_levels(ramp(100, 3, 0.5, 0.5 + 1.0 / 255), Levels::automatic());
    CHECK(flat.levels_skipped);
    CHECK(flat.black == 0);
    CHECK(flat.white == 1);
    // colour images: luminance percentiles, applied to every colour channel alike
    Image rgb;
    rgb.width = 200;
    rgb.height = 1;
    rgb.channels = 3;
    for (int x = 0; x < 200; ++x)
        for (float v : {0.2f + 0.002f * x, 0.4f, 0.5f}) rgb.pixels.push_back(v);
    ToneReport c = resolve_levels(rgb, Levels::automatic());
    CHECK(c.black ==
          Approx(0.2126 * 0.2 + 0.7152 * 0.4 + 0.0722 * 0.5 + 0.2126 * 0.002 * 2).margin(1e-4));
}

TEST_CASE("auto gamma reaches the tenth contrast on flat images and leaves contrasty ones alone") {
    // darkness 0.3 to 0.7 everywhere: the densest tenth is only about 2x the sparsest
    Image flat = ramp(500, 2, 0.3, 0.7);
    ToneDensity plain = tone_density(flat, stipple_spec(Levels::none(), false), "flat");
    CHECK(plain.report.contrast < 3);
    ToneDensity tuned = tone_density(flat, stipple_spec(Levels::none(), true), "flat");
    CHECK(tuned.report.auto_gamma);
    CHECK(tuned.report.gamma > 1.5);
    CHECK(tuned.report.contrast == Approx(kAutoGammaContrast).epsilon(1e-6));
    // levels first: the stretched ramp reads without a gamma above 1
    ToneDensity leveled = tone_density(flat, stipple_spec(Levels::automatic(), true), "flat");
    CHECK(leveled.report.gamma == 1.0);
    CHECK(leveled.report.contrast >= kAutoGammaContrast);
    // a nearly uniform field cannot reach it: gamma stops at its bound
    ToneDensity grey =
        tone_density(ramp(100, 2, 0.49, 0.51), stipple_spec(Levels::none(), true), "grey");
    CHECK(grey.report.gamma == kMaxAutoGamma);
    // an explicit gamma is kept
    CHECK(tone_density(flat, stipple_spec(Levels::none(), false, 2.5), "flat").report.gamma == 2.5);
}

TEST_CASE("levels and auto gamma round-trip through scene files and are validated") {
    const char* text =
        R"({"fsot_scene": 1, "classes": [{"target": {"type": "image", "path": "a.png",
        "invert": true, "levels": [0.1, 0.8], "gamma": "auto"}}, {"target": {"type": "image",
        "path": "a.png", "levels": "auto"}}]})";
    Scene s = scene_from_json(nlohmann::json::parse(text), "");
    CHECK(s.classes[0].target.levels == Levels::fixed(0.1, 0.8));
    CHECK(s.classes[0].target.auto_gamma);
    CHECK(s.classes[1].target.levels == Levels::automatic());
    CHECK_FALSE(s.classes[1].target.auto_gamma);
    Scene back = scene_from_json(scene_to_json(s), "");
    CHECK(back.classes[0].target.levels == Levels::fixed(0.1, 0.8));
    CHECK(back.classes[0].target.auto_gamma);
    CHECK(back.classes[1].target.levels == Levels::automatic());
    s.classes[0].target.levels = Levels::fixed(0.8, 0.1);
    CHECK_THROWS_WITH(
        s.validate(),
        "classes[0].target.levels: black and white points need 0 <= black < white (white may be "
        "above 1 for a high dynamic range image)");
    s.classes[0].target.levels = Levels::fixed(0, 4);  // an EXR's range
    CHECK_NOTHROW(s.validate());
    auto bad = nlohmann::json::parse(text);
    bad["classes"][0]["target"]["levels"] = "some";
    CHECK_THROWS_WITH(
        scene_from_json(bad, ""),
        "scene classes[0].target.levels: must be \"none\", \"auto\" or [black, white]");
}

TEST_CASE(
    "tone reading: point density of the darkest tenth over the lightest, in the image's "
    "rectangle") {
    Image img = ramp(20, 10, 0.0, 1.0);  // landscape: the image covers [0,1] x [0,0.5]
    PointSet p(0, 2);
    auto add = [&](double x, double y) { p.coords.insert(p.coords.end(), {x, y}); };
    // the darkest tenth is columns 0 and 1 (x < 0.1), the lightest columns 18 and 19
    for (int i = 0; i < 30; ++i) add(0.05, 0.01 + 0.016 * i);
    for (int i = 0; i < 3; ++i) add(0.95, 0.1 + 0.1 * i);
    add(0.5, 0.8);   // above the image: counted nowhere
    add(0.95, 0.7);  // likewise
    ToneReading r = tone_reading(img, p);
    CHECK(r.dark_density == Approx(30.0 / 20));
    CHECK(r.light_density == Approx(3.0 / 20));
    CHECK(r.ratio() == Approx(10.0));
    CHECK_FALSE(r.flat);
    // one pixel (or a flat image): its darkest tenth is its lightest, and there is no reading
    PointSet one(1, 2);
    one.coords = {0.5, 0.5};
    CHECK(tone_reading(ramp(1, 1, 0.5, 0.5), one).flat);
    CHECK(tone_reading(ramp(30, 20, 0.2, 0.2), one).flat);
    // what fsot stipple prints: a number, no reading, or an empty lightest tenth (was "infx")
    CHECK(r.describe() ==
          "the darkest tenth of the image has 10.0x the point density of its "
          "lightest");
    CHECK(tone_reading(ramp(1, 1, 0.5, 0.5), one).describe() ==
          "no reading (the image's darkest tenth is no darker than its lightest)");
    ToneReading empty_light{1.5, 0.0};
    CHECK(empty_light.describe() ==
          "the lightest tenth of the image has no points, the darkest 1.5 per pixel");
}

TEST_CASE("transparent pixels are paper: white for inks, black for lights") {
    // RGBA as OpenImageIO gives it (colour premultiplied by alpha): the left half dark grey and
    // opaque, the right half transparent, with black stored under it
    Image img;
    img.width = 10;
    img.height = 4;
    img.channels = 4;
    for (int y = 0; y < 4; ++y)
        for (int x = 0; x < 10; ++x) {
            const float a = x < 5 ? 1.0f : 0.0f;
            img.pixels.insert(img.pixels.end(), {0.25f * a, 0.25f * a, 0.25f * a, a});
        }
    const ToneDensity mono = tone_density(img, stipple_spec(Levels::none(), false), "rgba");
    CHECK(mono.values[2] == Approx(0.75));  // 1 - 0.25
    CHECK(mono.values[7] == 0.0);           // paper, not the darkest ink
    for (ImageChannel ink : {ImageChannel::C, ImageChannel::K}) {
        const ToneDensity d = tone_density(img, TargetSpec::image("x", ink, false, 1), "rgba");
        CHECK(d.values[7] == 0.0);
    }
    CHECK(tone_density(img, TargetSpec::image("x", ImageChannel::K, false, 1), "rgba").values[2] ==
          Approx(0.75));
    // a light on black: transparent is black, no light (the premultiplied value as read)
    const ToneDensity red =
        tone_density(img, TargetSpec::image("x", ImageChannel::R, false, 1), "rgba");
    CHECK(red.values[2] == Approx(0.25));
    CHECK(red.values[7] == 0.0);
    // alpha itself is coverage
    const ToneDensity alpha =
        tone_density(img, TargetSpec::image("x", ImageChannel::Alpha, false, 1), "rgba");
    CHECK(alpha.values[2] == 1.0);
    CHECK(alpha.values[7] == 0.0);
    // auto levels see the paper too: the opaque grey is the image's black point
    const ToneDensity leveled = tone_density(img, stipple_spec(Levels::automatic(), false), "rgba");
    CHECK(leveled.report.black == Approx(0.25));
    CHECK(leveled.report.white == Approx(1.0));
    // grey + alpha likewise
    Image ga;
    ga.width = 2;
    ga.height = 1;
    ga.channels = 2;
    ga.pixels = {0.5f, 1.0f, 0.0f, 0.0f};
    const ToneDensity g = tone_density(ga, stipple_spec(Levels::none(), false), "ga");
    CHECK(g.values[0] == Approx(0.5));
    CHECK(g.values[1] == 0.0);
}

TEST_CASE("auto gamma for a point count: small light details need more gamma than the pixels say") {
    // a smooth ramp looks the same at any point spacing
    Image flat = ramp(200, 100, 0.3, 0.7);
    ToneDensity d = tone_density(flat, stipple_spec(Levels::none(), false), "flat");
    const double pixels = choose_gamma(d.values);
    CHECK(choose_gamma_for_points(d.values, 200, 100, 4096) == Approx(pixels).epsilon(0.05));
    // light 3 x 3 specks every 6 pixels in a dark field: 400 dots (6 px apart) cannot leave them
    // empty
    std::vector<double> specks(120 * 120, 0.9);
    for (int y = 0; y < 120; ++y)
        for (int x = 0; x < 120; ++x)
            if (y % 6 < 3 && x % 6 < 3) specks[std::size_t(y) * 120 + x] = 0.05;
    CHECK(choose_gamma(specks) == 1.0);  // the pixels alone: 18x already
    CHECK(choose_gamma_for_points(specks, 120, 120, 400) == kMaxAutoGamma);  // nothing reaches 10x
    CHECK(choose_gamma_for_points(specks, 120, 120, 1 << 20) == 1.0);        // a dot per pixel does
}

TEST_CASE("auto gamma for a photograph of 24 megapixels: the same as at a lower resolution, fast") {
    // a 750 x 500 picture (a ramp from 0.3 to 0.7 with bands 6 pixels wide, finer than the
    // dots' 9.6 pixels) and the same picture 8 times larger, 6000 x 4000, as a camera saves it
    const int w = 750, h = 500, f = 8;
    auto density = [](int x, int y) { return 0.3 + 0.4 * x / 750.0 + (y % 12 < 6 ? 0.1 : 0.0); };
    std::vector<double> small(std::size_t(w) * h), large(std::size_t(w) * h * f * f);
    for (int y = 0; y < h; ++y)
        for (int x = 0; x < w; ++x) small[std::size_t(y) * w + x] = density(x, y);
    for (int y = 0; y < h * f; ++y)
        for (int x = 0; x < w * f; ++x)
            large[std::size_t(y) * w * f + x] = small[std::size_t(y / f) * w + x / f];
    const double at_small = choose_gamma_for_points(small, w, h, 4096);
    const std::clock_t start = std::clock();
    const double at_large = choose_gamma_for_points(large, w * f, h * f, 4096);
    const double cpu = double(std::clock() - start) / CLOCKS_PER_SEC;
    CHECK(at_small > 1.5);
    CHECK(at_small < kMaxAutoGamma);
    CHECK(at_large == Approx(at_small).epsilon(0.03));
    // was 17 s of CPU (26 passes over 24 million pixels); now about a tenth of it
    CHECK(cpu < 6.0);
}
