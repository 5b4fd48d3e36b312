#pragma once
#include <cstddef>
#include <cstdint>
#include <memory>

#include "core/point_set.h"

namespace fsot {
class DevicePositions;  // gpu/device_positions.h
}

namespace fsot::studio {

// Points the optimizer worker published, immutable once published: the renderer, the
// spectrum worker and the exporters share one through a shared_ptr without copying.
struct PointSnapshot {
    // The points on the host. With a device copy (CUDA interop) they are copied only when a
    // reader wants them, at a bounded rate (HostCopyPolicy): then `has_host_points` is false
    // and `points` empty; readers take the latest snapshot that has them.
    PointSet points;
    bool has_host_points = true;
    std::size_t count = 0;  // points in the set, host copy or not
    std::uint64_t iteration = 0;
    double displacement = 0;           // RMS displacement of the last iteration
    std::uint64_t sequence = 0;        // increases with every publication
    std::uint64_t scene_revision = 0;  // the document revision the optimizer was given
    double optimize_seconds = 0;       // time spent stepping since the last reset
    // The same points' x, y on the GPU, for drawing through CUDA-OpenGL interop: set only with
    // the CUDA backend while the points view draws that way
    // (OptimizerWorker::set_device_positions).
    std::shared_ptr<const DevicePositions> device_positions;
    bool on_gpu = false;  // the optimizer runs on a CUDA device: spectra are taken there too
};

}  // namespace fsot::studio
