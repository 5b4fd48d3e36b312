#pragma once
#include <cstdint>

#include "host_device.h"

namespace fsot {

// Philox4x32-10 (Salmon et al. 2011): a counter-based generator, so every projection of
// every iteration has its own stream (key = seed, counter = iteration/projection/draw)
// and CPU threads and GPU blocks draw the same numbers without shared state.
struct Philox {
    std::uint32_t key[2];
    std::uint32_t ctr[4];
    std::uint32_t out[4];
    int used = 4;

    Philox() = default;  // for arrays of generators, each assigned before its first draw
    FSOT_HOST_DEVICE Philox(std::uint64_t seed, std::uint64_t stream_hi, std::uint64_t stream_lo) {
        key[0] = static_cast<std::uint32_t>(seed);
        key[1] = static_cast<std::uint32_t>(seed >> 32);
        ctr[0] = 0;
        ctr[1] = static_cast<std::uint32_t>(stream_lo);
        ctr[2] = static_cast<std::uint32_t>(stream_lo >> 32) ^
                 static_cast<std::uint32_t>(stream_hi << 8);
        ctr[3] = static_cast<std::uint32_t>(stream_hi);
        out[0] = out[1] = out[2] = out[3] = 0;
    }

    FSOT_HOST_DEVICE static void mulhilo(std::uint32_t a, std::uint32_t b, std::uint32_t& hi,
                                         std::uint32_t& lo) {
        std::uint64_t p = static_cast<std::uint64_t>(a) * b;
        hi = static_cast<std::uint32_t>(p >> 32);
        lo = static_cast<std::uint32_t>(p);
    }

    FSOT_HOST_DEVICE void refill() {
        std::uint32_t c0 = ctr[0], c1 = ctr[1], c2 = ctr[2], c3 = ctr[3];
        std::uint32_t k0 = key[0], k1 = key[1];
        for (int round = 0; round < 10; ++round) {
            std::uint32_t hi0, lo0, hi1, lo1;
            mulhilo(0xD2511F53u, c0, hi0, lo0);
            mulhilo(0xCD9E8D57u, c2, hi1, lo1);
            std::uint32_t n0 = hi1 ^ c1 ^ k0, n1 = lo1, n2 = hi0 ^ c3 ^ k1, n3 = lo0;
            c0 = n0;
            c1 = n1;
            c2 = n2;
            c3 = n3;
            k0 += 0x9E3779B9u;
            k1 += 0xBB67AE85u;
        }
        out[0] = c0;
        out[1] = c1;
        out[2] = c2;
        out[3] = c3;
        ++ctr[0];
        used = 0;
    }

    FSOT_HOST_DEVICE std::uint32_t next_u32() {
        if (used == 4) refill();
        return out[used++];
    }

    // Uniform double in [0,1) with 53 random bits.
    FSOT_HOST_DEVICE double uniform() {
        std::uint64_t hi = next_u32() >> 5, lo = next_u32() >> 6;
        return (hi * 67108864.0 + lo) * (1.0 / 9007199254740992.0);
    }

    // Uniform float in [0,1) with 24 random bits.
    FSOT_HOST_DEVICE float uniformf() { return (next_u32() >> 8) * (1.0f / 16777216.0f); }
};

// Streams used by the optimizer; keeping them named avoids accidental reuse.
enum class Stream : std::uint64_t {
    Projection = 1,
    Target = 2,
    Init = 3,
    Analysis = 4,
    Jitter = 5
};

FSOT_HOST_DEVICE inline std::uint64_t stream_id(Stream s, std::uint64_t a) {
    return (static_cast<std::uint64_t>(s) << 56) ^ a;
}

}  // namespace fsot
