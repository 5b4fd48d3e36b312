#include "core/low_frequency_sums.h"

#include <cmath>

#include "core/error.h"

namespace fsot {
namespace {

double frequency_limit(std::size_t m) {
    return LowFrequencySums::kWindow * std::sqrt(static_cast<double>(m));
}

// The window's smooth fall from 1 at k = 0 to 0 at the limit: (1 - (k / limit)^2)^2.
double taper(double k, double limit) {
    const double t = 1 - (k / limit) * (k / limit);
    return t * t;
}

}  // namespace

int LowFrequencySums::radius_for(std::size_t m) {
    return static_cast<int>(std::floor(frequency_limit(m)));
}

LowFrequencySums::LowFrequencySums(const PositionPhasors& phasors,
                                   const std::vector<std::size_t>& members)
    : phasors_(&phasors) {
    const std::size_t m = members.size();
    const double limit = frequency_limit(m);
    const int r = radius_for(m);
    if (r > phasors.radius()) throw Error("low-frequency sums: the phasors' radius is too small");
    // every grid frequency of the limit in its ring round(|k|), as low_frequency_power() counts
    std::vector<int> ring_size(r + 2, 0);
    for (int ky = -r; ky <= r; ++ky)
        for (int kx = -r; kx <= r; ++kx) {
            const double k = std::hypot(kx, ky);
            if (k > 0 && k < limit) ++ring_size[std::lround(k)];
        }
    int rings = 0;
    for (int count : ring_size) rings += count > 0;
    if (rings == 0) throw Error("low-frequency sums: no frequency inside the window (m < 2)");
    // half of the plane: k_y > 0, or k_y = 0 and k_x > 0; each stands for itself and -k
    for (int ky = 0; ky <= r; ++ky)
        for (int kx = -r; kx <= r; ++kx) {
            const double k = std::hypot(kx, ky);
            if ((ky == 0 && kx <= 0) || k >= limit) continue;
            const double share =
                2.0 * taper(k, limit) / (ring_size[std::lround(k)] * double(rings));
            frequencies_.push_back({kx, ky, share / static_cast<double>(m)});
        }
    sums_.assign(frequencies_.size(), 0.0);
    for (std::size_t p : members)
        for (std::size_t f = 0; f < frequencies_.size(); ++f)
            sums_[f] += phasors.at(p, frequencies_[f].kx, frequencies_[f].ky);
}

double LowFrequencySums::power() const {
    double total = 0;
    for (std::size_t f = 0; f < frequencies_.size(); ++f)
        total += frequencies_[f].weight * std::norm(sums_[f]);
    return total;
}

// |S + d|^2 - |S|^2 = 2 Re(conj(S) d) + |d|^2, d the phasor at `to` less the one at `from`
double LowFrequencySums::move_cost(std::size_t from, std::size_t to) const {
    double change = 0;
    for (std::size_t f = 0; f < frequencies_.size(); ++f) {
        const Frequency& k = frequencies_[f];
        const std::complex<double> d =
            phasors_->at(to, k.kx, k.ky) - phasors_->at(from, k.kx, k.ky);
        change += k.weight * (2 * std::real(std::conj(sums_[f]) * d) + std::norm(d));
    }
    return change;
}

void LowFrequencySums::move(std::size_t from, std::size_t to) {
    for (std::size_t f = 0; f < frequencies_.size(); ++f) {
        const Frequency& k = frequencies_[f];
        sums_[f] += phasors_->at(to, k.kx, k.ky) - phasors_->at(from, k.kx, k.ky);
    }
}

}  // namespace fsot
