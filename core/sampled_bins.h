#pragma once
#include <cstddef>

#include "projection.h"

namespace fsot {

// Bins of a point-sampled target (paper appendix B): N >= m sorted projected samples y are cut
// into m bins of (nearly) equal count; b_j is the mean of bin j's samples, its edges are the
// midpoints between neighbouring bins' extreme samples (the outer edges are the extreme samples),
// and gamma_j = ((e_m - e_0) / m) / (mean bin length over a window of bins around j holding
// about 24 samples), bounded by max_gamma. A bin of zero length
// (repeated samples) gets max_gamma; a zero-density gap makes one long bin with a small gamma.
// Nothing here divides by zero.
void sampled_bins(const double* y, std::size_t N, std::size_t m, double max_gamma, TargetBin* bins);

}  // namespace fsot
