#include "app/studio/device_positions_source.h"

#include "core/label_swapping_optimizer.h"

#if FSOT_HAVE_CUDA
#include "gpu/cuda_optimizer.h"
#include "gpu/device_positions.h"
#endif

namespace fsot::studio {

#if FSOT_HAVE_CUDA
struct DevicePositionsSource::Pool {
    DevicePositionsPool buffers;
};
#else
struct DevicePositionsSource::Pool {};
#endif

DevicePositionsSource::DevicePositionsSource() : pool_(std::make_unique<Pool>()) {}
DevicePositionsSource::~DevicePositionsSource() = default;

std::shared_ptr<const DevicePositions> DevicePositionsSource::copy_from(
    const Optimizer& optimizer) {
#if FSOT_HAVE_CUDA
    if (auto* cuda = dynamic_cast<const CudaOptimizer*>(&backend_optimizer(optimizer)))
        if (cuda->size() >= kMinPoints) return pool_->buffers.copy_from(*cuda);
#else
    (void)optimizer;
#endif
    return nullptr;
}

}  // namespace fsot::studio
