#include "app/studio/convergence_log.h"

namespace fsot::studio {

void ConvergenceLog::add(std::uint64_t iteration, double seconds, double error) {
    if (iteration < last_iteration_) clear();
    if (iteration == last_iteration_ && !series_.iteration.empty()) return;
    last_iteration_ = iteration;
    if (++skipped_ < stride_) return;
    skipped_ = 0;
    series_.iteration.push_back(float(iteration));
    series_.seconds.push_back(float(seconds));
    series_.error.push_back(float(error));
    if (series_.iteration.size() >= kCapacity) {
        auto thin = [](std::vector<float>& v) {
            std::size_t k = 0;
            for (std::size_t i = 0; i < v.size(); i += 2) v[k++] = v[i];
            v.resize(k);
        };
        thin(series_.iteration);
        thin(series_.seconds);
        thin(series_.error);
        stride_ *= 2;
    }
}

void ConvergenceLog::clear() {
    series_ = {};
    last_iteration_ = 0;
    stride_ = 1;
    skipped_ = 0;
}

}  // namespace fsot::studio
