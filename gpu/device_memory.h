#pragma once
// Device memory in use on the current CUDA device (plain C++ header), for `fsot bench`'s peak
// memory column.
#include <cstddef>

namespace fsot {

// Bytes of device memory in use by every process (total - free, cudaMemGetInfo) and the
// device's total; false when no device is usable. Creates the CUDA context when there is none.
bool cuda_memory_in_use(std::size_t* used_bytes, std::size_t* total_bytes = nullptr);

}  // namespace fsot
