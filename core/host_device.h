#pragma once
// Shared math is written once and compiled for both the CPU and the CUDA backend.
#if defined(__CUDACC__)
#define FSOT_HOST_DEVICE __host__ __device__
#else
#define FSOT_HOST_DEVICE
#endif
