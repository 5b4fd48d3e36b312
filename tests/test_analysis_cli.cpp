#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>

#include "core/analysis/spectrum_image.h"
#include "core/point_io.h"
#include "tests/analysis_fixtures.h"
#include "tests/catch.h"
#include "tests/cli_run.h"

using namespace fsot;

namespace {

using test::CliResult;
using test::run_cli;

// summary.csv as rows of named fields.
std::vector<std::map<std::string, std::string>> read_csv(const std::string& path) {
    std::ifstream in(path);
    std::string line, field;
    std::vector<std::string> header;
    std::getline(in, line);
    for (std::stringstream s(line); std::getline(s, field, ',');) header.push_back(field);
    std::vector<std::map<std::string, std::string>> rows;
    while (std::getline(in, line)) {
        std::map<std::string, std::string> row;
        std::stringstream s(line);
        for (const auto& name : header) {
            std::getline(s, field, ',');
            row[name] = field;
        }
        rows.push_back(row);
    }
    return rows;
}

struct TempDir {
    std::string path = "/tmp/fsot_analyze_" + std::to_string(::getpid());
    TempDir() { std::filesystem::create_directories(path); }
    ~TempDir() { std::filesystem::remove_all(path); }
};

}  // namespace

TEST_CASE("fsot analyze of a regular grid reports its known measures") {
    TempDir dir;
    const std::string points = dir.path + "/grid.txt", out = dir.path + "/out";
    write_points(points, test::regular_grid(32), Scene{});
    const CliResult r = run_cli("analyze " + points + " -o " + out + " -q");
    INFO(r.err);
    REQUIRE(r.status == 0);
    const auto rows = read_csv(out + "/summary.csv");
    REQUIRE(rows.size() == 1);
    CHECK(rows[0].at("subset") == "all");
    CHECK(rows[0].at("points") == "1024");
    CHECK(std::stod(rows[0].at("low_frequency_power")) < 1e-9);  // nothing below the lattice
    CHECK(std::stod(rows[0].at("nn_min")) == Approx(std::sqrt(std::sqrt(3.0) / 2)).epsilon(1e-5));
    // The radial average peaks at the grid frequency, 1.0 in units of sqrt(m).
    const auto radial = read_csv(out + "/all_radial.csv");
    const auto peak =
        std::max_element(radial.begin(), radial.end(), [](const auto& a, const auto& b) {
            return std::stod(a.at("power")) < std::stod(b.at("power"));
        });
    CHECK(std::stod(peak->at("frequency")) == Approx(1.0));
    // Raw floats: (2R+1)^2 of them, R = 4 sqrt(1024) = 128.
    CHECK(std::filesystem::file_size(out + "/all_spectrum.f32") == 257u * 257u * 4u);
    if (png_supported()) {
        std::ifstream png(out + "/all_spectrum.png", std::ios::binary);
        char signature[8] = {};
        png.read(signature, 8);
        CHECK(std::string(signature + 1, 3) == "PNG");
    }
    CHECK(std::filesystem::exists(out + "/progressive_error.csv"));
    CHECK(std::filesystem::exists(out + "/summary.md"));
}

TEST_CASE("fsot analyze writes one row per requested subset of a scene") {
    TempDir dir;
    const std::string points = dir.path + "/p.txt", out = dir.path + "/out";
    write_points(points, white_noise(1024, 2, 3), Scene{});
    const CliResult r =
        run_cli("analyze " + points + " " + points + " --preset two-class --subclass red:0.75 " +
                "--prefix 100 --range 10:20 --image none -o " + out + " -q");
    INFO(r.err);
    REQUIRE(r.status == 0);
    const auto rows = read_csv(out + "/summary.csv");
    REQUIRE(rows.size() == 4);
    CHECK(rows[1].at("subset") == "class0_red_z0.75");
    CHECK(rows[1].at("points") == "512");
    CHECK(rows[1].at("realisations") == "2");
    CHECK(rows[2].at("subset") == "range_10_20");
    CHECK(rows[2].at("points") == "10");
    CHECK(rows[3].at("subset") == "prefix_100");
    CHECK(rows[3].at("points") == "100");
    CHECK(!std::filesystem::exists(out + "/all_spectrum.png"));
}

TEST_CASE("fsot analyze reports bad input in one line and writes nothing") {
    TempDir dir;
    const std::string points = dir.path + "/p.txt", out = dir.path + "/out";
    write_points(points, white_noise(100, 2, 3), Scene{});
    struct Case {
        std::string args, message;
    } cases[] = {
        {points + " --preset two-class -o " + out,
         "fsot: error: " + points +
             ": 100 points, the scene has 1024 (--points changes a preset's count)\n"},
        {points + " --preset two-class --points 100 --subclass green:0 -o " + out,
         "fsot: error: --subclass 'green:0': no class named 'green' (classes: red, blue)\n"},
        {points + " --prefix 101 -o " + out,
         "fsot: error: subset prefix_101: prefix size must be 1 to 100\n"},
        {points + " --tone lin -o " + out,
         "fsot: error: --tone: unknown tone map 'lin' (known: log, sqrt)\n"},
        {points + " --device gpu -o " + out,
         "fsot: error: --device: unknown device 'gpu' (known: auto, cpu, cuda)\n"},
        // an output folder that cannot be: the reason, not only that it failed
        {points + " -o " + points, "fsot: error: -o " + points + ": is not a folder\n"},
        {points + " -o " + points + "/sub",
         "fsot: error: -o " + points + "/sub: cannot create the output folder: Not a directory\n"},
        // /sys takes no new folders or files, not even root's
        {points + " -o /sys/fsot_analysis",
         "fsot: error: -o /sys/fsot_analysis: cannot create the output folder: Operation not "
         "permitted\n"},
        {points + " -o /sys",
         "fsot: error: -o /sys/summary.csv: cannot write in '/sys': Permission denied\n"},
    };
    for (const auto& c : cases) {
        const CliResult r = run_cli("analyze " + c.args);
        INFO(c.args);
        CHECK(r.status == 1);
        CHECK(r.err == c.message);
        CHECK(!std::filesystem::exists(out + "/summary.csv"));
    }
}

TEST_CASE("fsot analyze takes spectra on the device asked for, with the same results") {
    TempDir dir;
    const std::string points = dir.path + "/p.txt";
    write_points(points, white_noise(500, 2, 4), Scene{});
    const CliResult cpu = run_cli("analyze " + points + " --device cpu -o " + dir.path + "/cpu");
    REQUIRE(cpu.status == 0);
    CHECK(cpu.err.find("(spectra on the CPU)") != std::string::npos);
    const CliResult cuda = run_cli("analyze " + points + " --device cuda -o " + dir.path + "/cuda");
    if (cuda.status != 0) {
        // No GPU (CI): a clear refusal, and nothing written.
        CHECK(cuda.err ==
              "fsot: error: --device cuda: no CUDA device is present or this build has no CUDA "
              "backend\n");
        CHECK(!std::filesystem::exists(dir.path + "/cuda/summary.csv"));
        return;
    }
    CHECK(cuda.err.find("(spectra on the GPU)") != std::string::npos);
    const auto a = read_csv(dir.path + "/cpu/summary.csv"),
               b = read_csv(dir.path + "/cuda/summary.csv");
    REQUIRE(a.size() == b.size());
    for (std::size_t i = 0; i < a.size(); ++i)
        CHECK(std::stod(a[i].at("low_frequency_power")) ==
              Approx(std::stod(b[i].at("low_frequency_power"))).epsilon(1e-9));
}
