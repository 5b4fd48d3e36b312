#pragma once
#include <cstdint>
#include <vector>

namespace fsot::studio {

// When the studio calls a run converged: the error (the sliced loss, or the RMS step where
// there is no loss) has stopped improving. The rule, as the optimizer panel states it:
// over the last quarter of the iterations run, and at least the last kMinWindow, the best
// error improved by less than kMinImprovement (1%) of itself.
struct ConvergenceCheck {
    static constexpr std::uint64_t kMinWindow = 200;
    static constexpr double kMinImprovement = 0.01;

    bool known = false;  // enough of the run measured to judge
    bool converged = false;
    double improvement = 0;    // relative: (best before the window - best now) / best before
    std::uint64_t window = 0;  // iterations judged over
};

// `iteration` and `error` are the samples of one run, oldest first.
ConvergenceCheck check_convergence(const std::vector<float>& iteration,
                                   const std::vector<float>& error);

}  // namespace fsot::studio
