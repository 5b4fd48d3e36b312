#include <sys/wait.h>
#include <unistd.h>

#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <sstream>
#include <vector>

#include "core/point_io.h"
#include "tests/catch.h"
#include "tests/cli_run.h"

namespace {

using Result = fsot::test::CliResult;
using fsot::test::run_cli;

bool exists(const std::string& p) { return std::ifstream(p).good(); }

}  // namespace

TEST_CASE("fsot run writes the requested point file") {
    std::string out = "/tmp/fsot_cli_run_" + std::to_string(::getpid()) + ".csv";
    Result r = run_cli("run --preset two-class --iterations 8 --projections 16 -o " + out);
    REQUIRE(r.status == 0);
    fsot::PointSet p = fsot::read_points(out);
    CHECK(p.size() == 1024);
    CHECK(p.dim == 2);
    std::remove(out.c_str());
}

TEST_CASE("fsot reports bad input in one line with a non-zero exit and writes nothing") {
    std::string out = "/tmp/fsot_cli_bad_" + std::to_string(::getpid()) + ".txt";
    std::string scene = "/tmp/fsot_cli_scene_" + std::to_string(::getpid()) + ".json";
    std::ofstream(scene) << R"({"fsot_scene": 1, "classes": [{"weight": -2}]})";
    struct Case {
        std::string args, message;
    } cases[] = {
        {"run " + scene + " -o " + out,
         "fsot: error: " + scene + ": scene classes[0].weight: must be in [0, 1e+06]\n"},
        {"run --preset nope -o " + out,
         "fsot: error: unknown preset 'nope' (known: blue-noise, two-class, three-class, stipple, "
         "cmyk-stipple, progressive, progressive-steps, ramp-split, placement, "
         "placement-continuous, error-tile-64, error-tile-128)\n"},
        {"run --preset two-class --iterations -3 -o " + out,
         "fsot: error: --iterations: -3 is out of range (0 to 1073741824)\n"},
        {"run --preset two-class --backend gpu -o " + out,
         "fsot: error: --backend: unknown backend 'gpu' (known: auto, cpu, cuda)\n"},
        {"run --preset two-class -o " + out + ".xyz",
         "fsot: error: " + out +
             ".xyz: unknown point file extension 'xyz' (known: .txt, .csv, .npy, .bin)\n"},
        {"run /nonexistent.json -o " + out,
         "fsot: error: cannot read scene file '/nonexistent.json': No such file or directory\n"},
    };
    for (const auto& c : cases) {
        Result r = run_cli(c.args);
        INFO(c.args);
        CHECK(r.status == 1);
        CHECK(r.err == c.message);
        CHECK(!exists(out));
    }
    std::remove(scene.c_str());
}

TEST_CASE("fsot presets lists the built-in scenes") {
    Result r = run_cli("presets");
    CHECK(r.status == 0);
}

TEST_CASE("fsot run --log writes a decreasing loss against time") {
    std::string out = "/tmp/fsot_cli_log_" + std::to_string(::getpid());
    Result r =
        run_cli("run --preset two-class --iterations 64 --projections 64 --log-every 16 --log " +
                out + ".csv -o " + out + ".txt");
    REQUIRE(r.status == 0);
    std::ifstream in(out + ".csv");
    std::string header, line;
    std::getline(in, header);
    CHECK(header == "iteration,seconds,loss");
    std::vector<double> loss;
    while (std::getline(in, line)) loss.push_back(std::stod(line.substr(line.rfind(',') + 1)));
    REQUIRE(loss.size() == 5);  // iterations 0, 16, 32, 48, 64
    CHECK(loss.back() < 0.2 * loss.front());
    std::remove((out + ".csv").c_str());
    std::remove((out + ".txt").c_str());
}

TEST_CASE(
    "fsot run writes error tiles for renderers; analyze measures them; other scenes are refused") {
    const std::string base = "/tmp/fsot_cli_tile_" + std::to_string(::getpid());
    Result r =
        run_cli("run --preset error-tile-64 --iterations 4 --projections 64 -o " + base + ".tile");
    REQUIRE(r.status == 0);
    r = run_cli("analyze " + base +
                ".tile --preset error-tile-64 --integrands 16 --no-progressive --image none -o " +
                base + "_an");
    REQUIRE(r.status == 0);
    CHECK(r.err.find("error tile: low-frequency error power") != std::string::npos);
    CHECK(exists(base + "_an/error_tile.csv"));
    CHECK(exists(base + "_an/error_radial.csv"));
    r = run_cli("run --preset two-class --iterations 1 -o " + base + ".h");
    CHECK(r.status == 1);
    CHECK(r.err == "fsot: error: " + base +
                       ".h: only pixel-coordinate scenes (error tiles) can be written as .h; use "
                       ".txt, .csv, .npy or .bin\n");
    CHECK(!exists(base + ".h"));
    std::system(("rm -rf " + base + ".tile " + base + "_an").c_str());
}
