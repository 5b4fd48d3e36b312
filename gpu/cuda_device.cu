// Device discovery for `backend: auto` and `backend: cuda`: a device is usable when it is of
// compute capability 7.0 or newer and this build's kernels load on it (a build carries machine
// code for some architectures and PTX for the newest; CMakeLists.txt says which).
#include <cuda_runtime.h>

#include <string>

#include "gpu/cuda_optimizer.h"
#include "gpu/optimizer_kernels.cuh"

namespace fsot {
namespace {

std::string capability(int major, int minor) {
    return std::to_string(major) + "." + std::to_string(minor);
}

// Asked once per process (a device does not come or go mid-run): live spectrum panels and the
// interop check call this often, and cudaGetDeviceProperties is not free.
CudaDeviceCheck query_device() {
    int count = 0;
    if (cudaGetDeviceCount(&count) != cudaSuccess || count < 1) {
        cudaGetLastError();  // clear the sticky "no device" / "no driver" error
        return {};
    }
    cudaDeviceProp prop{};
    if (cudaGetDeviceProperties(&prop, 0) != cudaSuccess) {
        cudaGetLastError();
        return {};
    }
    std::string probe;
    if (prop.major >= 7) {
        const cudaError_t e = gpu::probe_kernel_image();
        if (e != cudaSuccess) probe = cudaGetErrorString(e);
        cudaGetLastError();  // a missing image is not a sticky error; clear it anyway
    }
    return judge_cuda_device(prop.name, prop.major, prop.minor, probe);
}

}  // namespace

const char* cuda_built_architectures() { return FSOT_CUDA_ARCHITECTURES; }

CudaDeviceCheck judge_cuda_device(const std::string& name, int major, int minor,
                                  const std::string& probe_error) {
    CudaDeviceCheck c;
    c.name = name;
    if (major < 7) {
        c.problem = "CUDA device " + name + " has compute capability " + capability(major, minor) +
                    ", the CUDA backend needs 7.0 or newer";
    } else if (!probe_error.empty()) {
        c.problem = "CUDA device " + name + " (compute capability " + capability(major, minor) +
                    ") cannot load this build's kernels (built for " + cuda_built_architectures() +
                    ": " + probe_error + "; rebuild with -DCMAKE_CUDA_ARCHITECTURES=native)";
    } else {
        c.usable = true;
    }
    return c;
}

const CudaDeviceCheck& cuda_device_check() {
    static const CudaDeviceCheck check = query_device();
    return check;
}

bool cuda_device_present(std::string* name) {
    const CudaDeviceCheck& c = cuda_device_check();
    if (c.usable && name) *name = c.name;
    return c.usable;
}

}  // namespace fsot
