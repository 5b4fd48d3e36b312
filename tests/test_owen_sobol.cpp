#include <set>

#include "core/analysis/integration_error.h"
#include "core/analysis/owen_sobol.h"
#include "tests/catch.h"

using namespace fsot;

TEST_CASE("Owen-scrambled Sobol: every 2^m prefix is a (0, m, 2)-net, every dimension stratified") {
    const PointSet p = owen_scrambled_sobol(256, 8, 5);
    for (int m : {4, 6, 8}) {
        const std::size_t n = std::size_t(1) << m;
        // (0, m, 2)-net: each elementary box 2^-a x 2^-(m-a) holds exactly one point.
        for (int a = 0; a <= m; ++a) {
            std::set<std::size_t> boxes;
            for (std::size_t i = 0; i < n; ++i)
                boxes.insert(std::size_t(p.at(i, 0) * (1 << a)) * n +
                             std::size_t(p.at(i, 1) * (1 << (m - a))));
            INFO("m " << m << " a " << a);
            CHECK(boxes.size() == n);
        }
        for (int d = 2; d < 8; ++d) {
            std::set<std::size_t> cells;
            for (std::size_t i = 0; i < n; ++i) cells.insert(std::size_t(p.at(i, d) * n));
            INFO("m " << m << " dimension " << d);
            CHECK(cells.size() == n);
        }
    }
}

TEST_CASE("Owen-scrambled Sobol: seeds differ, and it integrates better than white noise") {
    const PointSet a = owen_scrambled_sobol(1024, 2, 1), b = owen_scrambled_sobol(1024, 2, 2);
    CHECK(a.coords != b.coords);
    for (double v : a.coords) REQUIRE((v >= 0 && v < 1));
    IntegrationOptions o;
    o.integrands = 64;
    const IntegrationError sobol = integration_error(a, o),
                           white = integration_error(white_noise(1024, 2, 3), o);
    CHECK(sobol.gaussian_mse < 0.05 * white.gaussian_mse);
    CHECK(sobol.heaviside_mse < 0.2 * white.heaviside_mse);
}
