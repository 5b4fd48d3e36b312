#include "core/optimizer/projection_sort.h"

#include <algorithm>

namespace fsot {
namespace {

double key(const ProjectedPoint& q) { return q.p; }
double key(double v) { return v; }

template <typename T>
void distribution_sort(T* points, std::size_t n, T* buffer, std::uint32_t* counts) {
    auto less = [](const T& a, const T& b) { return key(a) < key(b); };
    if (n < 32) {
        std::sort(points, points + n, less);
        return;
    }
    double lo = key(points[0]), hi = key(points[0]);
    for (std::size_t i = 0; i < n; ++i) {
        lo = key(points[i]) < lo ? key(points[i]) : lo;
        hi = key(points[i]) > hi ? key(points[i]) : hi;
    }
    if (!(hi > lo)) return;  // all equal
    const std::uint32_t buckets = static_cast<std::uint32_t>(n);
    const double scale = double(buckets) / (hi - lo) * (1 - 1e-12);
    // counts[0..n) holds bucket sizes, then bucket starts. A point's bucket is computed again
    // in the scatter pass rather than stored: a multiply costs less than 4 more bytes a point.
    auto bucket = [&](double p) {
        const std::uint32_t b = static_cast<std::uint32_t>((p - lo) * scale);
        return b < buckets ? b : buckets - 1;
    };
    std::uint32_t* size = counts;
    std::fill(size, size + n, 0u);
    for (std::size_t i = 0; i < n; ++i) ++size[bucket(key(points[i]))];
    std::uint32_t sum = 0;
    for (std::uint32_t b = 0; b < buckets; ++b) {
        std::uint32_t c = size[b];
        size[b] = sum;
        sum += c;
    }
    for (std::size_t i = 0; i < n; ++i) buffer[size[bucket(key(points[i]))]++] = points[i];
    std::copy(buffer, buffer + n, points);
    // Buckets are now in order; finish with one insertion pass, which costs little because
    // disorder is confined to buckets of about one element. A crowded bucket (clustered data)
    // is sorted on its own so that the pass stays linear.
    std::uint32_t first = 0;
    for (std::uint32_t b = 0; b < buckets; ++b) {
        std::uint32_t last = size[b];
        if (last - first > 16) std::sort(points + first, points + last, less);
        first = last;
    }
    T* a = points;
    for (std::size_t i = 1; i < n; ++i) {
        if (!(key(a[i]) < key(a[i - 1]))) continue;
        T v = a[i];
        std::size_t j = i;
        do {
            a[j] = a[j - 1];
            --j;
        } while (j > 0 && key(a[j - 1]) > key(v));
        a[j] = v;
    }
}

}  // namespace

void sort_projected(ProjectedPoint* points, std::size_t n, ProjectedPoint* buffer,
                    std::uint32_t* counts) {
    distribution_sort(points, n, buffer, counts);
}

void sort_values(double* values, std::size_t n, double* buffer, std::uint32_t* counts) {
    distribution_sort(values, n, buffer, counts);
}

void radix_sort_values(double* values, std::size_t n, KeyedValue* keyed) {
    constexpr int kDigit = 11;
    constexpr std::uint32_t kBuckets = 1u << kDigit, kMask = kBuckets - 1;
    constexpr std::uint32_t kLargest = (1u << (2 * kDigit)) - 1;
    if (n < 2) return;
    double lo = values[0], hi = values[0];
    for (std::size_t i = 0; i < n; ++i) {
        lo = values[i] < lo ? values[i] : lo;
        hi = values[i] > hi ? values[i] : hi;
    }
    if (!(hi > lo)) return;  // all equal
    // (v - lo) * scale never decreases as v grows: equal keys hold a run of the sorted order.
    const double scale = double(kLargest + 1) / (hi - lo) * (1 - 1e-12);
    auto key = [&](double v) {
        const std::uint32_t k = static_cast<std::uint32_t>((v - lo) * scale);
        return k < kLargest ? k : kLargest;
    };
    std::uint32_t low[kBuckets] = {}, high[kBuckets] = {};
    for (std::size_t i = 0; i < n; ++i) {
        const std::uint32_t k = key(values[i]);
        ++low[k & kMask];
        ++high[k >> kDigit];
    }
    std::uint32_t low_sum = 0, high_sum = 0;
    for (std::uint32_t b = 0; b < kBuckets; ++b) {
        const std::uint32_t l = low[b], h = high[b];
        low[b] = low_sum;
        high[b] = high_sum;
        low_sum += l;
        high_sum += h;
    }
    // Least significant digit first, then the most (a stable pass keeps the first's order).
    for (std::size_t i = 0; i < n; ++i) {
        const std::uint32_t k = key(values[i]);
        keyed[low[k & kMask]++] = {k, values[i]};
    }
    for (std::size_t i = 0; i < n; ++i) values[high[keyed[i].key >> kDigit]++] = keyed[i].value;
    // Sorted by key: only values of equal keys can be out of order. An insertion pass sorts
    // them, unless they crowd (more than 8 moves a value on average): then a comparison sort.
    std::size_t moves = 0;
    for (std::size_t i = 1; i < n; ++i) {
        if (!(values[i] < values[i - 1])) continue;
        const double v = values[i];
        std::size_t j = i;
        for (; j > 0 && values[j - 1] > v; --j) values[j] = values[j - 1];
        values[j] = v;
        moves += i - j;
        if (moves > 8 * n) {
            std::sort(values, values + n);
            return;
        }
    }
}

}  // namespace fsot
