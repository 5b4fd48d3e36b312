#include "core/analysis/error_tile.h"

#include <cmath>

#include "core/analysis/image_spectrum.h"
#include "core/analysis/integrands.h"
#include "core/class_members.h"
#include "core/error.h"

namespace fsot {
namespace {

const ClassSpec& pixel_class(const Scene& scene) {
    if (scene.points.coordinate != ClassCoordinate::Pixel)
        throw Error("error tile: the scene has no pixel coordinates (points.coordinate \"pixel\")");
    for (const ClassSpec& c : scene.classes)
        if (is_pixel_kernel(c.function.kind)) return c;
    throw Error("error tile: the scene has no pixel-kernel class");
}

void check_points(const Scene& scene, const PointSet& points) {
    if (points.size() != scene.points.count || points.dim != scene.domain.dim)
        throw Error("error tile: " + std::to_string(points.size()) + " points of dimension " +
                    std::to_string(points.dim) + ", the scene has " +
                    std::to_string(scene.points.count) + " of dimension " +
                    std::to_string(scene.domain.dim));
}

// |k| of FFT-order index x along one axis of length T.
int signed_frequency(int x, int size) { return x <= size / 2 ? x : x - size; }

// Accumulates one integrand's normalised periodogram and perceived mean-square ratio.
struct FamilySums {
    std::vector<double> spectrum;
    double perceived_ratio = 0;
    int count = 0;
};

// |W(k)|^2 of the scene's pixel kernel normalised to sum 1, T x T in FFT order: by Parseval the
// perceived error's mean square is sum_k |W(k)|^2 P(k) / T^2 for the error periodogram P.
std::vector<double> kernel_response(const ClassMembers& kernel, int T) {
    double total = 0;
    for (double w : kernel.weight) total += w;
    std::vector<double> image(std::size_t(T) * T, 0.0);
    for (std::size_t k = 0; k < kernel.weight.size(); ++k) {
        const int x = (kernel.dx[k] % T + T) % T, y = (kernel.dy[k] % T + T) % T;
        image[std::size_t(y) * T + x] += kernel.weight[k] / total;
    }
    std::vector<double> response = image_periodogram(image, T);  // |W|^2 / T^2
    for (double& v : response) v *= double(T) * T;
    return response;
}

template <class Integrand>
void add_integrand(const Scene& scene, const PointSet& points, const Integrand& f,
                   const std::vector<double>& response, double kernel_square_sum,
                   FamilySums& sums) {
    const double variance = f.variance() / scene.points.spp;  // of a white-noise pixel estimate
    if (!(variance > 1e-12)) return;                          // (nearly) constant on the cube
    const int T = scene.points.tile;
    const std::vector<double> e = pixel_error_image(
        scene, points, [&](const double* x) { return f(x); }, f.integral());
    const std::vector<double> power = image_periodogram(e, T);
    if (sums.spectrum.empty()) sums.spectrum.assign(power.size(), 0.0);
    double perceived = 0;
    for (std::size_t k = 0; k < power.size(); ++k) {
        sums.spectrum[k] += power[k] / variance;
        perceived += response[k] * power[k];
    }
    sums.perceived_ratio += perceived / (double(T) * T) / (variance * kernel_square_sum);
    ++sums.count;
}

ErrorTileFamily finish(FamilySums& sums, int size, double cutoff) {
    if (sums.count == 0) throw Error("error tile: every integrand is constant on the cube");
    for (double& v : sums.spectrum) v /= sums.count;
    const double dc = sums.spectrum[0];
    sums.spectrum[0] = 0;
    return {ring_mean_below(sums.spectrum, size, cutoff), dc,
            std::sqrt(sums.perceived_ratio / sums.count)};
}

}  // namespace

std::vector<double> pixel_error_image(const Scene& scene, const PointSet& points,
                                      const std::function<double(const double*)>& f,
                                      double integral) {
    pixel_class(scene);
    check_points(scene, points);
    const std::size_t pixels = std::size_t(scene.points.tile) * scene.points.tile,
                      spp = scene.points.spp;
    std::vector<double> e(pixels);
    for (std::size_t p = 0; p < pixels; ++p) {
        double sum = 0;
        for (std::size_t s = 0; s < spp; ++s) sum += f(points.point(p * spp + s));
        e[p] = sum / double(spp) - integral;
    }
    return e;
}

std::vector<double> perceived_error_image(const Scene& scene, const std::vector<double>& error) {
    const ClassMembers kernel = build_class_members(scene, pixel_class(scene));
    const int T = scene.points.tile;
    double total = 0;
    for (double w : kernel.weight) total += w;
    std::vector<int> wrap(3 * std::size_t(T));  // wrap[v + T] = v mod T for v in [-T, 2T)
    for (int v = -T; v < 2 * T; ++v) wrap[v + T] = (v % T + T) % T;
    std::vector<double> out(error.size(), 0.0);
    for (std::size_t k = 0; k < kernel.weight.size(); ++k) {
        const double w = kernel.weight[k] / total;
        for (int y = 0; y < T; ++y) {
            const double* row = error.data() + std::size_t(wrap[y + kernel.dy[k] + T]) * T;
            double* o = out.data() + std::size_t(y) * T;
            for (int x = 0; x < T; ++x) o[x] += w * row[wrap[x + kernel.dx[k] + T]];
        }
    }
    return out;
}

double ring_mean_below(const std::vector<double>& spectrum, int size, double cutoff) {
    std::vector<double> ring_sum, ring_count;
    for (int y = 0; y < size; ++y)
        for (int x = 0; x < size; ++x) {
            const double kx = signed_frequency(x, size), ky = signed_frequency(y, size);
            const double r = std::sqrt(kx * kx + ky * ky);
            if (r <= 0 || r >= cutoff) continue;
            const std::size_t ring = static_cast<std::size_t>(std::lround(r));
            if (ring >= ring_sum.size()) {
                ring_sum.resize(ring + 1, 0.0);
                ring_count.resize(ring + 1, 0.0);
            }
            ring_sum[ring] += spectrum[std::size_t(y) * size + x];
            ring_count[ring] += 1;
        }
    double sum = 0;
    int rings = 0;
    for (std::size_t r = 0; r < ring_sum.size(); ++r)
        if (ring_count[r] > 0) {
            sum += ring_sum[r] / ring_count[r];
            ++rings;
        }
    if (rings == 0)
        throw Error("error tile: no frequency below the low-frequency cutoff (tile too small)");
    return sum / rings;
}

ErrorTileQuality error_tile_quality(const Scene& scene, const PointSet& points,
                                    const ErrorTileOptions& options) {
    if (options.integrands < 1) throw Error("error tile: needs at least one integrand");
    const ClassMembers kernel = build_class_members(scene, pixel_class(scene));
    check_points(scene, points);
    double total = 0, square = 0;
    for (double w : kernel.weight) total += w;
    for (double w : kernel.weight) square += (w / total) * (w / total);
    const int T = scene.points.tile;
    const std::vector<double> response = kernel_response(kernel, T);
    FamilySums gaussian, heaviside;
    for (int j = 0; j < options.integrands; ++j) {
        add_integrand(scene, points, GaussianIntegrand::draw(points.dim, options.seed, j), response,
                      square, gaussian);
        add_integrand(scene, points, HeavisideIntegrand::draw(points.dim, options.seed, j),
                      response, square, heaviside);
    }
    const double cutoff = options.low_frequency_cutoff * T;
    ErrorTileQuality q;
    q.tile = T;
    q.spp = scene.points.spp;
    q.gaussian = finish(gaussian, T, cutoff);
    q.heaviside = finish(heaviside, T, cutoff);
    q.low_frequency_power =
        0.5 * (q.gaussian.low_frequency_power + q.heaviside.low_frequency_power);
    q.dc_power = 0.5 * (q.gaussian.dc_power + q.heaviside.dc_power);
    q.perceived_rms = std::sqrt(0.5 * (q.gaussian.perceived_rms * q.gaussian.perceived_rms +
                                       q.heaviside.perceived_rms * q.heaviside.perceived_rms));
    q.spectrum.resize(gaussian.spectrum.size());
    for (std::size_t k = 0; k < q.spectrum.size(); ++k)
        q.spectrum[k] = 0.5 * (gaussian.spectrum[k] + heaviside.spectrum[k]);
    return q;
}

}  // namespace fsot
