// The floor of an FSOT iteration's work: CUB sorting K segments of m (key, value) pairs, timed
// on the device with events, for `fsot bench-gpu`.
#include <algorithm>
#include <cub/device/device_radix_sort.cuh>
#include <cub/device/device_segmented_sort.cuh>
#include <vector>

#include "gpu/cuda_check.cuh"
#include "gpu/cuda_optimizer.h"
#include "gpu/device_buffer.cuh"

namespace fsot {
namespace {

__global__ void random_keys_kernel(std::uint32_t* keys, std::uint32_t* vals, int* begin, int* end,
                                   std::size_t total, int m, int K, std::uint32_t salt) {
    const std::size_t i = blockIdx.x * static_cast<std::size_t>(blockDim.x) + threadIdx.x;
    if (i < total) {
        std::uint32_t h = static_cast<std::uint32_t>(i) * 0x9E3779B1u ^ salt;
        h ^= h >> 16;
        h *= 0x85EBCA6Bu;
        h ^= h >> 13;
        h *= 0xC2B2AE35u;
        h ^= h >> 16;
        keys[i] = h;
        vals[i] = static_cast<std::uint32_t>(i % m);
    }
    if (i < static_cast<std::size_t>(K)) {
        begin[i] = static_cast<int>(i * m);
        end[i] = static_cast<int>((i + 1) * m);
    }
}

template <typename F>
double median_seconds(cudaStream_t s, int repeats, F&& call) {
    cudaEvent_t a, b;
    FSOT_CUDA_CHECK(cudaEventCreate(&a));
    FSOT_CUDA_CHECK(cudaEventCreate(&b));
    std::vector<double> t;
    for (int r = 0; r < repeats + 2; ++r) {
        FSOT_CUDA_CHECK(cudaEventRecord(a, s));
        call();
        FSOT_CUDA_CHECK(cudaEventRecord(b, s));
        FSOT_CUDA_CHECK(cudaEventSynchronize(b));
        float ms = 0;
        FSOT_CUDA_CHECK(cudaEventElapsedTime(&ms, a, b));
        if (r >= 2) t.push_back(ms * 1e-3);  // two warm-ups
    }
    cudaEventDestroy(a);
    cudaEventDestroy(b);
    std::sort(t.begin(), t.end());
    return t[t.size() / 2];
}

}  // namespace

SortFloor cuda_sort_floor(std::size_t m, int K, int repeats) {
    if (!cuda_device_present(nullptr)) throw Error("sort floor: no CUDA device is present");
    if (m < 2 || K < 1 || m * std::size_t(K) >= (std::size_t(1) << 31))
        throw Error("sort floor: need m >= 2, K >= 1 and K m < 2^31");
    gpu::Stream stream;
    cudaStream_t s = stream.get();
    const std::size_t total = m * K;
    gpu::DeviceBuffer<std::uint32_t> keys(total), keys_out(total), vals(total), vals_out(total);
    gpu::DeviceBuffer<int> begin(K), end(K);
    random_keys_kernel<<<static_cast<unsigned>((total + 255) / 256), 256, 0, s>>>(
        keys.data(), vals.data(), begin.data(), end.data(), total, static_cast<int>(m), K, 12345u);
    FSOT_CUDA_CHECK_LAUNCH();

    SortFloor out;
    // Segmented sort, in groups of at most 256 segments (as the optimizer calls it).
    const int chunk = std::min(K, 256);
    std::size_t seg_bytes = 0;
    FSOT_CUDA_CHECK(cub::DeviceSegmentedSort::SortPairs(
        nullptr, seg_bytes, keys.data(), keys_out.data(), vals.data(), vals_out.data(),
        static_cast<std::int64_t>(chunk) * m, chunk, begin.data(), end.data(), s));
    gpu::DeviceBuffer<unsigned char> seg_temp(seg_bytes);
    out.segmented_seconds = median_seconds(s, repeats, [&] {
        for (int k0 = 0; k0 < K; k0 += chunk) {
            const int ks = std::min(chunk, K - k0);
            std::size_t bytes = seg_bytes;
            FSOT_CUDA_CHECK(cub::DeviceSegmentedSort::SortPairs(
                seg_temp.data(), bytes, keys.data(), keys_out.data(), vals.data(), vals_out.data(),
                static_cast<std::int64_t>(ks) * m, ks, begin.data() + k0, end.data() + k0, s));
        }
    });
    // One device-wide radix sort of all K m pairs (a lower bound on sorting that many keys).
    std::size_t radix_bytes = 0;
    FSOT_CUDA_CHECK(cub::DeviceRadixSort::SortPairs(nullptr, radix_bytes, keys.data(),
                                                    keys_out.data(), vals.data(), vals_out.data(),
                                                    total, 0, 32, s));
    gpu::DeviceBuffer<unsigned char> radix_temp(radix_bytes);
    out.radix_seconds = median_seconds(s, repeats, [&] {
        std::size_t bytes = radix_bytes;
        FSOT_CUDA_CHECK(cub::DeviceRadixSort::SortPairs(radix_temp.data(), bytes, keys.data(),
                                                        keys_out.data(), vals.data(),
                                                        vals_out.data(), total, 0, 32, s));
    });
    return out;
}

}  // namespace fsot
