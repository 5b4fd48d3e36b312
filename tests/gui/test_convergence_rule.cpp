#include <cmath>

#include "app/studio/convergence_rule.h"
#include "tests/catch.h"

using fsot::studio::check_convergence;
using fsot::studio::ConvergenceCheck;

namespace {

// Samples every 10 iterations up to `last` of error(i).
template <class F>
ConvergenceCheck run(int last, F error) {
    std::vector<float> it, e;
    for (int i = 0; i <= last; i += 10) {
        it.push_back(float(i));
        e.push_back(float(error(i)));
    }
    return check_convergence(it, e);
}

}  // namespace

TEST_CASE("a loss still falling is not converged; one that flattened out is") {
    // 1/i decay: over the last quarter the best loss still falls by about a quarter.
    auto falling = run(2000, [](int i) { return 1.0 / (1 + i); });
    REQUIRE(falling.known);
    CHECK_FALSE(falling.converged);
    CHECK(falling.improvement == Approx(0.25).margin(0.02));
    CHECK(falling.window == 500);

    // A plateau from iteration 400 on, with 0.1% noise: converged.
    auto flat = run(2000, [](int i) {
        return (i < 400 ? 2.0 - i / 400.0 : 1.0) * (1 + 0.001 * std::sin(i * 0.37));
    });
    REQUIRE(flat.known);
    CHECK(flat.converged);
    CHECK(std::abs(flat.improvement) < 0.01);
}

TEST_CASE("a run younger than the window is not judged") {
    CHECK_FALSE(run(150, [](int) { return 1.0; }).known);  // below the 200-iteration minimum
    CHECK_FALSE(check_convergence({}, {}).known);
    CHECK(run(400, [](int) { return 1.0; }).known);
}
