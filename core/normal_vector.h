#pragma once
// Standard normal values by the Box-Muller transform, written once for host and device code:
// random directions (a normalised vector of them) in the optimizer, the analysis and the
// integrands.
#include <cmath>

#include "host_device.h"
#include "numbers.h"
#include "philox.h"

namespace fsot {

// dim independent standard normal values into v, two per pair of uniforms of rng: the first
// uniform sets the radius (1 - u keeps the logarithm finite), the second the angle.
FSOT_HOST_DEVICE inline void normal_vector(Philox& rng, int dim, double* v) {
    for (int j = 0; j < dim; j += 2) {
        const double r = sqrt(-2 * log(1 - rng.uniform())), a = 2 * kPi * rng.uniform();
        v[j] = r * cos(a);
        if (j + 1 < dim) v[j + 1] = r * sin(a);
    }
}

}  // namespace fsot
