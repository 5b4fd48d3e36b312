// The CPU optimizer's distribution sorts on raw arrays with caller-given scratch
// (core/optimizer/projection_sort.h): sort_projected gives a sorted permutation of (key, index)
// pairs, sort_values and radix_sort_values sorted values (against std::sort), for spread,
// clustered, tied, all-equal, reversed, outlying, crowded and tiny inputs.
#include <algorithm>
#include <cmath>
#include <random>
#include <vector>

#include "core/optimizer/projection_sort.h"
#include "tests/catch.h"

namespace {

using fsot::ProjectedPoint;

void check_sorts(std::vector<ProjectedPoint> v) {
    std::vector<ProjectedPoint> expected = v;
    std::vector<ProjectedPoint> buffer(v.size());
    std::vector<std::uint32_t> counts(v.size());
    fsot::sort_projected(v.data(), v.size(), buffer.data(), counts.data());
    // the keys in std::sort's order
    std::vector<ProjectedPoint> by_std = expected;
    std::sort(by_std.begin(), by_std.end(),
              [](const ProjectedPoint& a, const ProjectedPoint& b) { return a.p < b.p; });
    std::size_t in_order = 0;
    for (std::size_t i = 0; i < v.size(); ++i) in_order += v[i].p == by_std[i].p;
    CHECK(in_order == v.size());
    // the same (p, index) pairs: a permutation
    auto by_index = [](const ProjectedPoint& a, const ProjectedPoint& b) {
        return a.index < b.index;
    };
    std::sort(v.begin(), v.end(), by_index);
    std::sort(expected.begin(), expected.end(), by_index);
    std::size_t same = 0;
    for (std::size_t i = 0; i < v.size(); ++i)
        same += v[i].index == expected[i].index && v[i].p == expected[i].p;
    CHECK(same == v.size());
}

}  // namespace

TEST_CASE(
    "sort_projected, sort_values and radix_sort_values sort spread, clustered, tied, equal, "
    "reversed, outlying and "
    "tiny inputs") {
    std::mt19937_64 rng(7);
    std::uniform_real_distribution<double> u(-0.7, 0.7);
    for (std::size_t n : {0, 1, 2, 31, 32, 33, 1000, 65536}) {
        INFO("n = " << n);
        std::vector<ProjectedPoint> spread(n), clustered(n), tied(n), equal(n), reversed(n),
            outliers(n), crowded(n);
        for (std::size_t i = 0; i < n; ++i) {
            const auto index = static_cast<std::uint32_t>(i);
            spread[i] = {u(rng), index};
            // most keys in a sliver: crowded buckets take the comparison-sort fallback
            clustered[i] = {i % 10 ? 0.1 + 1e-9 * u(rng) : u(rng), index};
            tied[i] = {std::floor(4 * u(rng)) / 4, index};
            equal[i] = {0.5, index};
            reversed[i] = {1.0 - double(i) / double(n), index};
            // a few keys far out: all others land in a handful of buckets
            outliers[i] = {i % 97 == 0 ? 1e6 * u(rng) : u(rng), index};
            crowded[i] = {std::pow(std::fabs(u(rng)), 12.0), index};  // dense near 0, sparse beyond
        }
        for (const auto* v : {&spread, &clustered, &tied, &equal, &reversed, &outliers, &crowded}) {
            check_sorts(*v);
            std::vector<double> values, expected, buffer(n);
            for (const ProjectedPoint& q : *v) values.push_back(q.p);
            expected = values;
            std::sort(expected.begin(), expected.end());
            std::vector<std::uint32_t> counts(n);
            std::vector<double> radix = values;
            fsot::sort_values(values.data(), n, buffer.data(), counts.data());
            CHECK(values == expected);
            std::vector<fsot::KeyedValue> keyed(n);
            fsot::radix_sort_values(radix.data(), n, keyed.data());
            CHECK(radix == expected);
        }
    }
}
