#pragma once
// What `fsot bench` needs of the CUDA backend beyond the Optimizer interface, in one place:
// each function is a no-op (or "not available") in a build without CUDA.
#include <cstddef>

#include "core/optimizer.h"
#include "core/scene.h"

namespace fsot::cli {

// Device memory in use (bytes); false without a usable device.
bool device_memory_in_use(std::size_t* bytes);

// The floor of one iteration of `scene` on this GPU: seconds to sort K x E[m] keys at the rate
// CUB reaches here (the faster of a segmented sort and one radix sort of K m pairs; E[m] the
// scene's mean kept set). Negative without a device.
double sort_floor_seconds_per_iteration(const Scene& scene);

// Mean kept-set size of a projection: sum over classes of kappa_t E_z[m_t(z)] / sum kappa.
double mean_kept_points(const Scene& scene);

}  // namespace fsot::cli
