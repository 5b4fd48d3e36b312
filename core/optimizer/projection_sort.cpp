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

}  // namespace fsot
