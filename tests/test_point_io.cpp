#include <unistd.h>

#include <cstdio>
#include <fstream>

#include "core/error.h"
#include "core/point_io.h"
#include "core/presets.h"
#include "tests/catch.h"

using namespace fsot;

namespace {
std::string temp_path(const std::string& name) {
    return "/tmp/fsot_test_" + std::to_string(::getpid()) + "_" + name;
}
bool exists(const std::string& p) { return std::ifstream(p).good(); }
void write_text(const std::string& path, const std::string& text) { std::ofstream(path) << text; }
}  // namespace

TEST_CASE("every point format round-trips exactly") {
    Scene s = make_preset("two-class");
    for (int d : {1, 2, 5}) {
        PointSet p = white_noise(37, d, 99);
        p.at(0, 0) = 0.0;
        p.at(1, 0) = 1.0;
        p.at(2, 0) = 0.1;  // not exactly representable: needs all 17 digits
        for (std::string ext : {"txt", "csv", "npy", "bin"}) {
            std::string path = temp_path("roundtrip." + ext);
            write_points(path, p, s);
            PointSet q = read_points(path, d);
            INFO(ext << ", d = " << d);
            CHECK(q.dim == d);
            CHECK(q.coords == p.coords);
            std::remove(path.c_str());
        }
    }
}

TEST_CASE("text files are UTK-style: one point per line, spaces, 17 digits") {
    PointSet p(2, 2);
    p.coords = {0.1, 0.25, 1.0 / 3.0, 0.5};
    std::string path = temp_path("utk.txt");
    write_points(path, p, make_preset("two-class"));
    std::ifstream in(path);
    std::string l1, l2;
    std::getline(in, l1);
    std::getline(in, l2);
    CHECK(l1 == "0.10000000000000001 0.25");
    CHECK(l2 == "0.33333333333333331 0.5");
    std::remove(path.c_str());
}

TEST_CASE("bad point files give one-line errors naming the file and place") {
    auto message = [](const std::string& path, int dim = 0) {
        try {
            read_points(path, dim);
        } catch (const Error& e) { return std::string(e.what()); }
        return std::string("no error");
    };
    std::string nan = temp_path("nan.txt"), outside = temp_path("out.txt"),
                ragged = temp_path("ragged.txt");
    write_text(nan, "0.1 0.2\n0.3 nan\n");
    write_text(outside, "0.1 0.2\n1.5 0.2\n");
    write_text(ragged, "0.1 0.2\n0.3\n");
    CHECK(message(nan) == nan + ": line 2: NaN coordinate");
    CHECK(message(outside) == outside + ": line 2: coordinate outside [0, 1]");
    CHECK(message(ragged) == ragged + ":2: 1 coordinates, expected 2");
    CHECK(message(nan, 3) == nan + ": line 2: NaN coordinate");
    CHECK(message("/nonexistent/p.txt") ==
          "cannot read point file '/nonexistent/p.txt': No such file or directory");
    CHECK(message("points.xyz").find("unknown point file extension 'xyz'") != std::string::npos);
    std::string bin = temp_path("short.bin");
    write_text(bin, "12345");
    CHECK(message(bin, 2).find("is not a multiple of 16 bytes") != std::string::npos);
    for (auto& p : {nan, outside, ragged, bin}) std::remove(p.c_str());
}

TEST_CASE("a failed write leaves no partial file") {
    PointSet p = white_noise(10, 2, 1);
    std::string dir = "/nonexistent-dir/out.txt";
    CHECK_THROWS_AS(write_points(dir, p, make_preset("two-class")), Error);
    CHECK(!exists(dir));
}
