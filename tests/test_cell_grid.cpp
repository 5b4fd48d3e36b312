#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <vector>

#include "core/cell_grid.h"
#include "core/error.h"
#include "core/philox.h"
#include "tests/catch.h"

using namespace fsot;

namespace {

// n points of [0,1]^dim: half white noise, half on the faces of a grid of g cells a side (the
// coordinates j / (2g), so also 0 and exactly 1), which puts some points on top of others.
PointSet border_points(std::size_t n, int dim, int g, std::uint64_t seed) {
    PointSet p = white_noise(n, dim, seed);
    Philox rng(seed, 7, 0);
    for (std::size_t i = n / 2; i < n; ++i)
        for (int k = 0; k < dim; ++k)
            p.at(i, k) = std::floor(rng.uniform() * (2 * g + 1)) / (2 * g);
    return p;
}

// The searches against every other point, by the grid's own distance (checked on its own below).
double brute_nearest(const CellGrid& grid, std::size_t n, std::size_t a) {
    double best = std::numeric_limits<double>::infinity();
    for (std::size_t b = 0; b < n; ++b)
        if (b != a) best = std::min(best, grid.squared_distance(a, b));
    return best;
}

std::vector<std::uint32_t> brute_within(const CellGrid& grid, std::size_t n, std::size_t a,
                                        double radius) {
    std::vector<std::uint32_t> out;
    for (std::uint32_t b = 0; b < n; ++b)
        if (b != a && grid.squared_distance(a, b) < radius * radius) out.push_back(b);
    return out;
}

struct Case {
    int dim, g;
    std::size_t n;
};

// Grids from one cell to finer than the points, in 1 to 4 dimensions and the largest.
const Case kCases[] = {{1, 1, 40}, {1, 7, 60},  {2, 1, 50},  {2, 3, 200}, {2, 10, 300},
                       {2, 2, 90}, {3, 4, 300}, {3, 5, 250}, {4, 3, 200}, {8, 2, 200}};

}  // namespace

TEST_CASE("a cell grid's nearest neighbour is the brute-force one", "[cell_grid]") {
    for (const Case& c : kCases)
        for (bool toroidal : {false, true}) {
            const PointSet p = border_points(c.n, c.dim, c.g, 11 + c.dim * 31 + c.g);
            const CellGrid grid(p, c.g, toroidal);
            for (std::size_t a = 0; a < p.size(); ++a) {
                CAPTURE(c.dim, c.g, toroidal, a);
                REQUIRE(grid.nearest_squared(a) == brute_nearest(grid, p.size(), a));
            }
        }
}

TEST_CASE("a cell grid's points within a radius are the brute-force ones", "[cell_grid]") {
    for (const Case& c : kCases)
        for (bool toroidal : {false, true})
            for (double radius : {0.0, 0.5 / c.g, 1.0 / c.g, 0.37, 2.0}) {
                const PointSet p = border_points(c.n, c.dim, c.g, 5 + c.dim * 17 + c.g);
                const CellGrid grid(p, c.g, toroidal);
                std::vector<std::uint32_t> within;
                for (std::size_t a = 0; a < p.size(); ++a) {
                    CAPTURE(c.dim, c.g, toroidal, radius, a);
                    grid.points_within(a, radius, within);
                    REQUIRE(within == brute_within(grid, p.size(), a, radius));
                }
            }
}

TEST_CASE("a cell grid's block holds each point once and all within a cell width", "[cell_grid]") {
    for (const Case& c : kCases)
        for (bool toroidal : {false, true}) {
            const PointSet p = border_points(c.n, c.dim, c.g, 3 + c.dim + c.g);
            const CellGrid grid(p, c.g, toroidal);
            std::vector<std::uint32_t> around;
            for (std::size_t a = 0; a < p.size(); ++a) {
                CAPTURE(c.dim, c.g, toroidal, a);
                grid.points_around(a, 1, around);
                std::sort(around.begin(), around.end());
                REQUIRE(std::adjacent_find(around.begin(), around.end()) == around.end());
                REQUIRE(std::find(around.begin(), around.end(), a) == around.end());
                // (a cell width less a rounding margin: the distance of two points on faces
                // a cell apart can round below it)
                for (std::uint32_t b : brute_within(grid, p.size(), a, (1 - 1e-9) / c.g))
                    REQUIRE(std::binary_search(around.begin(), around.end(), b));
                // every cell of the grid once it reaches across
                grid.points_around(a, c.g, around);
                REQUIRE(around.size() == p.size() - 1);
            }
        }
}

TEST_CASE("a cell grid wraps around the torus only when asked", "[cell_grid]") {
    PointSet p(3, 2);
    p.at(0, 0) = 0.01;  // across the left and right faces from point 1
    p.at(1, 0) = 1.0;
    p.at(2, 0) = 0.5;
    for (std::size_t i = 0; i < 3; ++i) p.at(i, 1) = 0.5;
    const CellGrid torus(p, 10, true), box(p, 10, false);
    CHECK(torus.squared_distance(1, 2) == Approx(0.25));
    CHECK(torus.squared_distance(0, 1) == Approx(0.01 * 0.01));
    CHECK(box.squared_distance(0, 1) == Approx(0.99 * 0.99));
    CHECK(torus.nearest_squared(0) == Approx(0.01 * 0.01));
    CHECK(box.nearest_squared(0) == Approx(0.49 * 0.49));
    std::vector<std::uint32_t> within;
    torus.points_within(1, 0.05, within);
    CHECK(within == std::vector<std::uint32_t>{0});
    box.points_within(1, 0.05, within);
    CHECK(within.empty());
}

TEST_CASE("a cell grid refuses what it cannot hold", "[cell_grid]") {
    CHECK_THROWS_AS(CellGrid(PointSet(4, 9), 2, false), Error);
    CHECK_THROWS_AS(CellGrid(PointSet(4, 2), 0, false), Error);
    const PointSet p(4, 2);
    std::vector<std::uint32_t> out;
    CHECK_THROWS_AS(CellGrid(p, 2, false).points_within(0, -1, out), Error);
    CHECK(CellGrid::cells_per_axis(4096, 2, 1) == 64);
    CHECK(CellGrid::cells_per_axis(4096, 2, 2) == 45);
    CHECK(CellGrid::cells_per_axis(1, 3, 2) == 1);
    CHECK(CellGrid::cells_per_axis(std::size_t(1) << 40, 2, 1) == 2048);  // 2^22 cells at most
}
