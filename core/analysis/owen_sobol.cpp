#include "core/analysis/owen_sobol.h"

#include <array>

#include "core/error.h"

namespace fsot {
namespace {

constexpr int kBits = 32;
constexpr int kMaxSobolDimension = 8;

// Primitive polynomials and initial direction numbers of dimensions 2..8 (Joe and Kuo 2008,
// new-joe-kuo-6.21201): degree s, coefficients a (the inner bits), m_1..m_s. Dimension 1 is the
// van der Corput sequence.
struct Polynomial {
    int s;
    unsigned a;
    std::array<unsigned, 5> m;
};
constexpr Polynomial kPolynomials[kMaxSobolDimension - 1] = {
    {1, 0, {1}},          {2, 1, {1, 3}},        {3, 1, {1, 3, 1}},        {3, 2, {1, 1, 1}},
    {4, 1, {1, 1, 3, 3}}, {4, 4, {1, 3, 5, 13}}, {5, 2, {1, 1, 5, 5, 17}},
};

// v[k] = m_k 2^(32 - k) (k = 1..32, stored from 0): column k of the generator matrix.
std::array<std::uint32_t, kBits> direction_numbers(int d) {
    std::array<std::uint32_t, kBits> v{};
    if (d == 0) {
        for (int k = 0; k < kBits; ++k) v[k] = std::uint32_t(1) << (kBits - 1 - k);
        return v;
    }
    const Polynomial& p = kPolynomials[d - 1];
    for (int k = 0; k < p.s; ++k) v[k] = p.m[k] << (kBits - 1 - k);
    for (int k = p.s; k < kBits; ++k) {
        std::uint32_t x = v[k - p.s] ^ (v[k - p.s] >> p.s);
        for (int j = 1; j < p.s; ++j)
            if ((p.a >> (p.s - 1 - j)) & 1u) x ^= v[k - j];
        v[k] = x;
    }
    return v;
}

// A 64-bit mix (the finaliser of splitmix64): different inputs give independent-looking bits.
std::uint64_t mix(std::uint64_t x) {
    x ^= x >> 30;
    x *= 0xbf58476d1ce4e5b9ull;
    x ^= x >> 27;
    x *= 0x94d049bb133111ebull;
    return x ^ (x >> 31);
}

// Nested uniform scrambling of one 32-bit coordinate: bit b (from the top) is flipped by a bit
// drawn from the b bits above it, so points sharing a prefix get the same permutation below it.
std::uint32_t owen_scramble(std::uint32_t x, std::uint64_t key) {
    std::uint32_t out = 0;
    for (int b = 0; b < kBits; ++b) {
        const std::uint64_t prefix = b == 0 ? 0 : std::uint64_t(x >> (kBits - b));
        const std::uint64_t h = mix(key ^ mix((std::uint64_t(b) << 40) ^ prefix));
        const std::uint32_t bit = ((x >> (kBits - 1 - b)) ^ std::uint32_t(h)) & 1u;
        out |= bit << (kBits - 1 - b);
    }
    return out;
}

}  // namespace

PointSet owen_scrambled_sobol(std::size_t n, int dim, std::uint64_t seed) {
    if (dim < 1 || dim > kMaxSobolDimension)
        throw Error("Owen-scrambled Sobol: dimension must be 1 to 8");
    if (n > (std::size_t(1) << kBits)) throw Error("Owen-scrambled Sobol: at most 2^32 points");
    PointSet p(n, dim);
    for (int d = 0; d < dim; ++d) {
        const std::array<std::uint32_t, kBits> v = direction_numbers(d);
        const std::uint64_t key = mix(seed * 0x9e3779b97f4a7c15ull + std::uint64_t(d) + 1);
        std::uint32_t x = 0;  // Gray-code order: point i differs from i - 1 by one column
        for (std::size_t i = 0; i < n; ++i) {
            if (i > 0) {
                int c = 0;
                while (((i >> c) & 1u) == 0) ++c;
                x ^= v[c];
            }
            // Gray-code order visits the same points as the natural one within every 2^m block.
            const std::uint32_t s = owen_scramble(x, key);
            const std::uint64_t low = mix(key ^ mix(0xfeedull ^ (std::uint64_t(x) << 1)));
            const double below = double(low >> 11) * 0x1.0p-53;  // bits below 2^-32: uniform
            p.at(i, d) = (double(s) + below) * 0x1.0p-32;
        }
    }
    return p;
}

}  // namespace fsot
