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

// power_spectrum() (core/analysis) on the GPU when one is present (cuBLAS, for large sets and live
// panels), else on the CPU; same contract and results to rounding. `used` receives "cuda" or "cpu".
PowerSpectrum power_spectrum_on_best_device(const PointSet& points, const SpectrumOptions& options = {},
                                            std::string* used = nullptr);

// Where `fsot analyze` takes spectra: `device` is "cpu", "cuda" (throws an Error without a GPU)
// or "auto": the GPU when one is present and the scene has at least 16384 points (below that
// the CPU is done before CUDA would have started). `used` receives "cpu" or "cuda".
using SpectrumFunction = std::function<PowerSpectrum(const PointSet&, const SpectrumOptions&)>;
SpectrumFunction spectrum_function(const std::string& device, std::size_t points,
                                   std::string* used = nullptr);

// True when `optimizer` is the CUDA backend's (its points live on a GPU).
bool runs_on_gpu(const Optimizer& optimizer);

}  // namespace fsot
