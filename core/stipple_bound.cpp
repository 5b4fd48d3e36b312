#include "core/stipple_bound.h"

#include <algorithm>
#include <cmath>

#include "core/numbers.h"

namespace fsot {
namespace {

struct Mass {
    double x, y, v;  // pixel centre (about the image's centre) and mass
};

// Cells of the projection, fine against any bin of m <= a few thousand points: a cell holds its
// mass and first moment, so only a cell that a bin edge cuts is placed at its mean.
constexpr int kCells = 1 << 14;

// The mass-weighted variance within m equal-mass bins of the projection onto (c, s).
double within_bin_variance(const std::vector<Mass>& pixels, double c, double s, double reach,
                           std::size_t m) {
    std::vector<double> mass(kCells, 0.0), first(kCells, 0.0);
    double second = 0;
    for (const Mass& p : pixels) {
        const double t = c * p.x + s * p.y;
        const int cell = std::min(kCells - 1, int((t + reach) / (2 * reach) * kCells));
        mass[cell] += p.v;
        first[cell] += p.v * t;
        second += p.v * t * t;
    }
    const double bin = 1.0 / double(m);
    double filled = 0, sum = 0, squares = 0;  // mass and first moment of the bin being filled
    for (int cell = 0; cell < kCells; ++cell) {
        double left = mass[cell];
        if (!(left > 0)) continue;
        const double mean = first[cell] / left;
        while (left > 0) {
            const double take = std::min(left, bin - filled);
            sum += take * mean;
            filled += take;
            left -= take;
            if (filled >= bin * (1 - 1e-12)) {
                squares += sum * sum / bin;
                sum = filled = 0;
            }
        }
    }
    if (filled > 0) squares += sum * sum / bin;
    return std::max(0.0, second - squares);
}

}  // namespace

double stipple_sw2_bound(const std::vector<double>& values, int width, int height, std::size_t m,
                         int directions) {
    const double side = 1.0 / double(std::max(width, height));
    std::vector<Mass> pixels;
    double total = 0;
    for (int row = 0; row < height; ++row)
        for (int col = 0; col < width; ++col) total += values[std::size_t(row) * width + col];
    if (!(total > 0) || m == 0 || directions <= 0) return 0;
    for (int row = 0; row < height; ++row)
        for (int col = 0; col < width; ++col) {
            const double v = values[std::size_t(row) * width + col];
            if (v > 0)
                pixels.push_back({(col + 0.5 - 0.5 * width) * side,
                                  (row + 0.5 - 0.5 * height) * side, v / total});
        }
    // every pixel centre projects within `reach` of the centre
    const double reach = 0.5 * side * (width + height) + side;
    double sum = 0;
    for (int k = 0; k < directions; ++k) {
        const double angle = (k + 0.5) / directions * kPi;
        sum += within_bin_variance(pixels, std::cos(angle), std::sin(angle), reach, m);
    }
    return std::sqrt(sum / directions * double(m));
}

}  // namespace fsot
