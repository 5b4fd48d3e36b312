#include "app/studio/convergence_log.h"

namespace fsot::studio {

namespace {
// Drops every other sample: the whole run stays visible at half the resolution.
void thin(std::vector<float>& v) {
    std::size_t k = 0;
    for (std::size_t i = 0; i < v.size(); i += 2) v[k++] = v[i];
    v.resize(k);
}
}  // namespace

void ConvergenceLog::add(std::uint64_t iteration, double seconds, double step) {
    if (iteration < last_iteration_) clear();
    if (iteration == last_iteration_ && !series_.iteration.empty()) return;
    last_iteration_ = iteration;
    if (++skipped_ < stride_) return;
    skipped_ = 0;
    series_.iteration.push_back(float(iteration));
    series_.seconds.push_back(float(seconds));
    series_.step.push_back(float(step));
    if (series_.iteration.size() >= kCapacity) {
        thin(series_.iteration);
        thin(series_.seconds);
        thin(series_.step);
        stride_ *= 2;
    }
}

void ConvergenceLog::add_loss(std::uint64_t iteration, double seconds, double loss) {
    if (iteration < last_loss_iteration_) {
        series_.loss_iteration.clear();
        series_.loss_seconds.clear();
        series_.loss.clear();
    }
    last_loss_iteration_ = iteration;
    series_.loss_iteration.push_back(float(iteration));
    series_.loss_seconds.push_back(float(seconds));
    series_.loss.push_back(float(loss));
    if (series_.loss.size() >= kCapacity) {
        thin(series_.loss_iteration);
        thin(series_.loss_seconds);
        thin(series_.loss);
    }
}

void ConvergenceLog::clear() {
    series_ = {};
    last_iteration_ = last_loss_iteration_ = 0;
    stride_ = 1;
    skipped_ = 0;
}

}  // namespace fsot::studio
