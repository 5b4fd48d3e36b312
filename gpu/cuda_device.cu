// Device discovery for `backend: auto` and `backend: cuda`.
#include <cuda_runtime.h>

#include <string>

#include "gpu/cuda_optimizer.h"

namespace fsot {
namespace {

struct DeviceInfo {
    bool usable = false;
    std::string name;
};

// Asked once per process (a device does not come or go mid-run): live spectrum panels and the
// interop check call this often, and cudaGetDeviceProperties is not free.
DeviceInfo query_device() {
    DeviceInfo info;
    int count = 0;
    if (cudaGetDeviceCount(&count) != cudaSuccess || count < 1) {
        cudaGetLastError();  // clear the sticky "no device" / "no driver" error
        return info;
    }
    cudaDeviceProp prop{};
    if (cudaGetDeviceProperties(&prop, 0) != cudaSuccess) {
        cudaGetLastError();
        return info;
    }
    info.usable = prop.major >= 7;
    info.name = prop.name;
    return info;
}

}  // namespace

bool cuda_device_present(std::string* name) {
    static const DeviceInfo info = query_device();
    if (info.usable && name) *name = info.name;
    return info.usable;
}

}  // namespace fsot
