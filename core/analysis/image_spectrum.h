#pragma once
#include <complex>
#include <vector>

namespace fsot {

// Periodogram of a square real image on the torus (error images of pixel tiles):
// P(k) = |sum_p e(p) exp(-2 pi i k . p / T)|^2 / T^2 for the T x T integer frequencies,
// row-major in FFT order (entry (ky mod T) * T + (kx mod T)). An image of independent values of
// variance v has E[P(k)] = v at every k != 0.
// Radix-2 FFT when T is a power of two (T^2 log T), else a direct DFT of the rows and columns
// (T^3: seconds for T in the hundreds).
std::vector<double> image_periodogram(const std::vector<double>& image, int size);

// The same transform on complex values, in place, along one axis of length n (stride apart).
void discrete_fourier_transform(std::complex<double>* values, int n, int stride);

}  // namespace fsot
