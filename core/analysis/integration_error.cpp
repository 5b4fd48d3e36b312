#include "core/analysis/integration_error.h"

#include "core/analysis/integrands.h"
#include "core/error.h"

namespace fsot {
namespace {

void check(const PointSet& points, const IntegrationOptions& options) {
    if (points.size() == 0) throw Error("integration error: no points");
    if (options.integrands < 1) throw Error("integration error: needs at least one integrand");
}

// Adds (estimate_k - integral)^2 / count to squared[k - 1] for every prefix size k.
template <class Integrand>
void accumulate_prefix_errors(const PointSet& points, const Integrand& f, double count,
                              std::vector<double>& squared) {
    const double exact = f.integral();
    double sum = 0;
    for (std::size_t i = 0; i < points.size(); ++i) {
        sum += f(points.point(i));
        const double error = sum / static_cast<double>(i + 1) - exact;
        squared[i] += error * error / count;
    }
}

template <class Integrand>
double squared_error(const PointSet& points, const Integrand& f) {
    double sum = 0;
    for (std::size_t i = 0; i < points.size(); ++i) sum += f(points.point(i));
    const double error = sum / static_cast<double>(points.size()) - f.integral();
    return error * error;
}

}  // namespace

IntegrationError integration_error(const PointSet& points, const IntegrationOptions& options) {
    check(points, options);
    IntegrationError out;
    for (int j = 0; j < options.integrands; ++j) {
        out.gaussian_mse +=
            squared_error(points, GaussianIntegrand::draw(points.dim, options.seed, j));
        out.heaviside_mse +=
            squared_error(points, HeavisideIntegrand::draw(points.dim, options.seed, j));
    }
    out.gaussian_mse /= options.integrands;
    out.heaviside_mse /= options.integrands;
    return out;
}

ProgressiveError progressive_integration_error(const PointSet& points,
                                               const IntegrationOptions& options) {
    check(points, options);
    ProgressiveError out;
    out.gaussian_mse.assign(points.size(), 0.0);
    out.heaviside_mse.assign(points.size(), 0.0);
    const double count = options.integrands;
    for (int j = 0; j < options.integrands; ++j) {
        accumulate_prefix_errors(points, GaussianIntegrand::draw(points.dim, options.seed, j),
                                 count, out.gaussian_mse);
        accumulate_prefix_errors(points, HeavisideIntegrand::draw(points.dim, options.seed, j),
                                 count, out.heaviside_mse);
    }
    return out;
}

}  // namespace fsot
