#include <algorithm>
#include <cmath>
#include <random>

#include "core/analysis/face_rows.h"
#include "core/error.h"
#include "tests/analysis_fixtures.h"
#include "tests/catch.h"

using namespace fsot;

namespace {

// What the optimizer's bounded sets showed: `rows` square rings of an n x n grid along the
// faces (each point moved by a Gaussian of 0.05 cells), white noise inside them.
PointSet rows_around_noise(int n, int rows, unsigned seed) {
    std::mt19937_64 rng(seed);
    std::normal_distribution<double> g(0.0, 0.05 / n);
    std::uniform_real_distribution<double> inside(static_cast<double>(rows) / n,
                                                  1 - static_cast<double>(rows) / n);
    PointSet p = test::regular_grid(n);
    for (int j = 0; j < n; ++j)
        for (int i = 0; i < n; ++i) {
            const int ring = std::min({i, j, n - 1 - i, n - 1 - j});
            for (int c = 0; c < 2; ++c) {
                double& x = p.coords[(j * n + i) * 2 + c];
                x = ring < rows ? std::min(std::max(x + g(rng), 0.0), 0.999999) : inside(rng);
            }
        }
    return p;
}

}  // namespace

// 1024 points: the band 1 to 4 spacings in holds about 300 of them. An irregular set's value at
// one row period is about a unit exponential (the largest of the few independent ones about 2
// to 4); rows concentrate the band's points at one period.
TEST_CASE("face rows: irregular sets read a few units, rows along the faces read tens") {
    for (unsigned seed = 1; seed <= 3; ++seed) {
        CHECK(face_rows(white_noise(1024, 2, seed)) < 8);
        CHECK(face_rows(test::jittered_grid(32, seed)) < 8);  // a uniform point in every cell
    }
    CHECK(face_rows(test::regular_grid(32)) > 50);
    CHECK(face_rows(test::perturbed_grid(32, 0.1, 4)) > 30);
    // Three rings of rows around white noise: the optimizer's failure, the inside irregular.
    CHECK(face_rows(rows_around_noise(32, 3, 5)) > 20);
    // One ring only (the row that every bounded set has half a spacing in) is left out.
    CHECK(face_rows(rows_around_noise(32, 1, 6)) < 8);
}

TEST_CASE("face rows: white noise reads a few units at every size, a grid more the more points") {
    // A grid's value grows with the number of points on its rows (m^(1/2) per row); white
    // noise's stays that of a few unit exponentials.
    CHECK(face_rows(test::regular_grid(64)) > face_rows(test::regular_grid(32)));
    CHECK(face_rows(white_noise(4096, 2, 9)) < 8);
    CHECK(face_rows(white_noise(256, 2, 10)) < 8);
}

TEST_CASE("face rows: too few points are refused") {
    CHECK_THROWS_AS(face_rows(white_noise(15, 2, 1)), Error);
    CHECK_NOTHROW(face_rows(white_noise(16, 2, 1)));
}
