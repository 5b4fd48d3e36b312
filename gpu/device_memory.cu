#include <cuda_runtime.h>

#include "gpu/device_memory.h"

namespace fsot {

bool cuda_memory_in_use(std::size_t* used_bytes, std::size_t* total_bytes) {
    std::size_t free = 0, total = 0;
    if (cudaMemGetInfo(&free, &total) != cudaSuccess) {
        cudaGetLastError();  // clear the error: no device is not a failure of the caller
        return false;
    }
    if (used_bytes) *used_bytes = total - free;
    if (total_bytes) *total_bytes = total;
    return true;
}

}  // namespace fsot
