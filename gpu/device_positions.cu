#include <cuda_runtime.h>

#include "gpu/cuda_check.cuh"
#include "gpu/cuda_optimizer.h"
#include "gpu/device_positions.h"

namespace fsot {

DevicePositions::DevicePositions(std::size_t count) : count_(count) {
    if (count) FSOT_CUDA_CHECK(cudaMalloc(&data_, bytes()));
}

DevicePositions::~DevicePositions() {
    if (data_) cudaFree(data_);
}

std::shared_ptr<const DevicePositions> DevicePositionsPool::copy_from(
    const CudaOptimizer& optimizer) {
    const std::size_t n = optimizer.size();
    std::shared_ptr<DevicePositions> free;
    // use_count() == 1: only the pool holds it. No other thread can take a new reference
    // (only this one hands them out), so a 1 read here stays 1.
    for (auto it = buffers_.begin(); it != buffers_.end();) {
        if (it->use_count() == 1 && (*it)->size() != n) {
            it = buffers_.erase(it);  // from an earlier point count
            continue;
        }
        if (!free && it->use_count() == 1) free = *it;
        ++it;
    }
    if (!free) {
        free = std::make_shared<DevicePositions>(n);
        buffers_.push_back(free);
    }
    optimizer.copy_xy_to_device(free->data(), 2, 0);
    return free;
}

}  // namespace fsot
