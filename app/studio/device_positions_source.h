#pragma once
#include <memory>

#include "core/optimizer.h"

namespace fsot {
class DevicePositions;  // gpu/device_positions.h
}

namespace fsot::studio {

// The optimizer worker's source of device-side point copies for snapshots: with the CUDA
// backend, the points' x, y as floats in device memory (reused buffers), which the points view
// copies into its vertex buffer through CUDA-OpenGL interop. Worker thread only.
class DevicePositionsSource {
  public:
    DevicePositionsSource();
    ~DevicePositionsSource();
    DevicePositionsSource(const DevicePositionsSource&) = delete;
    DevicePositionsSource& operator=(const DevicePositionsSource&) = delete;

    // Null for a backend whose points are not on a GPU, and in builds without CUDA.
    std::shared_ptr<const DevicePositions> copy_from(const Optimizer& optimizer);

  private:
    struct Pool;
    std::unique_ptr<Pool> pool_;
};

}  // namespace fsot::studio
