#pragma once
// The invariants every optimizer run must keep, whatever its input: every coordinate
// finite and inside the domain, and no pile-up on the domain's corners or faces (where the bounded
// domain's clamp leaves the points that a step throws out). Used by the stress suite
// (tests/test_stress.cpp), the step rule's and the presets' tests and the GPU tests:
//
//     const PointSetHealth h = point_set_health(optimizer->points());
//     INFO(h.describe());
//     CHECK(h.healthy());
#include <algorithm>
#include <cmath>
#include <cstddef>
#include <ostream>
#include <string>
#include <vector>

#include "core/point_set.h"

namespace fsot {

struct PointSetHealth {
    std::size_t points = 0;
    std::size_t non_finite = 0;    // points with a NaN or infinite coordinate
    std::size_t outside = 0;       // points with a coordinate outside [0, 1]
    std::size_t on_faces = 0;      // points with a coordinate exactly 0 or 1
    std::size_t at_corners = 0;    // points with every coordinate exactly 0 or 1
    std::size_t largest_pile = 0;  // most points at one position

    // On faces: at most 1% of the points (at least 1); a corner holds none; at most `max_pile`
    // points share a position (by default 2: two may meet by chance on a peaked target's single
    // pixel, a pile may not; tests of uniform targets ask for 1).
    std::size_t max_on_faces() const { return std::max<std::size_t>(1, points / 100); }
    bool healthy(std::size_t max_pile = 2) const {
        return non_finite == 0 && outside == 0 && on_faces <= max_on_faces() && at_corners == 0 &&
               largest_pile <= max_pile;
    }
    std::string describe() const {
        return std::to_string(points) + " points: " + std::to_string(non_finite) + " non-finite, " +
               std::to_string(outside) + " outside [0, 1], " + std::to_string(on_faces) +
               " on faces (at most " + std::to_string(max_on_faces()) + "), " +
               std::to_string(at_corners) + " at corners, largest pile " +
               std::to_string(largest_pile);
    }
};

inline PointSetHealth point_set_health(const PointSet& p) {
    PointSetHealth h;
    h.points = p.size();
    for (std::size_t i = 0; i < p.size(); ++i) {
        bool finite = true, inside = true, face = false, corner = true;
        for (int k = 0; k < p.dim; ++k) {
            const double x = p.at(i, k);
            finite = finite && std::isfinite(x);
            inside = inside && x >= 0 && x <= 1;
            face = face || x == 0 || x == 1;
            corner = corner && (x == 0 || x == 1);
        }
        h.non_finite += !finite;
        h.outside += finite && !inside;
        h.on_faces += face;
        h.at_corners += corner;
    }
    // piles: runs of equal points in lexicographic order
    std::vector<std::size_t> order(p.size());
    for (std::size_t i = 0; i < order.size(); ++i) order[i] = i;
    auto less = [&](std::size_t a, std::size_t b) {
        return std::lexicographical_compare(p.point(a), p.point(a) + p.dim, p.point(b),
                                            p.point(b) + p.dim);
    };
    std::sort(order.begin(), order.end(), less);
    std::size_t run = 0;
    for (std::size_t i = 0; i < order.size(); ++i) {
        run =
            i > 0 && std::equal(p.point(order[i]), p.point(order[i]) + p.dim, p.point(order[i - 1]))
                ? run + 1
                : 1;
        h.largest_pile = std::max(h.largest_pile, run);
    }
    return h;
}

// For INFO(health).
inline std::ostream& operator<<(std::ostream& os, const PointSetHealth& h) {
    return os << h.describe();
}

}  // namespace fsot
