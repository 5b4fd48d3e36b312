#include <cmath>
#include <limits>

#include "core/analysis/point_measures.h"
#include "core/error.h"
#include "tests/analysis_fixtures.h"
#include "tests/catch.h"

using namespace fsot;

namespace {

NearestNeighbour brute_force(const PointSet& p, bool toroidal) {
    double min_d = std::numeric_limits<double>::infinity(), sum = 0;
    for (std::size_t i = 0; i < p.size(); ++i) {
        double best = std::numeric_limits<double>::infinity();
        for (std::size_t j = 0; j < p.size(); ++j) {
            if (i == j) continue;
            double d2 = 0;
            for (int k = 0; k < p.dim; ++k) {
                double d = std::abs(p.at(i, k) - p.at(j, k));
                if (toroidal) d = std::min(d, 1 - d);
                d2 += d * d;
            }
            best = std::min(best, std::sqrt(d2));
        }
        min_d = std::min(min_d, best);
        sum += best;
    }
    const double unit = nearest_neighbour_unit(p.size(), p.dim);
    return {min_d / unit, sum / p.size() / unit};
}

}  // namespace

TEST_CASE("a regular grid's neighbours are one grid step away") {
    const int n = 24;
    // Grid step 1/n against the hexagonal spacing sqrt(2 / (sqrt(3) n^2)).
    const double expect = std::sqrt(std::sqrt(3.0) / 2);
    for (bool toroidal : {false, true}) {
        const NearestNeighbour nn = nearest_neighbour_distance(test::regular_grid(n), toroidal);
        CHECK(nn.min == Approx(expect));
        CHECK(nn.mean == Approx(expect));
    }
}

TEST_CASE("nearest-neighbour distance agrees with the brute-force search") {
    for (int dim : {2, 3}) {
        const PointSet p = white_noise(700, dim, 40 + dim);
        for (bool toroidal : {false, true}) {
            const NearestNeighbour fast = nearest_neighbour_distance(p, toroidal);
            const NearestNeighbour slow = brute_force(p, toroidal);
            CHECK(fast.min == Approx(slow.min).epsilon(1e-12));
            CHECK(fast.mean == Approx(slow.mean).epsilon(1e-12));
        }
    }
}

TEST_CASE("toroidal distance sees neighbours across the border") {
    PointSet p(2, 2);
    p.at(0, 0) = 0.01;
    p.at(0, 1) = 0.5;
    p.at(1, 0) = 0.99;
    p.at(1, 1) = 0.5;
    const double unit = nearest_neighbour_unit(2, 2);
    CHECK(nearest_neighbour_distance(p, true).min == Approx(0.02 / unit));
    CHECK(nearest_neighbour_distance(p, false).min == Approx(0.98 / unit));
}

TEST_CASE("nearest-neighbour distance needs two points in two dimensions") {
    CHECK_THROWS_AS(nearest_neighbour_distance(PointSet(1, 2), false), Error);
    CHECK_THROWS_AS(nearest_neighbour_distance(PointSet(5, 1), false), Error);
}
