#pragma once

namespace fsot::studio {

// When the optimizer worker copies the points to the host for a snapshot. Without a device
// copy (the CPU backend, or CUDA drawn through the host) every snapshot needs them: they are
// how points reach the screen. With one (CUDA-OpenGL interop draws from the device), the host
// copy is only for readers (spectra, the loss, exports): made when one wants it, at most once
// per `interval`, and always for the last points of a run that pauses (exports read those).
class HostCopyPolicy {
  public:
    explicit HostCopyPolicy(double interval_seconds = 0.2) : interval_(interval_seconds) {}
    // Whether the snapshot published at `now` (seconds) carries host points; counts it if so.
    bool due(double now, bool device_copy, bool readers_want, bool final_points);

  private:
    double interval_;
    double last_ = -1e300;
};

}  // namespace fsot::studio
