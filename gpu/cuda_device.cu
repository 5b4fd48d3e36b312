// Device discovery for `backend: auto` and `backend: cuda`.
#include <cuda_runtime.h>

#include <string>

#include "gpu/cuda_optimizer.h"

namespace fsot {

bool cuda_device_present(std::string* name) {
    int count = 0;
    if (cudaGetDeviceCount(&count) != cudaSuccess || count < 1) {
        cudaGetLastError();  // clear the sticky "no device" / "no driver" error
        return false;
    }
    cudaDeviceProp prop{};
    if (cudaGetDeviceProperties(&prop, 0) != cudaSuccess) {
        cudaGetLastError();
        return false;
    }
    if (prop.major < 7) return false;
    if (name) *name = prop.name;
    return true;
}

}  // namespace fsot
