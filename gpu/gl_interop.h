#pragma once
// CUDA-OpenGL interop for viewers: CUDA writes an OpenGL buffer object in place, so points on
// the device reach the screen without a trip through the host. Plain C++ (no CUDA or GL
// headers); built only where OpenGL's headers are (target fsot_gpu_gl).
#include <cstddef>
#include <string>

struct cudaGraphicsResource;
struct CUstream_st;

namespace fsot {

// True when the OpenGL context current on this thread renders on CUDA device 0 (the one the
// optimizer uses), so that CUDA can write its buffers. Otherwise false, and `why_not` says why
// (no CUDA device; the context is on another renderer, e.g. Mesa's llvmpipe). Never throws.
bool gl_context_on_cuda_device(std::string* why_not = nullptr);

// One GL buffer object registered with CUDA for writing (write-discard: CUDA never reads it).
// The registration covers the storage the buffer has now: after glBufferData re-specifies it,
// make a new GlBufferInterop. Create, use and destroy it with the buffer's context current.
class GlBufferInterop {
  public:
    // `gl_buffer` must have storage of at least `bytes`. Throws an Error when CUDA cannot
    // register it (e.g. the context is not on a CUDA device).
    GlBufferInterop(unsigned int gl_buffer, std::size_t bytes);
    ~GlBufferInterop();
    GlBufferInterop(const GlBufferInterop&) = delete;
    GlBufferInterop& operator=(const GlBufferInterop&) = delete;

    // Maps the buffer, copies `bytes` of device memory at `device_src` to its start, unmaps;
    // returns when the copy is done, so `device_src` may be reused at once. GL commands
    // issued afterwards see the new contents.
    void write(const void* device_src, std::size_t bytes);

  private:
    std::size_t bytes_ = 0;
    cudaGraphicsResource* resource_ = nullptr;
    CUstream_st* stream_ = nullptr;
};

}  // namespace fsot
