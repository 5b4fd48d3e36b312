#pragma once
#include <cstddef>

#include "core/point_set.h"
#include "core/scene.h"

namespace fsot {

// The label-swap pass (docs/algorithm.md "Label swaps"). Exchanging the positions of two points
// leaves every subclass that holds both or neither unchanged: placement's union, two-class's
// union. So a swap can lower the loss of the subclasses that hold one of the two (the colours)
// without touching the others. The pass takes pairs of near neighbours, and exchanges a pair's
// positions when that lowers the scene's sliced loss (eq. 4 and 7, as the optimizer weighs its
// subclasses: with m/n under `kept_fraction`, without under `unit`) on a fixed set of
// directions, exactly: each subclass's change is that of its projections' ranks
// (core/sorted_projections.h). Sweeps over the pairs until one accepts no swap, or `sweeps`.
struct LabelSwapSettings {
    int directions = 256;  // L: stratified (core/analysis/sliced_wasserstein.h)
    int neighbours = 8;    // candidates: each point's k nearest (core/neighbour_pairs.h)
    int sweeps = 16;
};

struct LabelSwapReport {
    std::size_t pairs = 0;  // candidate pairs
    std::size_t swaps = 0;  // accepted
    int sweeps = 0;
    double loss_change = 0;  // the accepted swaps' sum, in the loss on the L directions
};

// `points` are the scene's, in index order; they come back with the swaps made. Bounded,
// index-coordinate scenes only (an Error otherwise).
LabelSwapReport swap_labels(const Scene& scene, PointSet& points,
                            const LabelSwapSettings& settings = {});

}  // namespace fsot
