#pragma once
// The FSOT iteration on the device (CUDA-internal header): plain-data structures the kernels
// receive, and the functions that enqueue one iteration's kernels on a stream (capturable into a
// CUDA graph: no host synchronisation, no allocation).
#include <cuda_runtime.h>

#include <cstddef>
#include <cstdint>
#include <utility>
#include <vector>

#include "core/optimizer/point_step.h"
#include "core/optimizer/projection.h"
#include "core/optimizer/target_sampler.h"

namespace fsot::gpu {

// One class as the kernels see it (class_members.h on the device).
struct DeviceClass {
    int pixel = 0;
    int sampled = 0;                       // target is not analytic: draw samples
    std::uint32_t entries = 0;             // entries with w > 0
    const double* weight = nullptr;        // decreasing
    const std::uint32_t* index = nullptr;  // index classes: point indices
    const std::int32_t* dx = nullptr;      // pixel classes: offsets
    const std::int32_t* dy = nullptr;
    TargetSampler target;         // sampled targets
    double* pool = nullptr;       // this iteration's target samples, pool_size x dim
    std::uint32_t pool_size = 0;  // c times the largest kept set (as the CPU's pool)
    double oversampling = 3;      // c of this class (ActiveClass::oversampling)
    double offset_factor = 1;     // ClassMembers::offset_factor
};

// Which kernel sorts a projection: the block tiers by capacity, then the segmented device sort.
inline constexpr int kTierCount = 5;
inline constexpr int kTierCapacity[kTierCount] = {1024, 2048, 4096, 8192, 16384};  // 1024 << t
inline constexpr int kTierLarge = kTierCount;  // beyond the last block tier
inline constexpr int kTierNone = -1;           // nothing kept

// One projection of the current iteration, drawn by the plan kernel.
struct Plan {
    ProjectionChoice choice;
    std::uint32_t m = 0;        // kept points
    std::uint32_t entries = 0;  // kept entries (pixel classes: pixels)
    std::uint32_t samples = 0;  // target samples N = min(pool, ceil(c m)) (sampled targets), else 0
    int tier = kTierNone;
    // Sort keys are 32-bit fixed point over the projected cube [key_lo, key_lo + 2^32 / key_scale]:
    // a resolution of 2^-32 of the projection's range (about 3e-10 in 2D), where float keys
    // would resolve only 6e-8 near 1, so ties and swaps stay far below the spacing of even 1M
    // projected points (about 1.4e-6).
    double key_lo = 0, key_scale = 0;
    double spacing =
        0;  // kept_spacing(m) (core/optimizer/point_step.h), for the bounded rule's bound
};

// State the kernels keep between iterations.
struct IterationState {
    unsigned long long iteration;  // the one being computed
    double adam_bias1, adam_bias2;
    double anneal;        // the bounded rule's anneal_factor() for this iteration
    double displacement;  // RMS displacement of the last step
};

// Fixed-point offset accumulators: sums of integers do not depend on the order of the atomic
// additions, so runs are bit-identical for a given seed. 2^-36 resolution, range +-2^27.
inline constexpr double kAccumulatorScale = 68719476736.0;  // 2^36

struct Params {
    double* x = nullptr;                // n x dim points
    unsigned long long* acc = nullptr;  // n x dim offset sums (fixed point, two's complement)
    // The bounded rule (else null): n x 2 sums of the offsets' weights w and of w * spacing
    // (fixed point, as acc), and each point's velocity (n x dim) and back-off count (n).
    unsigned long long* weights = nullptr;
    double* velocity = nullptr;
    double* back_offs = nullptr;
    int iterations = 0;  // the scene's, for the annealing and the subclass growth
    double anneal_fraction = 0;
    double growth = 0;  // OptimizerSettings::growth (core/optimizer/threshold_growth.h)
    double* adam_m = nullptr;
    double* adam_v = nullptr;
    double* partial = nullptr;  // per-block squared displacements
    int n = 0, dim = 2, K = 1;
    int toroidal = 0;
    int tile = 0, spp = 1;
    int classes = 0;
    const DeviceClass* cls = nullptr;
    const double* class_cdf = nullptr;
    const std::uint32_t* instances = nullptr;
    unsigned char* picked = nullptr;  // per class: some projection of the iteration picked it
    Plan* plan = nullptr;
    IterationState* state = nullptr;
    unsigned long long* iteration = nullptr;  // next iteration to run
    std::uint64_t seed = 0;
    double axis_probability = 0;
    int stratified = 1;
    double max_gamma = 16;
    int offset_correction = 1;
    int unit_scale = 0;
    PointStepRule rule;  // bias corrections per iteration in IterationState
    // Large projections (tier kTierLarge), processed in chunks of `chunk` projections.
    int chunk = 0;
    std::size_t stride = 0, target_stride = 0;  // per-projection slots in the chunk buffers
    int* seg_begin = nullptr;  // K rounded up to a multiple of chunk; the extras stay empty
    int* seg_end = nullptr;
    int* tseg_begin = nullptr;
    int* tseg_end = nullptr;
    // Large projections of box classes (every large kept set the same size) sort all of a
    // chunk's keys in one device-wide radix sort of 64-bit keys (slot << 32 | key), faster than
    // the segmented sort; kept sets of varying size use the segmented sort.
    int large_radix = 0;
    int slot_bits = 0;  // bits of the slot index (chunk - 1)
    unsigned long long* keys64[2] = {nullptr, nullptr};
    std::uint32_t* keys[2] = {nullptr, nullptr};
    std::uint32_t* vals[2] = {nullptr, nullptr};
    std::uint32_t* tkeys[2] = {nullptr, nullptr};
    std::uint32_t* tvals[2] = {nullptr, nullptr};
    double* tproj = nullptr;    // target projections, unsorted
    double* tsorted = nullptr;  // target projections, sorted
    int step_blocks = 0;
    int tiers = kTierCount;  // usable block tiers (TierLimits for this scene)
};

// What a scene needs of the kernels: which tiers can occur, whether the large path can.
struct LaunchShape {
    bool tier_used[kTierCount] = {};
    bool sampled = false;  // some class has a sampled target
    bool large = false;
    bool large_sampled = false;
    std::vector<std::pair<int, std::uint32_t>> pools;  // (class, pool size) per sampled class
};

// Loads one of the optimizer's kernels on the current device: cudaErrorNoKernelImageForDevice
// (or a PTX error) when this build has no code the device runs.
cudaError_t probe_kernel_image();

// How many block tiers, from the smallest, fit the device's shared memory per block: without
// and with sampled targets (whose samples a tier keeps in shared memory too). An H100 or H200
// fits all; an A100 (163 KiB) not the largest with samples, a Turing card (64 KiB) fewer.
// Projections above the last usable tier take the large path.
struct TierLimits {
    int plain = kTierCount;
    int sampled = kTierCount;
};

// Sets the block-sort kernels' shared memory; call once before launching. `shared_limit`
// (bytes; 0: the device's own) makes a card look smaller, for tests.
TierLimits configure_kernels(int shared_limit = 0);

// Temporary storage the segmented sorts need for one chunk (bytes).
std::size_t segmented_sort_temp_bytes(const Params& p);

// Enqueues one whole iteration on `stream`.
void enqueue_iteration(const Params& p, const LaunchShape& shape, void* sort_temp,
                       std::size_t sort_temp_bytes, cudaStream_t stream);

// Copies coordinates (first, first + 1) of each point into floats `stride` apart.
void enqueue_copy_xy(const double* x, int n, int dim, int first, float* dst, std::size_t stride,
                     cudaStream_t stream);

}  // namespace fsot::gpu
