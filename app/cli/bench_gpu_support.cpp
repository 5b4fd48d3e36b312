#include "app/cli/bench_gpu_support.h"

#include "core/class_members.h"

#ifdef FSOT_HAVE_CUDA
#include "gpu/cuda_optimizer.h"
#include "gpu/device_memory.h"
#endif

namespace fsot::cli {

bool device_memory_in_use(std::size_t* bytes) {
#ifdef FSOT_HAVE_CUDA
    return cuda_memory_in_use(bytes);
#else
    (void)bytes;
    return false;
#endif
}

double mean_kept_points(const Scene& s) {
    double total_w = 0, sum = 0;
    for (const ClassSpec& c : s.classes) {
        if (c.weight <= 0) continue;
        const ClassMembers m = build_class_members(s, c);
        const int steps = 4096;  // midpoint rule over the threshold z
        double e = 0;
        for (int q = 0; q < steps; ++q) e += double(m.kept_entries((q + 0.5) / steps));
        e /= steps;
        if (m.pixel) e *= s.points.spp;
        sum += c.weight * e;
        total_w += c.weight;
    }
    return total_w > 0 ? sum / total_w : 0;
}

double sort_floor_seconds_per_iteration(const Scene& s) {
#ifdef FSOT_HAVE_CUDA
    const int K = s.optimizer.projections;
    const SortFloor floor = cuda_sort_floor(s.points.count, K, 10);
    const double per_key = floor.best() / (double(K) * double(s.points.count));
    return per_key * K * mean_kept_points(s);
#else
    (void)s;
    return -1;
#endif
}

}  // namespace fsot::cli
