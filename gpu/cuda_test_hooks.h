#pragma once
// Test-only hooks of the CUDA backend (plain C++): they change how optimizers made afterwards
// behave, so that tests on one healthy card reach the paths other cards and failures take.
// Programs never call them.
namespace fsot::cuda_testing {

// Block-sort tiers as if the card had `bytes` of shared memory per block (0: the card's own),
// e.g. 65536 for a Turing card, whose larger projections then take the large path.
void set_shared_memory_limit(int bytes);

// The next set_scene throws an Error at its `step`-th device step (1-based: allocations,
// uploads, graph captures; 0: none), as when the device runs out of memory there.
void fail_set_scene_at(int step);
// Device steps the last set_scene took (up to the failure, when one was injected).
int set_scene_steps();

}  // namespace fsot::cuda_testing
