#pragma once
// Power spectra of device-resident points (CUDA-internal header).
#include <cuda_runtime.h>

#include <cstddef>
#include <memory>

#include "core/analysis/power_spectrum.h"

namespace fsot::gpu {

// What spectra need on the device (cuBLAS handle, phasor tables, results), kept between
// calls: allocations only grow, so repeated spectra (live panels) neither allocate nor free.
// cudaFree waits for the whole device, the optimizer's queued iterations included.
class SpectrumWorkspace {
  public:
    SpectrumWorkspace();
    ~SpectrumWorkspace();
    SpectrumWorkspace(const SpectrumWorkspace&) = delete;
    SpectrumWorkspace& operator=(const SpectrumWorkspace&) = delete;
    struct Buffers;
    Buffers& buffers();  // made on first use: an optimizer that takes no spectra pays nothing

  private:
    std::unique_ptr<Buffers> buffers_;
};

// P(k) of the points `d_points` (n x dim doubles, point after point), restricted to `d_indices`
// (m entries) when it is not null, else the first m points. Coordinates 0 and 1 are used.
// Waits for the result on `stream`; one workspace serves one stream at a time.
PowerSpectrum device_power_spectrum(const double* d_points, int dim, const int* d_indices,
                                    std::size_t m, const SpectrumOptions& options,
                                    SpectrumWorkspace& workspace, cudaStream_t stream);

}  // namespace fsot::gpu
