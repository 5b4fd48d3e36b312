#include <cmath>
#include <vector>

#include "core/optimizer/projection.h"
#include "core/optimizer/uniform_projection.h"
#include "core/philox.h"
#include "tests/catch.h"

using namespace fsot;

namespace {

// Reference: the density of theta . X by numerical convolution of the d uniform densities on a
// fine grid, then its CDF and partial first moment by the trapezoid rule.
struct NumericalProjection {
    double lo, step;
    std::vector<double> cdf, moment;

    NumericalProjection(const std::vector<double>& theta, int cells = 1 << 15) {
        double offset = 0, length = 0;
        for (double t : theta) {
            offset += std::min(t, 0.0);
            length += std::fabs(t);
        }
        lo = offset;
        step = length / cells;
        std::vector<double> density(cells + 1, 0.0);
        density[0] = 1 / step;  // a Dirac at the origin, convolved with each uniform in turn
        for (double t : theta) {
            double a = std::fabs(t);
            int w = static_cast<int>(std::lround(a / step));
            if (w == 0) continue;
            std::vector<double> next(cells + 1, 0.0), prefix(cells + 2, 0.0);
            for (int i = 0; i <= cells; ++i) prefix[i + 1] = prefix[i] + density[i];
            for (int i = 0; i <= cells; ++i)
                next[i] = (prefix[i + 1] - prefix[std::max(0, i - w + 1)]) / w;
            density = next;
        }
        double total = 0;
        for (double v : density) total += v;
        cdf.assign(cells + 1, 0.0);
        moment.assign(cells + 1, 0.0);
        double c = 0, mo = 0;
        for (int i = 0; i <= cells; ++i) {
            double mass = density[i] / total;
            c += mass;
            mo += mass * (lo + i * step);
            cdf[i] = c;
            moment[i] = mo;
        }
    }
    double cdf_at(double y) const {
        double x = (y - lo) / step;
        int i = std::clamp(static_cast<int>(x), 0, static_cast<int>(cdf.size()) - 1);
        return cdf[i];
    }
};

std::vector<double> random_direction(Philox& rng, int d) {
    double theta[kMaxDimension];
    sample_direction(rng, d, 0.0, 0, 1, theta);
    return std::vector<double>(theta, theta + d);
}

}  // namespace

TEST_CASE("closed-form projected uniform CDF matches numerical convolution, d = 1..8") {
    Philox rng(7, 1, 2);
    for (int d = 1; d <= 8; ++d) {
        for (int trial = 0; trial < 3; ++trial) {
            std::vector<double> theta = random_direction(rng, d);
            ProjectedUniformCube cube(theta.data(), d);
            NumericalProjection ref(theta);
            double worst = 0;
            for (int q = 1; q < 40; ++q) {
                double y = cube.offset + cube.length * q / 40.0;
                worst = std::max(worst, std::fabs(cube.cdf(y) - ref.cdf_at(y)));
            }
            INFO("d = " << d);
            CHECK(worst < 2e-3);  // the reference's grid resolution
        }
    }
}

TEST_CASE("inverse CDF inverts the CDF and partial moments integrate to the mean") {
    Philox rng(11, 3, 4);
    for (int d = 1; d <= 8; ++d) {
        std::vector<double> theta = random_direction(rng, d);
        ProjectedUniformCube cube(theta.data(), d);
        double mean = 0;
        for (double t : theta) mean += 0.5 * t;
        INFO("d = " << d);
        CHECK(cube.partial_moment(cube.offset + cube.length) == Approx(mean).margin(1e-9));
        for (double u : {1e-6, 0.01, 0.2, 0.5, 0.77, 0.999, 1 - 1e-7})
            CHECK(cube.cdf(cube.inverse_cdf(u)) == Approx(u).margin(1e-9));
    }
}

TEST_CASE("exact bin means and corrections agree with dense sampling of the cube") {
    // b_j by Monte Carlo: sort many samples of theta . X and average each 1/m slice.
    Philox rng(5, 6, 7);
    for (int d : {2, 3, 5}) {
        std::vector<double> theta = random_direction(rng, d);
        ProjectedUniformCube cube(theta.data(), d);
        const int m = 16, N = 1 << 18;
        std::vector<double> y(N);
        for (auto& v : y) {
            double s = 0;
            for (int j = 0; j < d; ++j) s += theta[j] * rng.uniform();
            v = s;
        }
        std::sort(y.begin(), y.end());
        std::vector<TargetBin> bins(m);
        uniform_bins(cube, m, 1e9, bins.data());
        for (int j = 0; j < m; ++j) {
            double sum = 0;
            for (int q = j * (N / m); q < (j + 1) * (N / m); ++q) sum += y[q];
            INFO("d = " << d << ", bin " << j);
            CHECK(bins[j].mean == Approx(sum / (N / m)).margin(2e-3 * cube.length));
            CHECK(std::isfinite(bins[j].gamma));
        }
    }
}

TEST_CASE("2D fast bins equal the general formula") {
    Philox rng(1, 2, 3);
    for (int trial = 0; trial < 20; ++trial) {
        std::vector<double> theta = random_direction(rng, 2);
        ProjectedUniformCube cube(theta.data(), 2);
        for (int m : {1, 2, 3, 17, 500}) {
            std::vector<TargetBin> fast(m);
            uniform_bins(cube, m, 16, fast.data());
            for (int j = 0; j < m; ++j) {
                double e0, m0, e1, m1;
                cube.quantile_and_moment(double(j) / m, e0, m0);
                cube.quantile_and_moment(double(j + 1) / m, e1, m1);
                TargetBin ref = uniform_bin(cube, e0, e1, m0, m1, m, 16);
                CHECK(fast[j].mean == Approx(ref.mean).margin(1e-12));
                CHECK(fast[j].gamma == Approx(ref.gamma).margin(1e-9));
            }
        }
    }
}

TEST_CASE("axis-aligned and nearly axis-aligned directions stay finite") {
    double axis[2] = {1, 0}, near[2] = {1, 1e-14},
           diag[3] = {0.57735026918962573, -0.57735026918962573, 0.57735026918962573};
    for (double* t : {axis, near}) {
        ProjectedUniformCube cube(t, 2);
        std::vector<TargetBin> bins(100);
        uniform_bins(cube, 100, 16, bins.data());
        for (int j = 0; j < 100; ++j) {
            CHECK(bins[j].mean == Approx((j + 0.5) / 100).margin(1e-9));
            CHECK(bins[j].gamma == Approx(1.0).margin(1e-6));
        }
    }
    ProjectedUniformCube cube(diag, 3);
    CHECK(cube.offset == Approx(-0.57735026918962573));
    CHECK(cube.cdf(cube.offset + cube.length / 2) == Approx(0.5).margin(1e-12));
}
