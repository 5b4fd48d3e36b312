#pragma once
#include <cstdint>
#include <memory>
#include <string>

#include "point_set.h"
#include "scene.h"

namespace fsot {

// The FSOT optimizer (paper section 5), one interface for the CPU and CUDA backends.
// Data flows one way: a Scene goes in, points come out; callers never see the internals.
class Optimizer {
  public:
    virtual ~Optimizer() = default;

    // Live edit: takes a new scene, keeps the current points when the point count and
    // dimension are unchanged (otherwise re-initialises them from the scene's seed).
    virtual void set_scene(const Scene& scene) = 0;
    // Replace the points (e.g. --init FILE); size and dimension must match the scene.
    virtual void set_points(const PointSet& points) = 0;
    // Run `iterations` FSOT iterations (K projections each, then one step). A backend may return
    // before the work is done (the CUDA backend queues it on the device); finish() waits for it.
    // Every other call sees the iterations done.
    virtual void step(int iterations) = 0;
    // Returns once all work step() started is done: timings read a clock after it, so they
    // measure finished iterations, not queued ones.
    virtual void finish() = 0;
    // A host copy of the current points in index order.
    virtual PointSet points() const = 0;
    // Iterations run since construction or the last reset.
    virtual std::uint64_t iteration() const = 0;
    // Root-mean-square displacement of the points in the last step: a cheap progress signal.
    virtual double last_displacement() const = 0;
    // Re-initialise the points to white noise from `seed` and reset the iteration count.
    virtual void reset(std::uint64_t seed) = 0;
    // "cpu (2 threads)", "cuda (NVIDIA H100 80GB HBM3)", ...
    virtual std::string description() const = 0;
};

std::unique_ptr<Optimizer> make_cpu_optimizer(const Scene& scene);

}  // namespace fsot
