#pragma once
#include <complex>
#include <cstddef>
#include <vector>

#include "core/position_phasors.h"

namespace fsot {

// The Fourier sums S(k) = sum_j exp(-2 pi i k . x_j) of a subset of m points of a 2D set at the
// frequencies that low_frequency_power() averages (0 < |k| < 0.5 sqrt(m); core/analysis/
// power_spectrum.h), one of each pair k, -k (|S(-k)| = |S(k)|), each weighted as that average
// weighs it (its ring's share): power() is the subset's low-frequency power. A member moving
// from one position to another changes each S(k) by the difference of two phasors, so what a
// move costs is known from the sums alone, in time proportional to the number of frequencies.
class LowFrequencySums {
  public:
    // `members`: their positions in `phasors`' point set.
    LowFrequencySums(const PositionPhasors& phasors, const std::vector<std::size_t>& members);

    // The largest |k_x| and k_y of the frequencies, for PositionPhasors(points, radius) (a
    // subset of m points needs radius_for(m); a phasor table of a larger radius serves it too).
    static int radius_for(std::size_t m);

    double power() const;
    // The change of power() if a member moved from position `from` to position `to`.
    double move_cost(std::size_t from, std::size_t to) const;
    void move(std::size_t from, std::size_t to);

  private:
    struct Frequency {
        int kx, ky;
        double weight;  // its share of the ring average, over m (the periodogram's |S|^2 / m)
    };
    const PositionPhasors* phasors_;
    std::vector<Frequency> frequencies_;
    std::vector<std::complex<double>> sums_;  // S(k), one per frequency
};

}  // namespace fsot
