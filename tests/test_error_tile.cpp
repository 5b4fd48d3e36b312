// Error tiles: the error-image measure, the presets, and the exports renderers take.
#include <unistd.h>

#include <cmath>
#include <complex>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <sstream>

#include "core/analysis/error_tile.h"
#include "core/analysis/image_spectrum.h"
#include "core/class_members.h"
#include "core/error.h"
#include "core/error_tile_presets.h"
#include "core/image.h"
#include "core/numbers.h"
#include "core/optimizer.h"
#include "core/point_io.h"
#include "core/presets.h"
#include "core/scene_json.h"
#include "core/tile_export.h"
#include "tests/catch.h"

using namespace fsot;

namespace {

// A small tile scene: T x T pixels, the default kernel, short run.
Scene small_tile(int tile, Boundary boundary, int spp = 1, int dim = 2) {
    Scene s = make_preset("error-tile-64");
    s.domain.boundary = boundary;
    s.domain.dim = dim;
    s.points.tile = tile;
    s.points.spp = spp;
    s.points.count = std::size_t(tile) * tile * spp;
    s.optimizer.projections = tile * tile / 2;
    s.optimizer.threads = 1;
    s.validate();
    return s;
}

PointSet optimise(const Scene& s, int iterations) {
    auto opt = make_cpu_optimizer(s);
    opt->step(iterations);
    return opt->points();
}

std::string temp_path(const std::string& name) {
    return "/tmp/fsot_tile_" + std::to_string(::getpid()) + "_" + name;
}

}  // namespace

TEST_CASE("image periodogram: FFT and direct DFT agree with the definition") {
    for (int T : {8, 6}) {  // radix-2 and the direct transform
        std::vector<double> image(T * T);
        for (int k = 0; k < T * T; ++k) image[k] = std::sin(1.7 * k) + 0.3 * std::cos(0.4 * k * k);
        const std::vector<double> p = image_periodogram(image, T);
        for (int ky = 0; ky < T; ++ky)
            for (int kx = 0; kx < T; ++kx) {
                std::complex<double> sum = 0;
                for (int y = 0; y < T; ++y)
                    for (int x = 0; x < T; ++x)
                        sum += image[y * T + x] *
                               std::polar(1.0, -2 * kPi * double(kx * x + ky * y) / T);
                INFO("T " << T << " k " << kx << "," << ky);
                CHECK(p[ky * T + kx] == Approx(std::norm(sum) / (T * T)).margin(1e-12));
            }
    }
}

TEST_CASE("error tile: a white-noise tile measures 1, an optimised one far less") {
    Scene s = small_tile(32, Boundary::Bounded);
    ErrorTileOptions o;
    o.integrands = 64;
    double white = 0;
    for (unsigned seed : {1u, 2u, 3u})
        white +=
            error_tile_quality(s, white_noise(s.points.count, 2, seed), o).low_frequency_power / 3;
    CHECK(white == Approx(1.0).margin(0.2));
    const ErrorTileQuality q = error_tile_quality(s, optimise(s, 300), o);
    CHECK(q.low_frequency_power < 0.25);
    CHECK(q.perceived_rms < 0.7);
    CHECK(q.spectrum.size() == 32u * 32u);
}

TEST_CASE(
    "error tile: a toroidal sample domain does worse on the cube's integrands (the 0.24 plateau)") {
    ErrorTileOptions o;
    o.integrands = 64;
    Scene bounded = small_tile(32, Boundary::Bounded), torus = small_tile(32, Boundary::Toroidal);
    torus.optimizer.offset_scale = bounded.optimizer.offset_scale;
    const double b = error_tile_quality(bounded, optimise(bounded, 300), o).low_frequency_power;
    const double t = error_tile_quality(bounded, optimise(torus, 300), o).low_frequency_power;
    CHECK(t > 1.5 * b);
}

TEST_CASE(
    "error tile: the perceived error of white noise matches its closed form for every kernel") {
    for (const char* name : {"error-tile-64-4spp-box", "error-tile-64-gaussian",
                             "error-tile-64-gaussian-perceptual"}) {
        Scene s = make_preset(name);
        s.points.tile = 16;
        s.points.count = std::size_t(16) * 16 * s.points.spp;
        ErrorTileOptions o;
        o.integrands = 64;
        double rms = 0;
        for (unsigned seed : {1u, 2u, 3u, 4u})
            rms += error_tile_quality(s, white_noise(s.points.count, 2, seed), o).perceived_rms / 4;
        INFO(name);
        CHECK(rms == Approx(1.0).margin(0.15));
    }
}

TEST_CASE("error tile: refuses scenes without pixel coordinates and mismatched points") {
    Scene s = make_preset("two-class");
    CHECK_THROWS_WITH(
        error_tile_quality(s, white_noise(s.points.count, 2, 1)),
        "error tile: the scene has no pixel coordinates (points.coordinate \"pixel\")");
    Scene t = make_preset("error-tile-64");
    CHECK_THROWS_WITH(error_tile_quality(t, white_noise(10, 2, 1)),
                      "error tile: 10 points of dimension 2, the scene has 4096 of dimension 2");
}

TEST_CASE(
    "error-tile presets: every variant is a valid scene; the assets are the built-in presets") {
    const std::vector<std::string> names = error_tile_variants();
    CHECK(names.size() == 2 * 2 * 2 * 4 - 4);  // no box kernel at 1 spp
    for (const std::string& name : names) {
        INFO(name);
        const Scene s = make_preset(name);
        CHECK(s.name == name);
        CHECK(s.domain.boundary == Boundary::Bounded);
        CHECK(s.points.count == std::size_t(s.points.tile) * s.points.tile * s.points.spp);
    }
    CHECK_THROWS_WITH(make_preset("error-tile-64-box"),
                      contains_text("box reconstruction at 1 sample per pixel"));
    CHECK_THROWS_WITH(make_preset("error-tile-96"),
                      contains_text("unknown preset 'error-tile-96'"));
    for (const char* name : {"error-tile-64", "error-tile-128"}) {
        INFO(name);
        const Scene asset =
            load_scene(std::string(FSOT_SOURCE_DIR) + "/assets/scenes/" + name + ".json");
        CHECK(scene_to_json(asset) == scene_to_json(make_preset(name)));
    }
}

TEST_CASE("pixel classes: the offset factor is the closed form of the kernel") {
    // A 3 x 3 box kernel: W = 9 pixels, every kept set holds those 9, a point is kept with
    // probability 9 / T^2 and then has m / n = 9 / T^2.
    const std::vector<double> box(9, 1.0);
    CHECK(pixel_offset_factor(box, 64, OffsetScale::Unit) == Approx(64.0 * 64 / 9));
    CHECK(pixel_offset_factor(box, 64, OffsetScale::KeptFraction) ==
          Approx(std::pow(64.0, 4) / 81));
    // Weights 1 and 0.5: k = 1 on (0.5, 1), 2 on (0, 0.5); E[k | kept] = (1 * 0.5 + 4 * 0.5) / 1.5.
    const std::vector<double> two = {1.0, 0.5};
    CHECK(pixel_offset_factor(two, 8, OffsetScale::KeptFraction) ==
          Approx(std::pow(8.0, 4) / (1.5 * (2.5 / 1.5))));
}

TEST_CASE("tile exports: .tile and .h hold the points bit for bit, .exr as float32") {
    Scene s = small_tile(8, Boundary::Bounded, 4, 3);
    const PointSet p = white_noise(s.points.count, 3, 7);

    const std::string bin = temp_path("t.tile");
    write_tile(bin, p, s);
    const TileFile t = read_tile_binary(bin);
    CHECK(t.tile == 8);
    CHECK(t.spp == 4);
    CHECK(t.dim == 3);
    CHECK(t.points.coords == p.coords);
    CHECK(read_points(bin, 3).coords == p.coords);
    std::remove(bin.c_str());

    const std::string header = "/tmp/8x8-tile-" + std::to_string(::getpid()) + ".h";
    write_tile(header, p, s);
    std::ifstream in(header);
    std::stringstream text;
    text << in.rdbuf();
    const std::string h = text.str();
    CHECK(h.find("namespace tile_") != std::string::npos);  // stem starts with a digit
    CHECK(h.find("static const int samples_per_pixel = 4;") != std::string::npos);
    const std::size_t open = h.find('{', h.find("values["));
    std::vector<double> values;
    for (const char* c = h.c_str() + open + 1; *c != '}';) {
        char* end = nullptr;
        const double v = std::strtod(c, &end);
        if (end == c) {
            ++c;
            continue;
        }
        values.push_back(v);
        c = end;
    }
    CHECK(values == p.coords);
    std::remove(header.c_str());

#ifdef FSOT_HAVE_OIIO
    const std::string exr = temp_path("t.exr");
    write_tile(exr, p, s);
    const Image img = read_image(exr);
    REQUIRE(img.width == 8 * 4);
    REQUIRE(img.height == 8);
    REQUIRE(img.channels == 3);
    for (std::size_t k = 0; k < p.coords.size(); ++k)
        CHECK(img.pixels[k] == static_cast<float>(p.coords[k]));
    std::remove(exr.c_str());
#else
    CHECK_THROWS_WITH(write_tile(temp_path("t.exr"), p, s),
                      contains_text("no OpenImageIO to write EXR"));
#endif
}

TEST_CASE("tile exports: bad files and scenes are refused with one line") {
    const Scene two = make_preset("two-class");
    CHECK_THROWS_WITH(check_tile_output("x.h", two),
                      "x.h: only pixel-coordinate scenes (error tiles) can be written as .h; use "
                      ".txt, .csv, .npy or .bin");
    const std::string bad = temp_path("bad.tile");
    std::ofstream(bad) << "FSOTTILE";
    CHECK_THROWS_WITH(read_tile_binary(bad), bad + ": truncated tile header (needs 24 bytes)");
    std::ofstream(bad) << "NOTATILE0123456789abcdefgh";
    CHECK_THROWS_WITH(read_tile_binary(bad), bad + ": not an fsot tile (no FSOTTILE magic)");
    std::remove(bad.c_str());
}
