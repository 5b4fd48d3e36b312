#include "core/analysis/sliced_wasserstein.h"

#include <algorithm>
#include <cmath>

#include "core/error.h"
#include "core/normal_vector.h"
#include "core/numbers.h"
#include "core/philox.h"

namespace fsot {
namespace {

void normalise(double* v, int dim) {
    double norm = 0;
    for (int k = 0; k < dim; ++k) norm += v[k] * v[k];
    norm = std::sqrt(norm);
    for (int k = 0; k < dim; ++k) v[k] /= norm;
}

// Shift of direction l for toroidal projections: in 2D the R2 low-discrepancy sequence (well
// spread over the torus for any count), otherwise seeded uniforms.
void toroidal_shift(int dim, int l, double* shift) {
    if (dim == 2) {
        static constexpr double kR2[2] = {0.7548776662466927, 0.5698402909980532};
        for (int k = 0; k < 2; ++k) shift[k] = std::fmod(0.5 + kR2[k] * (l + 1), 1.0);
        return;
    }
    Philox rng(0x7041d5ULL, stream_id(Stream::Analysis, 2), static_cast<std::uint64_t>(l));
    for (int k = 0; k < dim; ++k) shift[k] = rng.uniform();
}

// `projected` is sorted in place, with `scratch`'s room.
double wasserstein_squared_1d(std::vector<double>& projected, const ProjectedBins& bins,
                              ProjectionScratch& scratch) {
    scratch.keyed.resize(projected.size());
    radix_sort_values(projected.data(), projected.size(), scratch.keyed.data());
    double sum_sq = 0, cross = 0;
    for (std::size_t j = 0; j < projected.size(); ++j) {
        sum_sq += projected[j] * projected[j];
        cross += projected[j] * bins.bin_mean[j];
    }
    const double m = static_cast<double>(projected.size());
    // Clamp rounding: W2^2 is a sum of squares.
    return std::max(0.0, (sum_sq - 2 * cross) / m + bins.second_moment);
}

}  // namespace

std::vector<double> stratified_directions(int dim, int count) {
    if (dim < 1 || count < 1)
        throw Error("sliced Wasserstein: needs a dimension and directions >= 1");
    std::vector<double> out(static_cast<std::size_t>(dim) * count, 0.0);
    Philox rng(0xd1ec7ULL, stream_id(Stream::Analysis, 3), 0);
    for (int l = 0; l < count; ++l) {
        double* theta = out.data() + static_cast<std::size_t>(l) * dim;
        if (dim == 1) {
            theta[0] = 1;
        } else if (dim == 2) {
            const double angle = (l + 0.5) * kPi / count;
            theta[0] = std::cos(angle);
            theta[1] = std::sin(angle);
        } else if (dim == 3) {
            const double z = (l + 0.5) / count;  // heights uniform on (0, 1): the upper half sphere
            const double r = std::sqrt(1 - z * z), phi = l * kPi * (3 - std::sqrt(5.0));
            theta[0] = r * std::cos(phi);
            theta[1] = r * std::sin(phi);
            theta[2] = z;
        } else {
            normal_vector(rng, dim, theta);
            normalise(theta, dim);
        }
    }
    return out;
}

namespace {

void check_cancel(const SlicedWassersteinOptions& options) {
    if (options.cancel && options.cancel->load(std::memory_order_relaxed)) throw Cancelled();
}

}  // namespace

SlicedDistanceReference::SlicedDistanceReference(const ProjectedTarget& target, std::size_t m,
                                                 const SlicedWassersteinOptions& options)
    : dim_(target.dim()),
      m_(m),
      options_(options),
      directions_(stratified_directions(target.dim(), options.directions)) {
    if (m == 0) throw Error("sliced Wasserstein: no points");
    bins_.reserve(std::size_t(options.directions));
    ProjectionScratch scratch;
    for (int l = 0; l < options.directions; ++l) {
        check_cancel(options);
        bins_.push_back(
            target.project(directions_.data() + static_cast<std::size_t>(l) * dim_, m, scratch));
    }
}

double SlicedDistanceReference::squared(const PointSet& points) const {
    if (points.dim != dim_)
        throw Error("sliced Wasserstein: points have " + std::to_string(points.dim) +
                    " coordinates, the target " + std::to_string(dim_));
    if (points.size() != m_)
        throw Error("sliced Wasserstein: " + std::to_string(points.size()) +
                    " points, the reference is for " + std::to_string(m_));
    const int dim = dim_;
    std::vector<double> projected(points.size()), shift(dim, 0.0);
    ProjectionScratch scratch;
    double total = 0;
    for (int l = 0; l < options_.directions; ++l) {
        check_cancel(options_);
        const double* theta = directions_.data() + static_cast<std::size_t>(l) * dim;
        if (options_.toroidal) toroidal_shift(dim, l, shift.data());
        for (std::size_t i = 0; i < points.size(); ++i) {
            double p = 0;
            for (int k = 0; k < dim; ++k) {
                double x = points.at(i, k) - shift[k];
                if (options_.toroidal) x -= std::floor(x);
                p += theta[k] * x;
            }
            projected[i] = p;
        }
        total += wasserstein_squared_1d(projected, bins_[std::size_t(l)], scratch);
    }
    return total / options_.directions;
}

double sliced_wasserstein_squared(const PointSet& points, const ProjectedTarget& target,
                                  const SlicedWassersteinOptions& options) {
    if (points.size() == 0) throw Error("sliced Wasserstein: no points");
    if (points.dim != target.dim())
        throw Error("sliced Wasserstein: points have " + std::to_string(points.dim) +
                    " coordinates, the target " + std::to_string(target.dim()));
    return SlicedDistanceReference(target, points.size(), options).squared(points);
}

}  // namespace fsot
