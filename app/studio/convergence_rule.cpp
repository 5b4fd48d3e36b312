#include "app/studio/convergence_rule.h"

#include <algorithm>
#include <cmath>

namespace fsot::studio {

ConvergenceCheck check_convergence(const std::vector<float>& iteration,
                                   const std::vector<float>& error) {
    ConvergenceCheck c;
    const std::size_t n = std::min(iteration.size(), error.size());
    if (n < 2) return c;
    const double last = iteration[n - 1];
    c.window = std::max<std::uint64_t>(ConvergenceCheck::kMinWindow,
                                       std::uint64_t(std::llround(last / 4)));
    const double start = last - double(c.window);
    if (start < 0) return c;  // the run is younger than the window
    double before = INFINITY, now = INFINITY;
    std::size_t inside = 0;
    for (std::size_t k = 0; k < n; ++k) {
        if (!std::isfinite(error[k])) continue;
        now = std::min(now, double(error[k]));
        if (iteration[k] <= start)
            before = std::min(before, double(error[k]));
        else
            ++inside;
    }
    // Judged only with a sample before the window and a few inside it.
    if (!std::isfinite(before) || inside < 3 || !(before > 0)) return c;
    c.known = true;
    c.improvement = (before - now) / before;
    c.converged = c.improvement < ConvergenceCheck::kMinImprovement;
    return c;
}

}  // namespace fsot::studio
