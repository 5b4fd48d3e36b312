#include "app/studio/host_copy_policy.h"

namespace fsot::studio {

bool HostCopyPolicy::due(double now, bool device_copy, bool readers_want, bool final_points) {
    const bool copy = !device_copy || final_points || (readers_want && now - last_ >= interval_);
    if (copy) last_ = now;
    return copy;
}

}  // namespace fsot::studio
