#pragma once
// Which points a projection keeps (class_members.h), as functions of plain arrays written once
// for the CPU and CUDA backends: the kept prefix of a class's members, the point index of a
// pixel-kernel class's kept entry, and how many target samples the kept set is matched with.
#include <cmath>
#include <cstddef>
#include <cstdint>

#include "core/host_device.h"

namespace fsot {

// Entries with w > z among `entries` weights in decreasing order: binary search for the first
// entry with w <= z, which ends the prefix.
FSOT_HOST_DEVICE inline std::size_t kept_entry_count(const double* weight, std::size_t entries,
                                                     double z) {
    std::size_t lo = 0, hi = entries;
    while (lo < hi) {
        const std::size_t mid = lo + (hi - lo) / 2;
        if (weight[mid] <= z)
            hi = mid;
        else
            lo = mid + 1;
    }
    return lo;
}

// Point index of kept point r of a pixel-kernel class drawn at pixel `instance` of a T x T tile
// with spp samples per pixel: sample r % spp of the pixel at offset (dx, dy)[r / spp] from it,
// wrapped around the tile.
FSOT_HOST_DEVICE inline std::uint32_t pixel_kept_point(const std::int32_t* dx,
                                                       const std::int32_t* dy, int tile, int spp,
                                                       std::uint32_t instance, std::size_t r) {
    const std::size_t e = r / spp;
    const int s = static_cast<int>(r % spp);
    const int px = static_cast<int>(instance % tile), py = static_cast<int>(instance / tile);
    const int qx = ((px + dx[e]) % tile + tile) % tile;
    const int qy = ((py + dy[e]) % tile + tile) % tile;
    return static_cast<std::uint32_t>((qy * tile + qx) * spp + s);
}

// Target samples N a projection of m kept points is matched with: ceil(c m), at most the class's
// pool of this iteration (appendix B: N >= m samples per projection).
FSOT_HOST_DEVICE inline std::size_t target_sample_count(double oversampling, std::size_t m,
                                                        std::size_t pool) {
    const double want = ceil(oversampling * double(m));
    return want < double(pool) ? static_cast<std::size_t>(want) : pool;
}

}  // namespace fsot
