#pragma once
#include <cstddef>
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

    // Null for a backend whose points are not on a GPU, for sets below kMinPoints, and in
    // builds without CUDA.
    std::shared_ptr<const DevicePositions> copy_from(const Optimizer& optimizer);

    // Below this many points the host path is the faster way to the screen: CUDA-OpenGL
    // interop costs a near-constant 0.67 ms per update (map, copy, unmap), the host path about
    // 8 ns a point (H200, docs/studio-bench.md), and the host snapshot is made anyway.
    static constexpr std::size_t kMinPoints = 65536;

  private:
    struct Pool;
    std::unique_ptr<Pool> pool_;
};

}  // namespace fsot::studio
