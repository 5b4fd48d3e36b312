#include <cuda_gl_interop.h>
#include <cuda_runtime.h>

#include "gpu/cuda_check.cuh"
#include "gpu/cuda_optimizer.h"
#include "gpu/gl_interop.h"

namespace fsot {

bool gl_context_on_cuda_device(std::string* why_not) {
    auto fail = [&](const std::string& why) {
        if (why_not) *why_not = why;
        return false;
    };
    if (!cuda_device_present(nullptr)) return fail("no CUDA device");
    unsigned int gl_count = 0;
    int devices[16];
    const cudaError_t err = cudaGLGetDevices(&gl_count, devices, 16, cudaGLDeviceListAll);
    if (err != cudaSuccess) {
        cudaGetLastError();
        return fail(std::string("the OpenGL context is not on a CUDA device (") +
                    cudaGetErrorString(err) + ")");
    }
    for (unsigned int i = 0; i < gl_count && i < 16; ++i)
        if (devices[i] == 0) return true;
    return fail("the OpenGL context is on another CUDA device than the optimizer's (device 0)");
}

GlBufferInterop::GlBufferInterop(unsigned int gl_buffer, std::size_t bytes) : bytes_(bytes) {
    const cudaError_t err =
        cudaGraphicsGLRegisterBuffer(&resource_, gl_buffer, cudaGraphicsRegisterFlagsWriteDiscard);
    if (err != cudaSuccess) {
        cudaGetLastError();
        throw Error(std::string("CUDA cannot write OpenGL buffer ") + std::to_string(gl_buffer) +
                    ": " + cudaGetErrorString(err));
    }
    if (cudaStreamCreateWithFlags(&stream_, cudaStreamNonBlocking) != cudaSuccess) {
        cudaGraphicsUnregisterResource(resource_);
        throw Error("CUDA-OpenGL interop: cannot create a CUDA stream");
    }
}

GlBufferInterop::~GlBufferInterop() {
    cudaGraphicsUnregisterResource(resource_);
    cudaStreamDestroy(stream_);
}

void GlBufferInterop::write(const void* device_src, std::size_t bytes) {
    if (bytes > bytes_)
        throw Error("CUDA-OpenGL interop: " + std::to_string(bytes) + " bytes for a buffer of " +
                    std::to_string(bytes_));
    FSOT_CUDA_CHECK(cudaGraphicsMapResources(1, &resource_, stream_));
    void* dst = nullptr;
    std::size_t mapped = 0;
    cudaError_t err = cudaGraphicsResourceGetMappedPointer(&dst, &mapped, resource_);
    if (err == cudaSuccess && mapped < bytes) err = cudaErrorInvalidValue;
    if (err == cudaSuccess)
        err = cudaMemcpyAsync(dst, device_src, bytes, cudaMemcpyDeviceToDevice, stream_);
    // Unmapped whatever happened: GL must never draw from a buffer CUDA still holds.
    const cudaError_t unmap = cudaGraphicsUnmapResources(1, &resource_, stream_);
    FSOT_CUDA_CHECK(err);
    FSOT_CUDA_CHECK(unmap);
    FSOT_CUDA_CHECK(cudaStreamSynchronize(stream_));
}

}  // namespace fsot
