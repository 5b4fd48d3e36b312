#pragma once
// What every run must leave (the stress suite, tests/test_stress.cpp): coordinates finite and
// inside the unit cube, and no pile-up of points on corners, faces or one spot. point_health()
// counts the offences; points_are_healthy() is the verdict tests check.
#include <algorithm>
#include <cmath>
#include <cstddef>
#include <ostream>
#include <vector>

#include "core/point_set.h"

namespace fsot::test {

struct PointHealth {
    std::size_t points = 0;
    std::size_t non_finite = 0;     // points with a NaN or infinite coordinate
    std::size_t outside = 0;        // points with a coordinate outside [0, 1]
    std::size_t on_face = 0;        // points with a coordinate exactly 0 or 1
    std::size_t on_corner = 0;      // points with every coordinate exactly 0 or 1
    std::size_t largest_stack = 0;  // most points at one identical position
};

inline PointHealth point_health(const PointSet& p) {
    PointHealth h;
    h.points = p.size();
    for (std::size_t i = 0; i < p.size(); ++i) {
        bool finite = true, inside = true, face = false, corner = true;
        for (int j = 0; j < p.dim; ++j) {
            const double x = p.at(i, j);
            finite = finite && std::isfinite(x);
            inside = inside && x >= 0 && x <= 1;
            const bool extreme = x == 0.0 || x == 1.0;
            face = face || extreme;
            corner = corner && extreme;
        }
        h.non_finite += !finite;
        h.outside += !inside;
        h.on_face += face;
        h.on_corner += corner;
    }
    std::vector<std::size_t> order(p.size());
    for (std::size_t i = 0; i < order.size(); ++i) order[i] = i;
    auto less = [&](std::size_t a, std::size_t b) {
        return std::lexicographical_compare(p.point(a), p.point(a) + p.dim, p.point(b),
                                            p.point(b) + p.dim);
    };
    std::sort(order.begin(), order.end(), less);
    for (std::size_t i = 0, run = 0; i < order.size(); ++i) {
        run =
            i > 0 && std::equal(p.point(order[i]), p.point(order[i]) + p.dim, p.point(order[i - 1]))
                ? run + 1
                : 1;
        h.largest_stack = std::max(h.largest_stack, run);
    }
    return h;
}

// Healthy: every coordinate finite and inside, no point on a corner, no two points at one
// position, and at most `face_fraction` of the points on a face (a bounded optimum can put the
// odd point exactly on the boundary; a collapse puts many there).
inline bool points_are_healthy(const PointHealth& h, double face_fraction = 0.01) {
    return h.non_finite == 0 && h.outside == 0 && h.on_corner == 0 && h.largest_stack <= 1 &&
           double(h.on_face) <= face_fraction * double(h.points);
}

// For INFO(): "1024 points: 0 non-finite, 0 outside, 3 on a face, 0 on a corner, largest stack 1".
inline std::ostream& operator<<(std::ostream& os, const PointHealth& h) {
    return os << h.points << " points: " << h.non_finite << " non-finite, " << h.outside
              << " outside, " << h.on_face << " on a face, " << h.on_corner
              << " on a corner, largest stack " << h.largest_stack;
}

}  // namespace fsot::test
