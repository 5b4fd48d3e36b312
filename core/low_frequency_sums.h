#pragma once
#include <complex>
#include <cstddef>
#include <vector>

#include "core/position_phasors.h"

namespace fsot {

// The Fourier sums S(k) = sum_j exp(-2 pi i k . x_j) of a subset of m points of a 2D set at the
// grid frequencies 0 < |k| < kWindow sqrt(m), one of each pair k, -k (|S(-k)| = |S(k)|), and
// power(): their periodogram |S|^2 / m averaged ring by ring as low_frequency_power() averages
// (core/analysis/power_spectrum.h), each frequency also weighted by a taper falling smoothly
// from 1 at k = 0 to 0 at the window's edge. Why not low_frequency_power() itself (a flat
// window to 0.5 sqrt(m)): swaps that lower it push power to just above its edge (placement,
// seed 21: the colours' mean power over 0.5 to 0.75 sqrt(m) 0.29 -> 0.40, and below 0.25 sqrt(m)
// 0.004 -> 0.007), the measure gamed rather than the set made bluer; the taper leaves no edge to
// push against (docs/algorithm.md "Label swaps"). A member moving from one position to another
// changes each S(k) by the difference of two phasors, so what a move costs is known from the
// sums alone, in time proportional to the number of frequencies.
class LowFrequencySums {
  public:
    static constexpr double kWindow = 0.75;  // the window's edge, in units of sqrt(m)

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
