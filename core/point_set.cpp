#include "core/point_set.h"

#include "core/philox.h"

namespace fsot {

PointSet white_noise(std::size_t n, int dim, unsigned long long seed) {
    PointSet points(n, dim);
    Philox rng(seed, stream_id(Stream::Init, 0), 0);
    for (double& x : points.coords) x = rng.uniform();
    return points;
}

}  // namespace fsot
