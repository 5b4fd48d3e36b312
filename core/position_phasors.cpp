#include "core/position_phasors.h"

#include "core/error.h"
#include "core/numbers.h"

namespace fsot {

PositionPhasors::PositionPhasors(const PointSet& points, int radius)
    : radius_(radius), x_(points.size() * (2 * radius + 1)), y_(points.size() * (radius + 1)) {
    if (points.dim != 2) throw Error("position phasors: 2D points only");
    if (radius < 0) throw Error("position phasors: the radius must be 0 or more");
    for (std::size_t p = 0; p < points.size(); ++p) {
        for (int k = -radius; k <= radius; ++k)
            x_[p * (2 * radius + 1) + (k + radius)] =
                std::polar(1.0, -2 * kPi * k * points.at(p, 0));
        for (int k = 0; k <= radius; ++k)
            y_[p * (radius + 1) + k] = std::polar(1.0, -2 * kPi * k * points.at(p, 1));
    }
}

}  // namespace fsot
