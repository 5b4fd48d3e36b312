#pragma once
#include "core/analysis/power_spectrum.h"

namespace fsot {

// How crystalline a point set is, from its spectrum: the largest P(k) over the mean power of
// the ring round(|k|) that holds k, over the grid frequencies with |k| >= 0.5 sqrt(m) (above
// the low-frequency band that low_frequency_power() reads; lattice peaks lie near sqrt(m) and
// its multiples) off the axes (|k_x| > 1 and |k_y| > 1). An irregular set spreads a ring's
// power over the whole ring, a lattice puts it into a few peaks of the ring: rows of points
// with one spacing and one direction, even only in part of the set, show up as one frequency
// far above its ring. The axes are left out because the rows that every bounded set forms
// along the faces of the square put their peaks there (rows parallel to a face: k normal to
// it) whether the inside is a lattice or not; a lattice of any orientation has peaks off the
// axes too (a square one aligned with the faces at (n, n), a hexagonal one at 4 of its 6).
//
// One periodogram of white noise (or of any irregular set, blue noise included) gives the
// maximum of N independent unit exponentials, about ln N + 0.58, with N the number of
// independent frequencies (k and -k are one), about pi (R^2 - m/4) / 2: 11 for 1024 points at
// the default radius 128, 12 for 4096 points, 13 for 8192. A grid whose points are moved by
// a tenth of a cell reads 67, a perfect one 144 (docs/analysis.md). Throws an Error when the
// spectrum has no such frequency (fewer than 5 points, or a radius below 0.5 sqrt(m)).
double spectral_peak(const PowerSpectrum& spectrum);

}  // namespace fsot
