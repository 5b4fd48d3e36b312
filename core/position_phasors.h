#pragma once
#include <complex>
#include <cstddef>
#include <vector>

#include "core/point_set.h"

namespace fsot {

// exp(-2 pi i k . x) of every point of a 2D set for the integer frequencies |k_x|, k_y <= R,
// kept as the two factors exp(-2 pi i k_x x) and exp(-2 pi i k_y y): (3R + 2) numbers a point
// instead of (2R + 1)(R + 1), and a product to read one (the label swaps read each a few times).
class PositionPhasors {
  public:
    PositionPhasors(const PointSet& points, int radius);

    int radius() const { return radius_; }
    std::complex<double> at(std::size_t p, int kx, int ky) const {
        return x_[p * (2 * radius_ + 1) + (kx + radius_)] * y_[p * (radius_ + 1) + ky];
    }

  private:
    int radius_;
    std::vector<std::complex<double>> x_;  // per point: k_x = -R .. R
    std::vector<std::complex<double>> y_;  // per point: k_y = 0 .. R
};

}  // namespace fsot
