#pragma once
// RAII device memory (CUDA-internal header): owns one cudaMalloc allocation, movable, not
// copyable. Sizes are in elements.
#include <cuda_runtime.h>

#include <cstddef>
#include <utility>
#include <vector>

#include "gpu/cuda_check.cuh"

namespace fsot::gpu {

template <typename T>
class DeviceBuffer {
  public:
    DeviceBuffer() = default;
    explicit DeviceBuffer(std::size_t count) { resize(count); }
    ~DeviceBuffer() { release(); }

    DeviceBuffer(const DeviceBuffer&) = delete;
    DeviceBuffer& operator=(const DeviceBuffer&) = delete;
    DeviceBuffer(DeviceBuffer&& o) noexcept : ptr_(o.ptr_), count_(o.count_) {
        o.ptr_ = nullptr;
        o.count_ = 0;
    }
    DeviceBuffer& operator=(DeviceBuffer&& o) noexcept {
        if (this != &o) {
            release();
            std::swap(ptr_, o.ptr_);
            std::swap(count_, o.count_);
        }
        return *this;
    }

    // Reallocates (contents lost) when the size changes.
    void resize(std::size_t count) {
        if (count == count_) return;
        release();
        if (count > 0) FSOT_CUDA_CHECK(cudaMalloc(&ptr_, count * sizeof(T)));
        count_ = count;
    }

    void upload(const T* host, std::size_t count, cudaStream_t stream = nullptr) {
        resize(count);
        if (count)
            FSOT_CUDA_CHECK(
                cudaMemcpyAsync(ptr_, host, count * sizeof(T), cudaMemcpyHostToDevice, stream));
    }
    void upload(const std::vector<T>& host, cudaStream_t stream = nullptr) {
        upload(host.data(), host.size(), stream);
    }
    // Synchronous on `stream`: returns once the data is on the host.
    void download(T* host, std::size_t count, cudaStream_t stream = nullptr) const {
        if (!count) return;
        FSOT_CUDA_CHECK(
            cudaMemcpyAsync(host, ptr_, count * sizeof(T), cudaMemcpyDeviceToHost, stream));
        FSOT_CUDA_CHECK(cudaStreamSynchronize(stream));
    }
    std::vector<T> download(cudaStream_t stream = nullptr) const {
        std::vector<T> out(count_);
        download(out.data(), count_, stream);
        return out;
    }
    void zero(cudaStream_t stream = nullptr) {
        if (count_) FSOT_CUDA_CHECK(cudaMemsetAsync(ptr_, 0, bytes(), stream));
    }

    T* data() { return ptr_; }
    const T* data() const { return ptr_; }
    std::size_t size() const { return count_; }
    std::size_t bytes() const { return count_ * sizeof(T); }
    bool empty() const { return count_ == 0; }

  private:
    void release() noexcept {
        if (ptr_) FSOT_CUDA_CHECK_NOTHROW(cudaFree(ptr_));
        ptr_ = nullptr;
        count_ = 0;
    }

    T* ptr_ = nullptr;
    std::size_t count_ = 0;
};

// An owned CUDA stream.
class Stream {
  public:
    Stream() { FSOT_CUDA_CHECK(cudaStreamCreateWithFlags(&s_, cudaStreamNonBlocking)); }
    ~Stream() {
        if (s_) FSOT_CUDA_CHECK_NOTHROW(cudaStreamDestroy(s_));
    }
    Stream(const Stream&) = delete;
    Stream& operator=(const Stream&) = delete;
    cudaStream_t get() const { return s_; }
    void sync() const { FSOT_CUDA_CHECK(cudaStreamSynchronize(s_)); }

  private:
    cudaStream_t s_ = nullptr;
};

// An instantiated CUDA graph captured from a stream.
class Graph {
  public:
    Graph() = default;
    ~Graph() { reset(); }
    Graph(const Graph&) = delete;
    Graph& operator=(const Graph&) = delete;

    template <typename F>
    void capture(cudaStream_t stream, F&& record) {
        reset();
        FSOT_CUDA_CHECK(cudaStreamBeginCapture(stream, cudaStreamCaptureModeThreadLocal));
        try {
            record();
        } catch (...) {
            cudaGraph_t broken = nullptr;
            cudaStreamEndCapture(stream, &broken);
            if (broken) cudaGraphDestroy(broken);
            throw;
        }
        FSOT_CUDA_CHECK(cudaStreamEndCapture(stream, &graph_));
        FSOT_CUDA_CHECK(cudaGraphInstantiate(&exec_, graph_, 0));
    }
    void launch(cudaStream_t stream) const { FSOT_CUDA_CHECK(cudaGraphLaunch(exec_, stream)); }
    bool ready() const { return exec_ != nullptr; }
    void reset() noexcept {
        if (exec_) FSOT_CUDA_CHECK_NOTHROW(cudaGraphExecDestroy(exec_));
        if (graph_) FSOT_CUDA_CHECK_NOTHROW(cudaGraphDestroy(graph_));
        exec_ = nullptr;
        graph_ = nullptr;
    }

  private:
    cudaGraph_t graph_ = nullptr;
    cudaGraphExec_t exec_ = nullptr;
};

}  // namespace fsot::gpu
