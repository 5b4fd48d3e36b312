#pragma once
// Points as a viewer draws them, kept on the GPU: the first two coordinates of every point as
// float pairs in device memory (plain C++ header). With CUDA-OpenGL interop (gpu/gl_interop.h)
// a viewer copies them into its vertex buffer without a trip through the host.
#include <cstddef>
#include <memory>
#include <vector>

namespace fsot {

class CudaOptimizer;

class DevicePositions {
  public:
    explicit DevicePositions(std::size_t count);  // uninitialised device memory
    ~DevicePositions();
    DevicePositions(const DevicePositions&) = delete;
    DevicePositions& operator=(const DevicePositions&) = delete;

    std::size_t size() const { return count_; }
    std::size_t bytes() const { return count_ * 2 * sizeof(float); }
    float* data() { return data_; }  // device pointer: x0, y0, x1, y1, ...
    const float* data() const { return data_; }

  private:
    float* data_ = nullptr;
    std::size_t count_ = 0;
};

// Hands out position buffers for published snapshots, reusing one that no snapshot holds any
// more: freeing device memory would wait for the whole device, stalling the optimizer's queue.
// One owner thread; the holders of earlier buffers may drop them from any thread.
class DevicePositionsPool {
  public:
    // The points of `optimizer` (coordinates 0 and 1; y = 0.5 for a 1D set), complete on return.
    std::shared_ptr<const DevicePositions> copy_from(const CudaOptimizer& optimizer);

  private:
    std::vector<std::shared_ptr<DevicePositions>> buffers_;
};

}  // namespace fsot
