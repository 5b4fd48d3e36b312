#include "core/sorted_projections.h"

#include <algorithm>
#include <numeric>

#include "core/error.h"

namespace fsot {

SortedProjections::SortedProjections(const std::vector<std::size_t>& members,
                                     const PointSet& points, const std::vector<double>& directions,
                                     const ProjectedTarget& target)
    : m_(members.size()),
      directions_(static_cast<int>(directions.size() / points.dim)),
      slot_(points.size(), -1),
      value_(m_ * directions_),
      bin_(m_ * directions_),
      owner_(m_ * directions_),
      rank_(m_ * directions_) {
    if (m_ == 0) throw Error("label swaps: a subclass without points");
    for (std::size_t s = 0; s < m_; ++s) slot_[members[s]] = static_cast<std::int32_t>(s);
    const int d = points.dim;
    std::vector<double> p(m_);
    for (int l = 0; l < directions_; ++l) {
        const double* theta = directions.data() + std::size_t(l) * d;
        for (std::size_t s = 0; s < m_; ++s) {
            const double* x = points.point(members[s]);
            p[s] = 0;
            for (int k = 0; k < d; ++k) p[s] += theta[k] * x[k];
        }
        const std::size_t base = std::size_t(l) * m_;
        std::uint32_t* owner = owner_.data() + base;
        std::iota(owner, owner + m_, 0u);
        std::sort(owner, owner + m_, [&](std::uint32_t a, std::uint32_t b) { return p[a] < p[b]; });
        const ProjectedBins bins = target.project(theta, m_);
        for (std::size_t r = 0; r < m_; ++r) {
            value_[base + r] = p[owner[r]];
            bin_[base + r] = bins.bin_mean[r];
            rank_[base + owner[r]] = static_cast<std::uint32_t>(r);
        }
    }
}

double SortedProjections::cost() const {
    double sum = 0;
    for (std::size_t e = 0; e < value_.size(); ++e) {
        const double g = value_[e] - bin_[e];
        sum += g * g;
    }
    return sum;
}

// The member at rank a moving to v: the members between q_a and v take the next rank towards
// a, (q_s - b_s)^2 becoming (q_s - b_{s-/+1})^2, and the moved one lands at the far end c.
double SortedProjections::move_cost_on(int l, std::uint32_t a, double v) const {
    const double* q = value_.data() + std::size_t(l) * m_;
    const double* b = bin_.data() + std::size_t(l) * m_;
    double change = 0;
    std::size_t c = a;
    if (v > q[a]) {
        for (; c + 1 < m_ && q[c + 1] < v; ++c)
            change += (b[c + 1] - b[c]) * (2 * q[c + 1] - b[c + 1] - b[c]);
    } else {
        for (; c > 0 && q[c - 1] > v; --c)
            change += (b[c - 1] - b[c]) * (2 * q[c - 1] - b[c - 1] - b[c]);
    }
    return change + (v - b[c]) * (v - b[c]) - (q[a] - b[a]) * (q[a] - b[a]);
}

double SortedProjections::move_cost(std::size_t i, const double* v) const {
    const std::uint32_t s = static_cast<std::uint32_t>(slot_[i]);
    double change = 0;
    for (int l = 0; l < directions_; ++l)
        change += move_cost_on(l, rank_[std::size_t(l) * m_ + s], v[l]);
    return change;
}

void SortedProjections::move_on(int l, std::uint32_t a, double v) {
    const std::size_t base = std::size_t(l) * m_;
    double* q = value_.data() + base;
    std::uint32_t* owner = owner_.data() + base;
    std::uint32_t* rank = rank_.data() + base;
    const std::uint32_t moved = owner[a];
    std::size_t c = a;
    if (v > q[a]) {
        for (; c + 1 < m_ && q[c + 1] < v; ++c) {
            q[c] = q[c + 1];
            owner[c] = owner[c + 1];
            rank[owner[c]] = static_cast<std::uint32_t>(c);
        }
    } else {
        for (; c > 0 && q[c - 1] > v; --c) {
            q[c] = q[c - 1];
            owner[c] = owner[c - 1];
            rank[owner[c]] = static_cast<std::uint32_t>(c);
        }
    }
    q[c] = v;
    owner[c] = moved;
    rank[moved] = static_cast<std::uint32_t>(c);
}

void SortedProjections::move(std::size_t i, const double* v) {
    const std::uint32_t s = static_cast<std::uint32_t>(slot_[i]);
    for (int l = 0; l < directions_; ++l) move_on(l, rank_[std::size_t(l) * m_ + s], v[l]);
}

void SortedProjections::exchange(std::size_t i, std::size_t j) {
    const std::uint32_t si = static_cast<std::uint32_t>(slot_[i]);
    const std::uint32_t sj = static_cast<std::uint32_t>(slot_[j]);
    for (int l = 0; l < directions_; ++l) {
        const std::size_t base = std::size_t(l) * m_;
        std::swap(rank_[base + si], rank_[base + sj]);
        owner_[base + rank_[base + si]] = si;
        owner_[base + rank_[base + sj]] = sj;
    }
}

}  // namespace fsot
