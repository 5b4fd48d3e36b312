#pragma once
// The CUDA backend's public face: plain C++ (no CUDA headers), so core/, ui/ and app/ can include
// it. Everything CUDA lives behind it in gpu/*.cu.
#include <cstddef>
#include <memory>
#include <string>
#include <vector>

#include "core/analysis/power_spectrum.h"
#include "core/optimizer.h"

namespace fsot {

// What the device check found on device 0. It is usable when its compute capability is 7.0 or
// newer and a kernel of this build loads on it (the build has machine code or PTX for it).
struct CudaDeviceCheck {
    bool usable = false;
    std::string name;     // "NVIDIA H100 80GB HBM3"; empty without a device
    std::string problem;  // one line: why a present device is not usable; empty otherwise
};
// Queried once per process; later calls are free. Never throws: a missing driver or device
// reads as not usable, with no problem named.
const CudaDeviceCheck& cuda_device_check();
// cuda_device_check().usable; `name` receives the device's name when it is.
bool cuda_device_present(std::string* name);
// The verdict on a device of compute capability major.minor whose kernel-image probe failed
// with `probe_error` (empty: it loaded).
CudaDeviceCheck judge_cuda_device(const std::string& name, int major, int minor,
                                  const std::string& probe_error);
// The CUDA architectures this build was compiled for, as CMake was given them ("75-real,...,90").
const char* cuda_built_architectures();

// The FSOT optimizer on the GPU (device 0). Throws an Error when no device is usable.
std::unique_ptr<Optimizer> make_cuda_optimizer(const Scene& scene);

// What the CUDA optimizer offers beyond Optimizer: the points stay on the device, so a viewer
// can draw them from there and spectra can be taken without copying them to the host.
class CudaOptimizer : public Optimizer {
  public:
    // The points on the device: size() * dim() doubles, point after point in index order.
    // Valid until the next set_scene, set_points or reset; read it only after finish() or on a
    // stream ordered after the optimizer's work.
    virtual const double* device_points() const = 0;
    virtual std::size_t size() const = 0;
    virtual int dim() const = 0;
    // Writes coordinates (first, first + 1) of every point as floats into device memory at
    // `device_dst`, `stride_floats` apart (e.g. a mapped OpenGL vertex buffer); waits until done.
    // Where coordinate first + 1 does not exist (a 1D set) it writes 0.5: the middle of the
    // square, where viewers draw a line of points.
    virtual void copy_xy_to_device(float* device_dst, std::size_t stride_floats,
                                   int first = 0) const = 0;
    // Power spectrum of the points with the given indices (empty: all points), on the GPU.
    virtual PowerSpectrum spectrum(const std::vector<std::size_t>& indices,
                                   const SpectrumOptions& options = {}) const = 0;
};

// Power spectrum on the GPU with the contract of power_spectrum() (core/analysis): one complex
// double matrix product (cuBLAS ZGEMM) of phasor tables. Throws an Error without a device.
PowerSpectrum cuda_power_spectrum(const PointSet& points, const SpectrumOptions& options = {});

// The floor of an iteration's work: seconds per sort of K segments of m 32-bit keys with 32-bit
// values on this device (median of `repeats`), by cub::DeviceSegmentedSort (as the optimizer
// calls it, in groups of 256 segments) and by one cub::DeviceRadixSort of all K m pairs.
struct SortFloor {
    double segmented_seconds = 0;
    double radix_seconds = 0;
    double best() const {
        return segmented_seconds < radix_seconds ? segmented_seconds : radix_seconds;
    }
};
SortFloor cuda_sort_floor(std::size_t m, int K, int repeats = 20);

}  // namespace fsot
