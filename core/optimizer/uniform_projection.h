#pragma once
// The projection of the uniform distribution on [0,1]^d onto a direction theta, in closed form.
//
// Y = theta . X with X ~ U[0,1]^d equals offset + S, S = sum_j a_j U_j with a_j = |theta_j| and
// U_j ~ U[0,1] independent (offset = sum_j min(theta_j, 0)). S is a weighted Irwin-Hall sum:
//   F(s) = 1 / (d! prod a_j) * sum_{A subset {1..d}} (-1)^|A| (s - a_A)_+^d
//   G(s) = int_0^s F = 1 / ((d+1)! prod a_j) * sum_A (-1)^|A| (s - a_A)_+^(d+1)
//   M(s) = int_0^s t dF(t) = s F(s) - G(s)
// so the bins of equal mass 1/m have edges e_j = F^-1(j/m) and exact means
// b_j = m (M(e_j) - M(e_{j-1})) (paper eq. 15's integral of the inverse CDF), and no target is
// ever sampled. The paper leaves analytic projections as future work.
//
// Numerics: the alternating sum cancels when some a_j are tiny, so components below a
// tolerance are dropped (they move S by at most a_j; their mean a_j / 2 goes into the offset),
// S is symmetric about L/2 (L = sum a_j) so everything is evaluated on the nearer half, and
// all arithmetic is double. Tests compare against numerical integration for d = 1..8.
#include <cmath>

#include "core/dimension.h"
#include "core/host_device.h"

namespace fsot {

struct ProjectedUniformCube {
    int d = 0;                // components kept
    double a[kMaxDimension];  // kept |theta_j|
    double offset = 0;        // Y = offset + S
    double length = 0;        // L = sum of kept a_j (S in [0, L])
    double norm = 1;          // d! * prod a_j

    FSOT_HOST_DEVICE ProjectedUniformCube(const double* theta, int dim) {
        double total = 0;
        for (int j = 0; j < dim; ++j) total += fabs(theta[j]);
        // Relative tolerance: in d <= 2 the closed forms stay accurate to ~1e-9 relative; in
        // higher d the 2^d-term sum loses more digits, so drop a little more.
        const double tol = total * (dim <= 2 ? 1e-9 : 1e-5);
        for (int j = 0; j < dim; ++j) {
            double t = theta[j], aj = fabs(t);
            if (t < 0) offset += t;
            if (aj <= tol) {
                offset += aj * 0.5;
                continue;
            }
            a[d++] = aj;
            length += aj;
        }
        norm = 1;
        for (int j = 0; j < d; ++j) norm *= a[j] * (j + 1);
        if (d == 2 && a[0] > a[1]) {
            double t = a[0];
            a[0] = a[1];
            a[1] = t;
        }
    }

    // sum_A (-1)^|A| (s - a_A)_+^p, visiting subsets in Gray-code order.
    FSOT_HOST_DEVICE double alternating_sum(double s, int p) const {
        double sum = 0, sub = 0;
        int parity = 0;
        const unsigned count = 1u << d;
        for (unsigned k = 0; k < count; ++k) {
            if (k > 0) {
                int bit = 0;  // the bit that flips from gray(k-1) to gray(k): lowest set bit of k
                while (!((k >> bit) & 1u)) ++bit;
                bool on = ((k ^ (k >> 1)) >> bit) & 1u;
                sub += on ? a[bit] : -a[bit];
                parity ^= 1;
            }
            double t = s - sub;
            if (t > 0) {
                double v = t;
                for (int q = 1; q < p; ++q) v *= t;
                sum += parity ? -v : v;
            }
        }
        return sum;
    }

    // CDF and partial first moment of S on the lower half (s <= L/2), where cancellation is mild.
    // d = 1 and 2 (the common case) use the uniform and trapezoid closed forms directly.
    FSOT_HOST_DEVICE double cdf_lower(double s) const {
        if (s <= 0) return 0;
        if (d == 0) return 1;
        if (d == 1) return s / a[0];
        if (d == 2) return s <= a[0] ? s * s / (2 * a[0] * a[1]) : (s - 0.5 * a[0]) / a[1];
        return alternating_sum(s, d) / norm;
    }
    FSOT_HOST_DEVICE double moment_lower(double s) const {
        if (s <= 0 || d == 0) return 0;
        if (d == 1) return s * s / (2 * a[0]);
        if (d == 2) {
            double lo = a[0], hi = a[1];
            if (s <= lo) return s * s * s / (3 * lo * hi);
            return lo * lo / (3 * hi) + (s * s - lo * lo) / (2 * hi);
        }
        double F = alternating_sum(s, d) / norm;
        double G = alternating_sum(s, d + 1) / (norm * (d + 1));
        return s * F - G;
    }

    // F(y) = P(Y <= y).
    FSOT_HOST_DEVICE double cdf(double y) const {
        double s = y - offset;
        if (d == 0) return s >= 0 ? 1.0 : 0.0;
        if (s <= 0) return 0;
        if (s >= length) return 1;
        return s <= 0.5 * length ? cdf_lower(s) : 1 - cdf_lower(length - s);
    }

    // M(y) = E[Y ; Y <= y] = int_{-inf}^{y} t dF(t).
    FSOT_HOST_DEVICE double partial_moment(double y) const { return partial_moment(y, cdf(y)); }
    // The same where F(y) = u is already known (y a quantile): saves an evaluation of F.
    FSOT_HOST_DEVICE double partial_moment(double y, double u) const {
        double s = y - offset;
        if (d == 0) return s >= 0 ? offset : 0.0;
        double Ms;
        if (s <= 0) return 0;
        if (s >= length)
            Ms = 0.5 * length;
        else if (s <= 0.5 * length)
            Ms = moment_lower(s);
        else {
            // int_s^L t f(t) dt = L F(L - s) - M(L - s) by the symmetry t -> L - t
            double r = length - s;
            Ms = 0.5 * length - (length * cdf_lower(r) - moment_lower(r));
        }
        return Ms + offset * u;
    }

    // Density of S on the lower half.
    FSOT_HOST_DEVICE double density_lower(double s) const {
        if (s <= 0) return 0;
        if (d == 1) return 1 / a[0];
        if (d == 2) return s <= a[0] ? s / (a[0] * a[1]) : 1 / a[1];
        return alternating_sum(s, d - 1) * d / norm;
    }

    // The quantile y = F^-1(u) and the partial moment M(y) together. d <= 2 uses the closed forms
    // of the uniform and the trapezoid (one square root at most); this is the optimizer's hot loop.
    FSOT_HOST_DEVICE void quantile_and_moment(double u, double& y, double& moment) const {
        if (d == 2) {
            const double lo = a[0], hi = a[1], u1 = lo / (2 * hi);
            double s, Ms;
            if (u <= u1) {
                s = sqrt(2 * lo * hi * u);
                Ms = s * s * s / (3 * lo * hi);
            } else if (u <= 1 - u1) {
                s = 0.5 * lo + u * hi;
                Ms = lo * lo / (3 * hi) + (s * s - lo * lo) / (2 * hi);
            } else {
                double r = sqrt(2 * lo * hi * (1 - u));  // L - s, on the lower ramp
                s = length - r;
                Ms = 0.5 * length - length * (1 - u) + r * r * r / (3 * lo * hi);
            }
            y = offset + s;
            moment = Ms + offset * u;
            return;
        }
        y = inverse_cdf(u);
        moment = partial_moment(y, u);
    }

    // F^-1(u) for u in [0, 1].
    FSOT_HOST_DEVICE double inverse_cdf(double u) const {
        if (d == 0) return offset;
        if (u <= 0) return offset;
        if (u >= 1) return offset + length;
        bool upper = u > 0.5;
        double v = upper ? 1 - u : u;  // solve F(s) = v on the lower half
        double s = inverse_lower(v);
        return offset + (upper ? length - s : s);
    }

    FSOT_HOST_DEVICE double inverse_lower(double v) const {
        if (d == 1) return v * a[0];
        if (d == 2) {  // trapezoid, a[0] <= a[1]
            double lo = a[0], hi = a[1];
            if (v < lo / (2 * hi)) return sqrt(2 * lo * hi * v);
            return lo * 0.5 + v * hi;
        }
        // Safeguarded Newton on [0, L/2]: F is convex-then-linear-ish and monotone there.
        double left = 0, right = 0.5 * length;
        double s = pow(v * norm, 1.0 / d);  // exact while s <= min a_j
        if (!(s > left && s < right)) s = 0.5 * (left + right);
        for (int it = 0; it < 60; ++it) {
            double f = cdf_lower(s) - v;
            if (f > 0)
                right = s;
            else
                left = s;
            double dens = density_lower(s);
            double next = dens > 0 ? s - f / dens : 0.5 * (left + right);
            if (!(next > left && next < right)) next = 0.5 * (left + right);
            if (fabs(next - s) <= 1e-15 * length) {
                s = next;
                break;
            }
            s = next;
            if (right - left <= 1e-15 * length) break;
        }
        return s;
    }
};

}  // namespace fsot
