// The FSOT iteration on the device: one plan kernel draws every projection's class, threshold,
// pixel, direction and shift (core/optimizer/projection.h, the CPU's own code and random streams);
// block kernels sort a projection each in shared memory (cub::BlockRadixSort) when its kept set
// fits a tier; larger projections go through cub::DeviceSegmentedSort; target bins are the closed
// form of the projected uniform cube (core/optimizer/uniform_projection.h) or come from target
// samples drawn on the device (core/optimizer/target_sampler.h); offsets are summed in fixed point;
// one kernel takes the SGD or Adam step.
#include <cmath>
#include <cub/block/block_radix_sort.cuh>
#include <cub/block/block_reduce.cuh>
#include <cub/device/device_radix_sort.cuh>
#include <cub/device/device_segmented_sort.cuh>
#include <string>

#include "core/dimension.h"
#include "core/error.h"
#include "core/optimizer/kept_points.h"
#include "core/optimizer/sampled_bin.h"
#include "core/optimizer/uniform_bin_at.h"
#include "core/optimizer/uniform_projection.h"
#include "gpu/cuda_check.cuh"
#include "gpu/optimizer_kernels.cuh"

namespace fsot::gpu {
namespace {

constexpr std::uint32_t kPadKey = 0xFFFFFFFFu;

// An order-preserving 32-bit key of a projection (Plan::key_lo, key_scale). Padding uses the
// largest key too; the sort is stable and padding comes last in input order, so it stays last.
__device__ __forceinline__ std::uint32_t key_bits(const Plan& plan, double p) {
    const double v = (p - plan.key_lo) * plan.key_scale;
    return v <= 0 ? 0u : v >= 4294967295.0 ? kPadKey : static_cast<std::uint32_t>(v);
}

// Point index of kept entry r (class_members.cpp, kept_set()).
__device__ __forceinline__ std::uint32_t kept_point(const DeviceClass& c, const Plan& plan,
                                                    std::uint32_t r, int tile, int spp) {
    return c.pixel ? pixel_kept_point(c.dx, c.dy, tile, spp, plan.choice.instance, r) : c.index[r];
}

__device__ __forceinline__ double point_projection(const Params& p, const Plan& plan,
                                                   std::uint32_t i) {
    return project(p.x + static_cast<std::size_t>(i) * p.dim, plan.choice.theta, plan.choice.shift,
                   p.dim, p.toroidal);
}

// Target sample q of the N a projection uses: every (P / N)-th sample of the class's pool of P
// (cpu_optimizer.cpp's target_bins), projected.
__device__ __forceinline__ double target_projection(const Params& p, const DeviceClass& c,
                                                    const Plan& plan, std::uint32_t q) {
    const std::size_t at = static_cast<std::size_t>(q) * c.pool_size / plan.samples;
    return project(c.pool + at * p.dim, plan.choice.theta, plan.choice.shift, p.dim, p.toroidal);
}

__device__ __forceinline__ void add_fixed(unsigned long long* a, double value) {
    atomicAdd(a, static_cast<unsigned long long>(__double2ll_rn(value * kAccumulatorScale)));
}

// Adds the offset of point i's bin (and, for the bounded rule, its weight;
// core/optimizer/point_step.h).
__device__ __forceinline__ void accumulate(const Params& p, const Plan& plan, std::uint32_t i,
                                           const TargetBin& bin, double scale) {
    const double delta = rank_offset(bin, point_projection(p, plan, i), scale);
    unsigned long long* a = p.acc + static_cast<std::size_t>(i) * p.dim;
    for (int j = 0; j < p.dim; ++j) add_fixed(a + j, delta * plan.choice.theta[j]);
    if (p.weights) {
        const double w = rank_weight(bin, scale);
        unsigned long long* b = p.weights + 2 * static_cast<std::size_t>(i);
        add_fixed(b, w);
        add_fixed(b + 1, w * plan.spacing);
    }
}

__device__ __forceinline__ double offset_scale(const Params& p, const DeviceClass& c,
                                               std::uint32_t m) {
    return projection_offset_scale(p.unit_scale != 0, m, static_cast<std::size_t>(p.n),
                                   c.offset_factor);
}

__device__ __forceinline__ int tier_of(std::uint32_t size, int tiers) {
    // kTierCapacity: 1024 << t; tiers past `tiers` do not fit this device's shared memory
    for (int t = 0; t < tiers; ++t)
        if (size <= (1024u << t)) return t;
    return kTierLarge;
}

// ---------------------------------------------------------------------------------------------
// Plan: one thread per projection.
__global__ void plan_kernel(Params p) {
    const int k = blockIdx.x * blockDim.x + threadIdx.x;
    const unsigned long long iteration = *p.iteration;
    if (k == 0) {
        p.state->iteration = iteration;
        PointStepRule rule = p.rule;
        adam_bias(rule, iteration);
        p.state->adam_bias1 = rule.bias1;
        p.state->adam_bias2 = rule.bias2;
        p.state->anneal = anneal_factor(iteration, p.iterations, p.anneal_fraction);
    }
    if (k >= p.K) return;
    Philox rng(p.seed, stream_id(Stream::Projection, iteration), static_cast<std::uint64_t>(k));
    Plan plan;
    plan.choice = choose_projection(rng, p.class_cdf, p.classes, p.instances, p.dim,
                                    p.toroidal != 0, p.axis_probability, k, p.K,
                                    threshold_share(iteration, p.iterations, p.growth));
    const DeviceClass& c = p.cls[plan.choice.class_index];
    p.picked[plan.choice.class_index] = 1;  // its target pool is drawn this iteration
    const std::uint32_t entries =
        static_cast<std::uint32_t>(kept_entry_count(c.weight, c.entries, plan.choice.z));
    plan.entries = entries;
    plan.m = c.pixel ? entries * static_cast<std::uint32_t>(p.spp) : entries;
    plan.spacing = plan.m ? kept_spacing(double(plan.m), p.dim) : 0.0;
    if (c.sampled && plan.m)
        plan.samples =
            static_cast<std::uint32_t>(target_sample_count(c.oversampling, plan.m, c.pool_size));
    double key_lo = 0, span = 0;
    for (int j = 0; j < p.dim; ++j) {
        const double t = plan.choice.theta[j];
        if (t < 0) key_lo += t;
        span += fabs(t);
    }
    plan.key_lo = key_lo;
    plan.key_scale = span > 0 ? 4294967296.0 / span : 0.0;
    const std::uint32_t size = plan.samples > plan.m ? plan.samples : plan.m;
    plan.tier = plan.m == 0 ? kTierNone : tier_of(size, p.tiers);
    p.plan[k] = plan;
    if (p.chunk > 0) {
        const int slot = k % p.chunk;
        const bool large = plan.tier == kTierLarge;
        const int b = static_cast<int>(slot * p.stride);
        p.seg_begin[k] = b;
        p.seg_end[k] = large ? b + static_cast<int>(plan.m) : b;
        if (p.tseg_begin) {
            const int tb = static_cast<int>(slot * p.target_stride);
            p.tseg_begin[k] = tb;
            p.tseg_end[k] = large ? tb + static_cast<int>(plan.samples) : tb;
        }
    }
}

// ---------------------------------------------------------------------------------------------
// Target pools: one sample per thread, each from its own counter (as the CPU draws them), for
// the classes the iteration's projections picked.
__global__ void pool_kernel(Params p, int t) {
    const std::uint32_t q = blockIdx.x * blockDim.x + threadIdx.x;
    const DeviceClass& c = p.cls[t];
    if (q >= c.pool_size || !p.picked[t]) return;
    Philox rng = pool_sample_rng(p.seed, p.state->iteration, t, q);
    double x[kMaxDimension];
    if (p.stratified) {
        double shift[kMaxDimension];
        pool_shift(p.seed, p.state->iteration, t, p.dim, shift);
        c.target.sample_stratified(rng, q, c.pool_size, shift, x);
    } else {
        c.target.sample(rng, x);
    }
    for (int j = 0; j < p.dim; ++j) c.pool[static_cast<std::size_t>(q) * p.dim + j] = x[j];
}

// ---------------------------------------------------------------------------------------------
// Block tiers: one block per projection, keys and values in registers and shared memory.
template <int THREADS, int ITEMS>
struct BlockTier {
    static constexpr int kCapacity = THREADS * ITEMS;
    using Sort = cub::BlockRadixSort<std::uint32_t, THREADS, ITEMS, std::uint32_t>;
    static constexpr std::size_t kSortBytes = (sizeof(typename Sort::TempStorage) + 15) / 16 * 16;
    static constexpr std::size_t kPlanBytes = (sizeof(Plan) + 15) / 16 * 16;
    static constexpr std::size_t shared_bytes(bool sampled) {
        return kSortBytes + kPlanBytes + (sampled ? kCapacity * sizeof(double) : 0);
    }
};

template <int THREADS, int ITEMS>
__global__ void __launch_bounds__(THREADS, 1) block_tier_kernel(Params p, int tier) {
    using Tier = BlockTier<THREADS, ITEMS>;
    using Sort = typename Tier::Sort;
    extern __shared__ __align__(16) unsigned char smem[];
    auto& temp = *reinterpret_cast<typename Sort::TempStorage*>(smem);
    Plan& plan = *reinterpret_cast<Plan*>(smem + Tier::kSortBytes);
    double* y = reinterpret_cast<double*>(smem + Tier::kSortBytes + Tier::kPlanBytes);

    const int k = blockIdx.x;
    if (p.plan[k].tier != tier) return;  // the same answer for the whole block
    if (threadIdx.x == 0) plan = p.plan[k];
    __syncthreads();
    const DeviceClass& c = p.cls[plan.choice.class_index];
    const std::uint32_t m = plan.m, N = plan.samples;
    const std::uint32_t r0 = threadIdx.x * ITEMS;  // blocked arrangement
    std::uint32_t keys[ITEMS], vals[ITEMS];

    if (N > 0) {  // sampled target: draw, project, sort, keep the sorted projections in y
#pragma unroll
        for (int i = 0; i < ITEMS; ++i) {
            const std::uint32_t q = r0 + i;
            vals[i] = q;
            keys[i] = kPadKey;
            if (q < N) {
                double t = target_projection(p, c, plan, q);
                y[q] = t;
                keys[i] = key_bits(plan, t);
            }
        }
        Sort(temp).Sort(keys, vals);
        double sorted[ITEMS];
#pragma unroll
        for (int i = 0; i < ITEMS; ++i) sorted[i] = r0 + i < N ? y[vals[i]] : 0.0;
        __syncthreads();
#pragma unroll
        for (int i = 0; i < ITEMS; ++i)
            if (r0 + i < N) y[r0 + i] = sorted[i];
        __syncthreads();  // y sorted; the sort's storage is free again
    }

#pragma unroll
    for (int i = 0; i < ITEMS; ++i) {
        const std::uint32_t r = r0 + i;
        vals[i] = r;
        keys[i] =
            r < m ? key_bits(plan, point_projection(p, plan, kept_point(c, plan, r, p.tile, p.spp)))
                  : kPadKey;
    }
    Sort(temp).Sort(keys, vals);

    if (r0 >= m) return;
    const double scale = offset_scale(p, c, m);
    if (N == 0) {
        const ProjectedUniformCube cube(plan.choice.theta, p.dim);
#pragma unroll
        for (int i = 0; i < ITEMS; ++i) {
            const std::uint32_t r = r0 + i;
            if (r < m) {
                TargetBin bin =
                    uniform_bin_at(cube, static_cast<int>(m), static_cast<int>(r), p.max_gamma);
                if (!p.offset_correction) bin.gamma = 1.0;
                const std::uint32_t idx = kept_point(c, plan, vals[i], p.tile, p.spp);
                accumulate(p, plan, idx, bin, scale);
            }
        }
    } else {
#pragma unroll
        for (int i = 0; i < ITEMS; ++i) {
            const std::uint32_t r = r0 + i;
            if (r < m) {
                TargetBin bin = sampled_bin(y, N, m, r, p.max_gamma);
                if (!p.offset_correction) bin.gamma = 1.0;
                const std::uint32_t idx = kept_point(c, plan, vals[i], p.tile, p.spp);
                accumulate(p, plan, idx, bin, scale);
            }
        }
    }
}

// Allows the tier the shared memory it needs (with sampled targets if they fit, else without)
// and records in `fit` the first tier that does not fit each case.
template <int THREADS, int ITEMS>
void configure_tier(int tier, int limit, TierLimits& fit) {
    using Tier = BlockTier<THREADS, ITEMS>;
    const int plain = static_cast<int>(Tier::shared_bytes(false));
    const int sampled = static_cast<int>(Tier::shared_bytes(true));
    if (sampled > limit && fit.sampled > tier) fit.sampled = tier;
    if (plain > limit && fit.plain > tier) fit.plain = tier;
    const int bytes = sampled <= limit ? sampled : plain <= limit ? plain : 0;
    if (bytes > 0)
        FSOT_CUDA_CHECK(cudaFuncSetAttribute(block_tier_kernel<THREADS, ITEMS>,
                                             cudaFuncAttributeMaxDynamicSharedMemorySize, bytes));
}

template <int THREADS, int ITEMS>
void launch_tier(const Params& p, int tier, bool sampled, cudaStream_t stream) {
    using Tier = BlockTier<THREADS, ITEMS>;
    block_tier_kernel<THREADS, ITEMS>
        <<<p.K, THREADS, Tier::shared_bytes(sampled), stream>>>(p, tier);
    FSOT_CUDA_CHECK_LAUNCH();
}

// The tiers: threads x items = kTierCapacity. More threads than items keeps a projection's
// latency short when K blocks do not fill the device.
#define FSOT_TIERS(X) X(0, 256, 4) X(1, 512, 4) X(2, 512, 8) X(3, 1024, 8) X(4, 1024, 16)

// ---------------------------------------------------------------------------------------------
// Large projections: keys into per-projection slots, a segmented sort, then offsets.
constexpr int kLargeThreads = 256;
constexpr int kLargeItems = 8;  // consecutive ranks per thread (edges shared between them)
constexpr int kLargeSpan = kLargeThreads * kLargeItems;

__global__ void __launch_bounds__(kLargeThreads) large_keys_kernel(Params p, int k0) {
    const int k = k0 + blockIdx.y;
    if (k >= p.K) return;
    const Plan& plan = p.plan[k];
    if (plan.tier != kTierLarge) return;
    const DeviceClass& c = p.cls[plan.choice.class_index];
    const std::size_t base = static_cast<std::size_t>(k - k0) * p.stride;
    for (std::uint32_t r = blockIdx.x * kLargeThreads + threadIdx.x; r < plan.m;
         r += gridDim.x * kLargeThreads) {
        p.keys[0][base + r] =
            key_bits(plan, point_projection(p, plan, kept_point(c, plan, r, p.tile, p.spp)));
        p.vals[0][base + r] = r;
    }
}

// The radix variant: every entry of every slot gets a key; entries past the kept set (and slots
// of projections that are not large) sort last within their slot.
__global__ void __launch_bounds__(kLargeThreads) large_keys64_kernel(Params p, int k0) {
    const int k = k0 + blockIdx.y;
    const Plan& plan = p.plan[k];
    const std::uint32_t m = plan.tier == kTierLarge ? plan.m : 0;
    const DeviceClass& c = p.cls[plan.choice.class_index];
    const std::size_t base = static_cast<std::size_t>(k - k0) * p.stride;
    const unsigned long long slot = static_cast<unsigned long long>(k - k0) << 32;
    for (std::uint32_t r = blockIdx.x * kLargeThreads + threadIdx.x; r < p.stride;
         r += gridDim.x * kLargeThreads) {
        const std::uint32_t key =
            r < m ? key_bits(plan, point_projection(p, plan, kept_point(c, plan, r, p.tile, p.spp)))
                  : kPadKey;
        p.keys64[0][base + r] = slot | key;
        p.vals[0][base + r] = r;
    }
}

__global__ void __launch_bounds__(kLargeThreads) large_target_kernel(Params p, int k0) {
    const int k = k0 + blockIdx.y;
    if (k >= p.K) return;
    const Plan& plan = p.plan[k];
    if (plan.tier != kTierLarge || plan.samples == 0) return;
    const DeviceClass& c = p.cls[plan.choice.class_index];
    const std::size_t base = static_cast<std::size_t>(k - k0) * p.target_stride;
    for (std::uint32_t q = blockIdx.x * kLargeThreads + threadIdx.x; q < plan.samples;
         q += gridDim.x * kLargeThreads) {
        double t = target_projection(p, c, plan, q);
        p.tproj[base + q] = t;
        p.tkeys[0][base + q] = key_bits(plan, t);
        p.tvals[0][base + q] = q;
    }
}

__global__ void __launch_bounds__(kLargeThreads) large_gather_kernel(Params p, int k0) {
    const int k = k0 + blockIdx.y;
    if (k >= p.K) return;
    const Plan& plan = p.plan[k];
    if (plan.tier != kTierLarge || plan.samples == 0) return;
    const std::size_t base = static_cast<std::size_t>(k - k0) * p.target_stride;
    for (std::uint32_t s = blockIdx.x * kLargeThreads + threadIdx.x; s < plan.samples;
         s += gridDim.x * kLargeThreads)
        p.tsorted[base + s] = p.tproj[base + p.tvals[1][base + s]];
}

__global__ void __launch_bounds__(kLargeThreads) large_offsets_kernel(Params p, int k0) {
    const int k = k0 + blockIdx.y;
    if (k >= p.K) return;
    const Plan& plan = p.plan[k];
    if (plan.tier != kTierLarge) return;
    const DeviceClass& c = p.cls[plan.choice.class_index];
    const std::uint32_t m = plan.m, N = plan.samples;
    const std::size_t base = static_cast<std::size_t>(k - k0) * p.stride;
    const double scale = offset_scale(p, c, m);
    for (std::uint32_t r0 = (blockIdx.x * kLargeThreads + threadIdx.x) * kLargeItems; r0 < m;
         r0 += gridDim.x * kLargeSpan) {
        if (N == 0) {
            const ProjectedUniformCube cube(plan.choice.theta, p.dim);
            for (int i = 0; i < kLargeItems && r0 + i < m; ++i) {
                const std::uint32_t r = r0 + i;
                TargetBin bin =
                    uniform_bin_at(cube, static_cast<int>(m), static_cast<int>(r), p.max_gamma);
                if (!p.offset_correction) bin.gamma = 1.0;
                const std::uint32_t idx = kept_point(c, plan, p.vals[1][base + r], p.tile, p.spp);
                accumulate(p, plan, idx, bin, scale);
            }
        } else {
            const double* y = p.tsorted + static_cast<std::size_t>(k - k0) * p.target_stride;
            for (int i = 0; i < kLargeItems && r0 + i < m; ++i) {
                const std::uint32_t r = r0 + i;
                TargetBin bin = sampled_bin(y, N, m, r, p.max_gamma);
                if (!p.offset_correction) bin.gamma = 1.0;
                const std::uint32_t idx = kept_point(c, plan, p.vals[1][base + r], p.tile, p.spp);
                accumulate(p, plan, idx, bin, scale);
            }
        }
    }
}

// ---------------------------------------------------------------------------------------------
// The step: mean offset over K, then step_point() (core/optimizer/point_step.h, the CPU's own rule)
// per point; squared displacement per block.
constexpr int kStepThreads = 256;

__device__ __forceinline__ double fixed_value(unsigned long long a) {
    return static_cast<double>(static_cast<long long>(a)) / kAccumulatorScale;
}

__global__ void __launch_bounds__(kStepThreads) step_kernel(Params p) {
    using Reduce = cub::BlockReduce<double, kStepThreads>;
    __shared__ typename Reduce::TempStorage temp;
    const double inv_k = 1.0 / p.K;
    PointStepRule rule = p.rule;
    rule.bias1 = p.state->adam_bias1;
    rule.bias2 = p.state->adam_bias2;
    rule.anneal = p.state->anneal;
    rule.iteration = p.state->iteration;
    double moved2 = 0;
    for (std::size_t i = blockIdx.x * kStepThreads + threadIdx.x; i < static_cast<std::size_t>(p.n);
         i += static_cast<std::size_t>(gridDim.x) * kStepThreads) {
        const std::size_t at = i * p.dim;
        double mean[kMaxDimension];
        for (int j = 0; j < p.dim; ++j) mean[j] = fixed_value(p.acc[at + j]) * inv_k;
        PointState state;
        state.adam_m = p.adam_m + at;
        state.adam_v = p.adam_v + at;
        if (p.weights) {
            state.velocity = p.velocity + at;
            state.back_offs = p.back_offs + i;
            state.weight = fixed_value(p.weights[2 * i]) * inv_k;
            state.spacing = fixed_value(p.weights[2 * i + 1]) * inv_k;
            state.index = i;
        }
        moved2 += step_point(rule, p.dim, mean, p.x + at, state);
    }
    const double block_sum = Reduce(temp).Sum(moved2);
    if (threadIdx.x == 0) p.partial[blockIdx.x] = block_sum;
}

// Sums the per-block partials in a fixed order and advances the iteration counter.
__global__ void __launch_bounds__(kStepThreads) finish_kernel(Params p) {
    using Reduce = cub::BlockReduce<double, kStepThreads>;
    __shared__ typename Reduce::TempStorage temp;
    double s = 0;
    for (int b = threadIdx.x; b < p.step_blocks; b += kStepThreads) s += p.partial[b];
    const double total = Reduce(temp).Sum(s);
    if (threadIdx.x == 0) {
        p.state->displacement = sqrt(total / double(p.n));
        *p.iteration = p.state->iteration + 1;
    }
}

__global__ void copy_xy_kernel(const double* x, int n, int dim, int first, float* dst,
                               std::size_t stride) {
    const int i = blockIdx.x * blockDim.x + threadIdx.x;
    if (i >= n) return;
    dst[i * stride] = static_cast<float>(x[static_cast<std::size_t>(i) * dim + first]);
    dst[i * stride + 1] = first + 1 < dim
                              ? static_cast<float>(x[static_cast<std::size_t>(i) * dim + first + 1])
                              : 0.5f;
}

cudaError_t segmented_sort(const Params& p, int k0, void* temp, std::size_t& temp_bytes,
                           bool target, cudaStream_t stream) {
    const int segments = p.chunk;
    if (!target) {
        return cub::DeviceSegmentedSort::StableSortPairs(
            temp, temp_bytes, p.keys[0], p.keys[1], p.vals[0], p.vals[1],
            static_cast<std::int64_t>(segments) * p.stride, segments, p.seg_begin + k0,
            p.seg_end + k0, stream);
    }
    return cub::DeviceSegmentedSort::StableSortPairs(
        temp, temp_bytes, p.tkeys[0], p.tkeys[1], p.tvals[0], p.tvals[1],
        static_cast<std::int64_t>(segments) * p.target_stride, segments, p.tseg_begin + k0,
        p.tseg_end + k0, stream);
}

}  // namespace

cudaError_t probe_kernel_image() {
    cudaFuncAttributes attributes{};
    return cudaFuncGetAttributes(&attributes, plan_kernel);
}

TierLimits configure_kernels(int shared_limit) {
    int device = 0, optin = 0;
    FSOT_CUDA_CHECK(cudaGetDevice(&device));
    FSOT_CUDA_CHECK(
        cudaDeviceGetAttribute(&optin, cudaDevAttrMaxSharedMemoryPerBlockOptin, device));
    if (shared_limit > 0 && shared_limit < optin) optin = shared_limit;
    TierLimits fit;
#define FSOT_CONFIGURE(i, T, I) configure_tier<T, I>(i, optin, fit);
    FSOT_TIERS(FSOT_CONFIGURE)
#undef FSOT_CONFIGURE
    return fit;
}

static cudaError_t radix_sort(const Params& p, int slots, void* temp, std::size_t& temp_bytes,
                              cudaStream_t stream) {
    return cub::DeviceRadixSort::SortPairs(
        temp, temp_bytes, p.keys64[0], p.keys64[1], p.vals[0], p.vals[1],
        static_cast<std::int64_t>(slots) * static_cast<std::int64_t>(p.stride), 0, 32 + p.slot_bits,
        stream);
}

std::size_t segmented_sort_temp_bytes(const Params& p) {
    if (p.chunk <= 0) return 0;
    std::size_t a = 0, b = 0;
    if (p.large_radix) {
        FSOT_CUDA_CHECK(radix_sort(p, p.chunk, nullptr, a, nullptr));
        if (p.tseg_begin) FSOT_CUDA_CHECK(segmented_sort(p, 0, nullptr, b, true, nullptr));
        return a > b ? a : b;
    }
    // The offsets must be valid device pointers even for the size query.
    FSOT_CUDA_CHECK(segmented_sort(p, 0, nullptr, a, false, nullptr));
    if (p.tseg_begin) FSOT_CUDA_CHECK(segmented_sort(p, 0, nullptr, b, true, nullptr));
    return a > b ? a : b;
}

void enqueue_iteration(const Params& p, const LaunchShape& shape, void* sort_temp,
                       std::size_t sort_temp_bytes, cudaStream_t stream) {
    FSOT_CUDA_CHECK(cudaMemsetAsync(p.picked, 0, p.classes, stream));
    plan_kernel<<<(p.K + 127) / 128, 128, 0, stream>>>(p);
    FSOT_CUDA_CHECK_LAUNCH();
    FSOT_CUDA_CHECK(cudaMemsetAsync(p.acc, 0, sizeof(unsigned long long) * p.n * p.dim, stream));
    if (p.weights)
        FSOT_CUDA_CHECK(
            cudaMemsetAsync(p.weights, 0, sizeof(unsigned long long) * p.n * 2, stream));
    for (const auto& pool : shape.pools) {
        pool_kernel<<<(pool.second + 255) / 256, 256, 0, stream>>>(p, pool.first);
        FSOT_CUDA_CHECK_LAUNCH();
    }

#define FSOT_LAUNCH(i, T, I) \
    if (i < p.tiers && shape.tier_used[i]) launch_tier<T, I>(p, i, shape.sampled, stream);
    FSOT_TIERS(FSOT_LAUNCH)
#undef FSOT_LAUNCH

    if (shape.large) {
        for (int k0 = 0; k0 < p.K; k0 += p.chunk) {
            const int ks = p.K - k0 < p.chunk ? p.K - k0 : p.chunk;
            const dim3 grid(static_cast<unsigned>((p.stride + kLargeThreads - 1) / kLargeThreads),
                            ks);
            std::size_t bytes = sort_temp_bytes;
            if (p.large_radix) {
                large_keys64_kernel<<<grid, kLargeThreads, 0, stream>>>(p, k0);
                FSOT_CUDA_CHECK_LAUNCH();
                FSOT_CUDA_CHECK(radix_sort(p, ks, sort_temp, bytes, stream));
            } else {
                large_keys_kernel<<<grid, kLargeThreads, 0, stream>>>(p, k0);
                FSOT_CUDA_CHECK_LAUNCH();
                FSOT_CUDA_CHECK(segmented_sort(p, k0, sort_temp, bytes, false, stream));
            }
            if (shape.large_sampled) {
                const dim3 tgrid(
                    static_cast<unsigned>((p.target_stride + kLargeThreads - 1) / kLargeThreads),
                    ks);
                large_target_kernel<<<tgrid, kLargeThreads, 0, stream>>>(p, k0);
                FSOT_CUDA_CHECK_LAUNCH();
                bytes = sort_temp_bytes;
                FSOT_CUDA_CHECK(segmented_sort(p, k0, sort_temp, bytes, true, stream));
                large_gather_kernel<<<tgrid, kLargeThreads, 0, stream>>>(p, k0);
                FSOT_CUDA_CHECK_LAUNCH();
            }
            const dim3 ogrid(static_cast<unsigned>((p.stride + kLargeSpan - 1) / kLargeSpan), ks);
            large_offsets_kernel<<<ogrid, kLargeThreads, 0, stream>>>(p, k0);
            FSOT_CUDA_CHECK_LAUNCH();
        }
    }

    step_kernel<<<p.step_blocks, kStepThreads, 0, stream>>>(p);
    FSOT_CUDA_CHECK_LAUNCH();
    finish_kernel<<<1, kStepThreads, 0, stream>>>(p);
    FSOT_CUDA_CHECK_LAUNCH();
}

void enqueue_copy_xy(const double* x, int n, int dim, int first, float* dst, std::size_t stride,
                     cudaStream_t stream) {
    copy_xy_kernel<<<(n + 255) / 256, 256, 0, stream>>>(x, n, dim, first, dst, stride);
    FSOT_CUDA_CHECK_LAUNCH();
}

}  // namespace fsot::gpu
