#pragma once
// Power spectra of device-resident points (CUDA-internal header).
#include <cuda_runtime.h>

#include <cstddef>

#include "core/analysis/power_spectrum.h"

namespace fsot::gpu {

// P(k) of the points `d_points` (n x dim doubles, point after point), restricted to `d_indices`
// (m entries) when it is not null, else the first m points. Coordinates 0 and 1 are used.
PowerSpectrum device_power_spectrum(const double* d_points, int dim, const int* d_indices,
                                    std::size_t m, const SpectrumOptions& options,
                                    cudaStream_t stream);

}  // namespace fsot::gpu
