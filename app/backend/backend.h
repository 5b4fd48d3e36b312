#pragma once
#include <cstddef>
#include <functional>
#include <memory>
#include <string>

#include "core/analysis/power_spectrum.h"
#include "core/optimizer.h"

namespace fsot {

// The optimizer for a scene's `backend`: `cpu`, `cuda` (throws when no GPU or no CUDA build) or
// `auto` (a GPU when one is present, else the CPU). `notice` receives a one-line note on what
// was picked and why, e.g. "backend auto: no CUDA device, using the CPU".
std::unique_ptr<Optimizer> make_optimizer(const Scene& scene, std::string* notice = nullptr);

// True when this build has the CUDA backend and a CUDA device is present. Never starts CUDA
// in a build without it.
bool cuda_available(std::string* device_name = nullptr);

// Where spectra pay off on the GPU: sets of this many points or more, when a device is present.
// Below it the CPU's product is done sooner (H200 studio runs: 16384 points refreshed 0.6
// times a second on the GPU against 1.2 to 3.5 on the CPU; docs/studio-bench.md).
constexpr std::size_t kGpuSpectrumMinPoints = 65536;
bool gpu_spectrum_pays(std::size_t points);

// power_spectrum() (core/analysis) on the GPU where gpu_spectrum_pays(points.size()) (cuBLAS,
// for large sets and live panels), else on the CPU; same contract and results to rounding.
// `used` receives "cuda" or "cpu".
PowerSpectrum power_spectrum_on_best_device(const PointSet& points,
                                            const SpectrumOptions& options = {},
                                            std::string* used = nullptr);

// Where `fsot analyze` takes spectra: `device` is "cpu", "cuda" (throws an Error without a GPU)
// or "auto": the GPU where gpu_spectrum_pays(points), `points` being the scene's count.
// `used` receives "cpu" or "cuda".
using SpectrumFunction = std::function<PowerSpectrum(const PointSet&, const SpectrumOptions&)>;
SpectrumFunction spectrum_function(const std::string& device, std::size_t points,
                                   std::string* used = nullptr);

// True when `optimizer` is the CUDA backend's (its points live on a GPU).
bool runs_on_gpu(const Optimizer& optimizer);

}  // namespace fsot
