// The bound no set of m points can go below (core/stipple_bound.h), on densities whose optimal
// quantisation is known in closed form.
#include <cmath>
#include <vector>

#include "core/stipple_bound.h"
#include "tests/catch.h"

using namespace fsot;

TEST_CASE("stipple bound: one point sits at the mean, two specks need two points") {
    // uniform on a 64 x 64 image (the unit square): one point leaves the projected variance,
    // the same along every direction, (1 - 1/64^2) / 12 for the pixel centres
    const int side = 64;
    const std::vector<double> uniform(side * side, 1.0);
    const double variance = (1 - 1.0 / (side * side)) / 12;
    CHECK(stipple_sw2_bound(uniform, side, side, 1) == Approx(std::sqrt(variance)).epsilon(1e-3));
    // more points can only split the mass finer: SW2 falls faster than 1 / sqrt(m)
    const double one = stipple_sw2_bound(uniform, side, side, 1);
    const double four = stipple_sw2_bound(uniform, side, side, 4);
    const double many = stipple_sw2_bound(uniform, side, side, 256);
    CHECK(four < one);
    CHECK(many < four);
    CHECK(many > 0);
    // two equal single-pixel specks, 0.5 apart along x: one point in the middle is a distance
    // 0.25 |cos| away from either along a direction, sqrt(mean cos^2) = sqrt(1/2) of it;
    // two points (one on each speck) match every projection exactly
    std::vector<double> specks(side * side, 0.0);
    specks[32 * side + 16] = specks[32 * side + 48] = 1;
    CHECK(stipple_sw2_bound(specks, side, side, 1) == Approx(0.25 * std::sqrt(0.5)).epsilon(1e-3));
    CHECK(stipple_sw2_bound(specks, side, side, 2) == Approx(0).margin(1e-3));
    // three points on two specks: the middle bin holds a sixth of each, its mean between them
    CHECK(stipple_sw2_bound(specks, side, side, 3) == Approx(0.25 * std::sqrt(0.5)).epsilon(1e-3));
}
