#pragma once
#include <cstdint>
#include <vector>

namespace fsot {

// The random test integrands of core/analysis/integration_error.h, each with its exact
// integral over [0,1]^d.
struct GaussianIntegrand {
    std::vector<double> centre;
    double sigma = 0.1;

    double operator()(const double* x) const;
    double integral() const;
    double variance()
        const;  // of f(X), X uniform in the cube: the integral of f^2 minus the square
    static GaussianIntegrand draw(int dim, std::uint64_t seed, std::uint64_t index);
};

struct HeavisideIntegrand {
    std::vector<double> point, normal;

    double operator()(const double* x) const;
    double integral() const;
    double variance() const;  // I (1 - I): f is 0 or 1
    static HeavisideIntegrand draw(int dim, std::uint64_t seed, std::uint64_t index);
};

}  // namespace fsot
