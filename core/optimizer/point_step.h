#pragma once
// How one point moves at the end of an iteration, written once for the CPU and CUDA backends:
// the K projections' offsets (the negative gradient of the sliced W2 loss, eq. 7) become a
// displacement by the bounded rule, SGD or Adam, and the moved point is put back into the domain.
// Both backends call step_point() for every point, so a change of the rule cannot make them
// drift apart.
//
// The bounded rule (the default; docs/algorithm.md "The step rule" has the measurements):
//   1. Normalised direction. Each projection that keeps point i adds an offset
//      w (b - p) theta with weight w = gamma * scale (eq. 14 and 16, scale = m/n or 1). The
//      step divides the sum of the offsets by the sum of their weights W_i: the point moves to
//      the weighted mean of its 1D targets, times d (E[theta theta^T] = I/d), times eta. This is
//      SGD preconditioned by the trace of the point's Gauss-Newton Hessian, sum w theta theta^T:
//      the offset correction of tiny bins (gamma up to max_offset_correction), the kept
//      fraction and how often a point is kept (a ramp's tail points: rarely) no longer scale
//      the step, so neither peaked targets nor small subclasses can make it overshoot.
//   2. Heavy-ball momentum (velocity v = beta v + step): multi-class problems converge slowly
//      along modes that move many points together; momentum integrates them.
//   3. Annealing: over the last `anneal` fraction of the scene's iterations the step shrinks
//      geometrically to kAnnealFloor of itself, which removes the stochastic jitter that a
//      constant step leaves.
//   3b. Thermal jitter (scenes that anneal): every iteration each point also moves by a Gaussian
//      of kThermalJitter of the whole set's spacing n^(-1/d), times the annealing factor, and
//      times its full step d eta (with its back-off) where that is below 1. The rule's own
//      gradient noise fades as the set converges, and a set that converges far in the bounded
//      square freezes into a lattice that grows from the faces (rows along every face, square
//      rings), which the low-frequency power cannot see; a jitter in spacings keeps it irregular
//      whatever eta, and annealing it with the step removes it at the end (docs/algorithm.md
//      "The bounded rule and the lattice"). The lattice that forms is the whole set's, so the
//      jitter is in its spacing, not in h_i, which leans to the larger spacings of a point's
//      small subsets (placement's h_i: 1.5 times its union's spacing; two-class's halves 1.28
//      times). Its draws are Philox keyed by seed, iteration and point.
//   4. A bound and a back-off: |v| is at most kSpacingBound times the point's spacing h_i, the
//      weighted mean over its projections of m^(-1/d) (the spacing of m points in the unit
//      cube), so no step can throw a point across the domain; and when the velocity turns back
//      while longer than kOscillationLimit spacings (an oscillation: the step is too large for
//      this point), the point's own step multiplier halves. So any step size is safe: a
//      diverging point backs off to a step it can take, never onto a face.
//   5. Faces (bounded domain): a step that would leave the cube goes half-way to the face
//      instead, and the velocity becomes that step.
#include <cmath>
#include <cstdint>

#include "core/host_device.h"
#include "core/normal_vector.h"
#include "core/philox.h"
#include "core/scene.h"

namespace fsot {

inline constexpr double kAnnealFloor = 0.05;  // the step at the end of the annealing, relative
inline constexpr double kSpacingBound = 4.0;  // |displacement| <= kSpacingBound * h_i per iteration
inline constexpr double kOscillationLimit = 1.0;  // spacings: a wider oscillation backs off
inline constexpr double kBackOff = 0.5;         // multiplier of a point's step after an oscillation
inline constexpr double kThermalJitter = 0.05;  // spacings: the jitter's deviation at the full step

// The step rule as plain data (point_step_rule() below), so device code can take it by value.
struct PointStepRule {
    StepRule rule = StepRule::Bounded;
    bool toroidal = false;  // wrap coordinates into [0, 1); else clamp to [0, 1]
    double step_size = 1;   // eta
    double beta1 = 0.9, beta2 = 0.99, epsilon = 1e-8;  // Adam
    // Adam's bias corrections 1 - beta^t for the iteration being stepped (adam_bias()).
    double bias1 = 1, bias2 = 1;
    double momentum = 0.9;  // bounded
    double full_step = 2;   // bounded: d, the full step of a normalised direction
    // bounded: the annealing's factor for the iteration being stepped (anneal_factor()).
    double anneal = 1;
    // bounded: the thermal jitter (on where the scene anneals), drawn from the scene's seed and
    // the iteration being stepped.
    bool thermal_jitter = false;
    double jitter_spacing = 0;  // bounded: n^(-1/d), the spacing of all n points of the scene
    std::uint64_t seed = 0, iteration = 0;
};

// The spacing m^(-1/d) of m points in the unit cube, which the bounded rule's bound averages and
// the thermal jitter is measured in.
FSOT_HOST_DEVICE inline double kept_spacing(double m, int dim) { return pow(m, -1.0 / dim); }

// Sets the bias corrections of `rule` for 0-based iteration `iteration` (t = iteration + 1).
FSOT_HOST_DEVICE inline void adam_bias(PointStepRule& rule, std::uint64_t iteration) {
    const double t = static_cast<double>(iteration + 1);
    rule.bias1 = 1 - pow(rule.beta1, t);
    rule.bias2 = 1 - pow(rule.beta2, t);
}

// The bounded rule's step factor for 0-based iteration `iteration` of `iterations`: 1, then
// over the last `fraction` of the iterations kAnnealFloor^s with s going from 0 to 1; after
// `iterations` (the studio runs on) it stays at kAnnealFloor.
FSOT_HOST_DEVICE inline double anneal_factor(std::uint64_t iteration, int iterations,
                                             double fraction) {
    if (!(fraction > 0) || iterations <= 0) return 1;
    const double start = (1 - fraction) * iterations, length = fraction * iterations;
    const double t = static_cast<double>(iteration);
    if (t <= start) return 1;
    const double s = length > 0 ? (t - start) / length : 1;
    return pow(kAnnealFloor, s < 1 ? s : 1);
}

// The rule of a scene's optimizer settings and domain (factors of the first iteration).
inline PointStepRule point_step_rule(const Scene& scene) {
    const OptimizerSettings& o = scene.optimizer;
    PointStepRule r;
    r.rule = o.rule;
    r.toroidal = scene.domain.boundary == Boundary::Toroidal;
    r.step_size = o.step_size;
    r.beta1 = o.adam_beta1;
    r.beta2 = o.adam_beta2;
    r.epsilon = o.adam_epsilon;
    r.momentum = o.momentum;
    r.full_step = scene.domain.dim;
    adam_bias(r, 0);
    r.anneal = anneal_factor(0, o.iterations, o.anneal);
    r.thermal_jitter = o.anneal > 0;
    r.jitter_spacing = kept_spacing(static_cast<double>(scene.points.count), scene.domain.dim);
    r.seed = o.seed;
    return r;
}

// What a point carries between iterations and what the iteration measured for it. Pointers are
// to the point's own entries (dim each; one for `back_offs`); those a rule does not use may be
// null.
struct PointState {
    double* adam_m = nullptr;  // Adam moments
    double* adam_v = nullptr;
    double* velocity = nullptr;   // bounded: v
    double* back_offs = nullptr;  // bounded: how often the point backed off (0 at the start)
    double weight = 0;   // bounded: the weights w of this iteration's offsets, summed, over K
    double spacing = 0;  // bounded: w * kept_spacing(m) of the same projections, summed, over K
    std::uint64_t index = 0;  // bounded: the point's index (its jitter's Philox counter)
};

// Adds the bounded rule's thermal jitter to the displacement `delta`: dim Gaussians whose
// squared lengths sum to sigma^2 on average, drawn for this point and iteration.
FSOT_HOST_DEVICE inline void add_thermal_jitter(const PointStepRule& rule, int dim,
                                                std::uint64_t index, double sigma, double* delta) {
    Philox rng(rule.seed, stream_id(Stream::Jitter, rule.iteration), index);
    double z[kMaxDimension];
    normal_vector(rng, dim, z);
    const double per_coordinate = sigma / sqrt(static_cast<double>(dim));
    for (int j = 0; j < dim; ++j) delta[j] += per_coordinate * z[j];
}

// Moves the point x (dim coordinates, changed in place) by D, the mean of its offsets over the K
// projections (the bounded rule divides it by state.weight, a mean over K as well, so K
// cancels). Returns the squared length of the displacement made, after the wrap or clamp.
FSOT_HOST_DEVICE inline double step_point(const PointStepRule& rule, int dim, const double* D,
                                          double* x, const PointState& state) {
    double delta[kMaxDimension];
    if (rule.rule == StepRule::Bounded) {
        if (!(state.weight > 0)) return 0;  // kept by no projection: no information, no move
        double* v = state.velocity;
        const double backed_off = pow(kBackOff, *state.back_offs);
        const double gain =
            rule.full_step * rule.step_size * rule.anneal * backed_off / state.weight;
        double norm2 = 0, turn = 0;
        for (int j = 0; j < dim; ++j) {
            const double before = v[j];
            v[j] = rule.momentum * v[j] + gain * D[j];
            norm2 += v[j] * v[j];
            turn += before * v[j];
        }
        const double spacing = state.spacing / state.weight, bound = kSpacingBound * spacing;
        // An oscillation (the velocity turned back) wider than the oscillation limit: this
        // point's step is too large for it.
        if (turn < 0 && norm2 > kOscillationLimit * kOscillationLimit * spacing * spacing) {
            *state.back_offs += 1;
        }
        if (norm2 > bound * bound) {
            const double cut = bound / sqrt(norm2);
            for (int j = 0; j < dim; ++j) v[j] *= cut;
        }
        for (int j = 0; j < dim; ++j) delta[j] = v[j];
        if (rule.thermal_jitter) {
            const double full = rule.full_step * rule.step_size * backed_off;
            add_thermal_jitter(
                rule, dim, state.index,
                kThermalJitter * rule.anneal * (full < 1 ? full : 1.0) * rule.jitter_spacing,
                delta);
            // the bound holds for the displacement with its jitter as well
            double jittered2 = 0;
            for (int j = 0; j < dim; ++j) jittered2 += delta[j] * delta[j];
            if (jittered2 > bound * bound) {
                const double cut = bound / sqrt(jittered2);
                for (int j = 0; j < dim; ++j) delta[j] *= cut;
            }
        }
    } else {
        for (int j = 0; j < dim; ++j) {
            if (rule.rule == StepRule::Sgd) {
                delta[j] = rule.step_size * D[j];
            } else {
                const double g = -D[j];
                double* m = state.adam_m;
                double* s = state.adam_v;
                m[j] = rule.beta1 * m[j] + (1 - rule.beta1) * g;
                s[j] = rule.beta2 * s[j] + (1 - rule.beta2) * g * g;
                delta[j] = -rule.step_size * (m[j] / rule.bias1) /
                           (sqrt(s[j] / rule.bias2) + rule.epsilon);
            }
        }
    }
    double moved2 = 0;
    for (int j = 0; j < dim; ++j) {
        const double old = x[j];
        double v = old + delta[j];
        if (rule.toroidal) {
            v -= floor(v);
            if (v >= 1.0) v = 0.0;  // -tiny rounds up to exactly 1
        } else if (v < 0.0 || v > 1.0) {
            // Points only leave the cube by overshooting: every bin mean lies inside it. The
            // bounded rule moves such a point half-way to the face it would cross, and its
            // velocity becomes the step it took, so neither the clamp nor momentum can pin it to
            // the face; sgd and Adam clamp onto the face.
            if (rule.rule == StepRule::Bounded) {
                v = v < 0.0 ? 0.5 * old : 0.5 * (old + 1.0);
                state.velocity[j] = v - old;
            } else {
                v = v < 0.0 ? 0.0 : 1.0;
            }
        }
        moved2 += (v - old) * (v - old);
        x[j] = v;
    }
    return moved2;
}

}  // namespace fsot
