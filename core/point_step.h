#pragma once
// How one point moves at the end of an iteration, written once for the CPU and CUDA backends:
// the mean of the K projections' offsets (the negative gradient of the sliced W2 loss, eq. 7)
// becomes a displacement by SGD or Adam, and the moved point is put back into the domain.
// Both backends call step_point() for every point, so a change of the rule cannot make them
// drift apart.
#include <cmath>
#include <cstdint>

#include "host_device.h"
#include "scene.h"

namespace fsot {

// The step rule as plain data (point_step_rule() below), so device code can take it by value.
// Rules that need more (a bound per point, say) add fields here and read them in step_point().
struct PointStepRule {
    bool adam = false;      // else SGD
    bool toroidal = false;  // wrap coordinates into [0, 1); else clamp to [0, 1]
    double step_size = 1;   // eta
    double beta1 = 0.9, beta2 = 0.99, epsilon = 1e-8;  // Adam
    // Adam's bias corrections 1 - beta^t for the iteration being stepped (adam_bias()).
    double bias1 = 1, bias2 = 1;
};

// Sets the bias corrections of `rule` for 0-based iteration `iteration` (t = iteration + 1).
FSOT_HOST_DEVICE inline void adam_bias(PointStepRule& rule, std::uint64_t iteration) {
    const double t = static_cast<double>(iteration + 1);
    rule.bias1 = 1 - pow(rule.beta1, t);
    rule.bias2 = 1 - pow(rule.beta2, t);
}

// The rule of a scene's optimizer settings and domain (bias corrections of the first iteration).
inline PointStepRule point_step_rule(const Scene& scene) {
    const OptimizerSettings& o = scene.optimizer;
    PointStepRule r;
    r.adam = o.rule == StepRule::Adam;
    r.toroidal = scene.domain.boundary == Boundary::Toroidal;
    r.step_size = o.step_size;
    r.beta1 = o.adam_beta1;
    r.beta2 = o.adam_beta2;
    r.epsilon = o.adam_epsilon;
    adam_bias(r, 0);
    return r;
}

// Moves the point x (dim coordinates, changed in place) by its mean offset D (the K offsets'
// sum over K). adam_m and adam_v are the point's moments (dim each; read and written with Adam
// only, may be null with SGD). Returns the squared length of the displacement made, after the
// wrap or clamp.
FSOT_HOST_DEVICE inline double step_point(const PointStepRule& rule, int dim, const double* D, double* x,
                                          double* adam_m, double* adam_v) {
    double moved2 = 0;
    for (int j = 0; j < dim; ++j) {
        double delta;
        if (!rule.adam) {
            delta = rule.step_size * D[j];
        } else {
            const double g = -D[j];
            adam_m[j] = rule.beta1 * adam_m[j] + (1 - rule.beta1) * g;
            adam_v[j] = rule.beta2 * adam_v[j] + (1 - rule.beta2) * g * g;
            delta = -rule.step_size * (adam_m[j] / rule.bias1) / (sqrt(adam_v[j] / rule.bias2) + rule.epsilon);
        }
        const double old = x[j];
        double v = old + delta;
        if (rule.toroidal) {
            v -= floor(v);
            if (v >= 1.0) v = 0.0;  // -tiny rounds up to exactly 1
        } else {
            // Points only leave the cube by overshooting: every bin mean lies inside it.
            v = v < 0.0 ? 0.0 : v > 1.0 ? 1.0 : v;
        }
        moved2 += (v - old) * (v - old);
        x[j] = v;
    }
    return moved2;
}

}  // namespace fsot
