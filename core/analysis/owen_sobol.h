#pragma once
#include <cstddef>
#include <cstdint>

#include "core/point_set.h"

namespace fsot {

// The first n points of the Sobol sequence in [0,1)^dim (dim 1 to 8; Joe and Kuo's direction
// numbers), each coordinate Owen-scrambled: nested uniform scrambling, where bit b of a
// coordinate is flipped by a random bit that depends on the seed, the dimension, b and the b
// bits above it, and the bits below the 32nd are uniform random. A peer for integration error
// (paper Fig. 14): every prefix of 2^m points keeps the (0, m, 2)-net property of the first two
// dimensions and the stratification of every single one, and each point is uniform.
PointSet owen_scrambled_sobol(std::size_t n, int dim, std::uint64_t seed);

}  // namespace fsot
