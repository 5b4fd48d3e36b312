#pragma once
// CUDA error checks that carry file and line into an fsot::Error (CUDA-internal header).
#include <cuda_runtime.h>

#include <cstdio>
#include <string>

#include "core/error.h"

namespace fsot::gpu {

[[noreturn]] inline void throw_cuda_error(cudaError_t err, const char* what, const char* file,
                                          int line) {
    throw Error(std::string("CUDA error at ") + file + ":" + std::to_string(line) + ": " + what +
                ": " + cudaGetErrorName(err) + " (" + cudaGetErrorString(err) + ")");
}

inline void report_cuda_error(cudaError_t err, const char* what, const char* file, int line) {
    std::fprintf(stderr, "fsot: CUDA error at %s:%d: %s: %s\n", file, line, what,
                 cudaGetErrorString(err));
}

}  // namespace fsot::gpu

// Throws an fsot::Error naming the call, file and line when a CUDA runtime call fails.
#define FSOT_CUDA_CHECK(call)                                                    \
    do {                                                                         \
        cudaError_t fsot_err_ = (call);                                          \
        if (fsot_err_ != cudaSuccess)                                            \
            ::fsot::gpu::throw_cuda_error(fsot_err_, #call, __FILE__, __LINE__); \
    } while (0)

// The same after a kernel launch (launch errors only; no synchronisation).
#define FSOT_CUDA_CHECK_LAUNCH() FSOT_CUDA_CHECK(cudaGetLastError())

// For destructors: prints instead of throwing.
#define FSOT_CUDA_CHECK_NOTHROW(call)                                             \
    do {                                                                          \
        cudaError_t fsot_err_ = (call);                                           \
        if (fsot_err_ != cudaSuccess)                                             \
            ::fsot::gpu::report_cuda_error(fsot_err_, #call, __FILE__, __LINE__); \
    } while (0)
