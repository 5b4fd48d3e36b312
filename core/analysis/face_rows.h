#pragma once
#include "core/point_set.h"

namespace fsot {

// How strongly a point set in the bounded unit cube is layered in rows along its faces: the
// regularity of the points' distances to the nearest face, d_i = min_j min(x_ij, 1 - x_ij), in
// units of the spacing h = m^(-1/d).
//
// Rows parallel to a face put the points' distances to it on a comb (one row every h or so), and
// square rings (rows turning the corners) are rows of d as well: d is the L-infinity distance to
// the cube's boundary. The measure is a 1D periodogram of the d_i of the points in the band
// kFaceRowsBand (1 to 4 spacings in: the outermost row, about half a spacing from the face, is
// left out, since every converged bounded set has it and nothing is wrong with one row),
// Hann-tapered over the band so that its edges and the band's own density add no power, and
// normalised by the sum of the squared taper weights: an irregular set's d_i are uniform over
// the band and read about 1 at every frequency, N points on rows read up to about N / 3. The
// result is the largest value over row periods of 0.7 to 1.4 spacings (square rows: 1, hexagonal
// ones 0.93), about 1 to 4 for irregular sets (the largest of a few unit exponentials) and tens
// to hundreds where rows are visible (docs/analysis.md "Face rows" has measured sets).
// Throws an Error for sets of fewer than 16 points (no band).
inline constexpr double kFaceRowsBandStart = 1.0, kFaceRowsBandEnd = 4.0;  // spacings
double face_rows(const PointSet& points);

}  // namespace fsot
