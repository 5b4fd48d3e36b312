#include "core/analysis/image_spectrum.h"

#include <cmath>

#include "core/error.h"
#include "core/numbers.h"

namespace fsot {
namespace {

constexpr double kTwoPi = 2 * kPi;

bool power_of_two(int n) { return n > 0 && (n & (n - 1)) == 0; }

// Iterative radix-2 Cooley-Tukey on a gathered copy (bit-reversal, then log2 n butterfly passes).
void fft_power_of_two(std::vector<std::complex<double>>& a) {
    const int n = static_cast<int>(a.size());
    for (int i = 1, j = 0; i < n; ++i) {
        int bit = n >> 1;
        for (; j & bit; bit >>= 1) j ^= bit;
        j ^= bit;
        if (i < j) std::swap(a[i], a[j]);
    }
    for (int len = 2; len <= n; len <<= 1) {
        const std::complex<double> step = std::polar(1.0, -kTwoPi / len);
        for (int i = 0; i < n; i += len) {
            std::complex<double> w = 1;
            for (int k = 0; k < len / 2; ++k) {
                const std::complex<double> u = a[i + k], v = a[i + k + len / 2] * w;
                a[i + k] = u + v;
                a[i + k + len / 2] = u - v;
                w *= step;
            }
        }
    }
}

void direct_dft(std::vector<std::complex<double>>& a) {
    const int n = static_cast<int>(a.size());
    std::vector<std::complex<double>> out(n, 0.0);
    for (int k = 0; k < n; ++k)
        for (int j = 0; j < n; ++j)
            out[k] +=
                a[j] * std::polar(1.0, -kTwoPi * double((static_cast<long long>(k) * j) % n) / n);
    a = std::move(out);
}

}  // namespace

void discrete_fourier_transform(std::complex<double>* values, int n, int stride) {
    std::vector<std::complex<double>> line(n);
    for (int j = 0; j < n; ++j) line[j] = values[static_cast<std::size_t>(j) * stride];
    if (power_of_two(n))
        fft_power_of_two(line);
    else
        direct_dft(line);
    for (int j = 0; j < n; ++j) values[static_cast<std::size_t>(j) * stride] = line[j];
}

std::vector<double> image_periodogram(const std::vector<double>& image, int size) {
    if (size < 1 || image.size() != static_cast<std::size_t>(size) * size)
        throw Error("image periodogram: needs a square image of size x size values");
    std::vector<std::complex<double>> f(image.begin(), image.end());
    for (int y = 0; y < size; ++y)
        discrete_fourier_transform(f.data() + static_cast<std::size_t>(y) * size, size, 1);
    for (int x = 0; x < size; ++x) discrete_fourier_transform(f.data() + x, size, size);
    std::vector<double> power(f.size());
    const double norm = 1.0 / (double(size) * size);
    for (std::size_t k = 0; k < f.size(); ++k) power[k] = std::norm(f[k]) * norm;
    return power;
}

}  // namespace fsot
