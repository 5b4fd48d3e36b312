#pragma once
#include <cstddef>
#include <string>

#include "core/point_set.h"
#include "core/scene.h"

namespace fsot {

// The label-swap pass (docs/algorithm.md "Label swaps"). Exchanging the positions of two points
// leaves every subclass that holds both or neither as it was: placement's union, two-class's
// union. So a swap can make the subclasses that hold one of the two (the colours) bluer without
// touching the others. The pass takes pairs of near neighbours and exchanges a pair's positions
// when that lowers the subclasses' tapered low-frequency power (their weighted sum, weighted as
// the optimizer weighs them: eq. 7, with m/n under `kept_fraction`, without under `unit`), known
// exactly from their Fourier sums (core/low_frequency_sums.h), and brings no point of a
// subclass nearer to another of it than the subclass's nearest pair was before the pass (the
// power is blind to close pairs). Sweeps over the pairs until one makes no swap, or `sweeps`.
// (Accepting swaps by the scene's sliced loss instead lowered that loss and raised the power:
// docs/algorithm.md.)
// Points a scene with label swaps may have: a sweep costs about n times the largest subclass's
// frequencies (0.9 m), and the phasor table n (2.25 sqrt(m) + 2) complex numbers (150 MB at
// 2^15 points).
inline constexpr std::size_t kMaxLabelSwapPoints = 1 << 15;

struct LabelSwapSettings {
    int neighbours = 8;  // candidates: each point's k nearest (core/neighbour_pairs.h)
    int sweeps = 16;
};

struct LabelSwapReport {
    std::size_t pairs = 0;  // candidate pairs
    std::size_t swaps = 0;  // made
    int sweeps = 0;
    double power_before = 0, power_after = 0;  // the subclasses' weighted low-frequency power
};

// `points` are the scene's, in index order; they come back with the swaps made (the same
// positions). 2D, bounded, index-coordinate scenes of uniform targets only (an Error naming
// what is not).
LabelSwapReport swap_labels(const Scene& scene, PointSet& points,
                            const LabelSwapSettings& settings = {});

// Why the scene cannot have label swaps, "" if it can.
std::string label_swap_problem(const Scene& scene);

}  // namespace fsot
