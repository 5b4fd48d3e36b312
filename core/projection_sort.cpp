#include "core/projection_sort.h"

#include <algorithm>

namespace fsot {

void sort_projected(std::vector<ProjectedPoint>& points, std::vector<ProjectedPoint>& buffer,
                    std::vector<std::uint32_t>& counts) {
    const std::size_t n = points.size();
    auto less = [](const ProjectedPoint& a, const ProjectedPoint& b) { return a.p < b.p; };
    if (n < 32) {
        std::sort(points.begin(), points.end(), less);
        return;
    }
    double lo = points[0].p, hi = points[0].p;
    for (const auto& q : points) {
        lo = q.p < lo ? q.p : lo;
        hi = q.p > hi ? q.p : hi;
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
    counts.assign(n, 0);
    std::uint32_t* size = counts.data();
    for (std::size_t i = 0; i < n; ++i) ++size[bucket(points[i].p)];
    std::uint32_t sum = 0;
    for (std::uint32_t b = 0; b < buckets; ++b) {
        std::uint32_t c = size[b];
        size[b] = sum;
        sum += c;
    }
    buffer.resize(n);
    for (std::size_t i = 0; i < n; ++i) buffer[size[bucket(points[i].p)]++] = points[i];
    // Buckets are now in order; finish with one insertion pass, which costs little because
    // disorder is confined to buckets of about one element. A crowded bucket (clustered data)
    // is sorted on its own so that the pass stays linear.
    std::uint32_t first = 0;
    for (std::uint32_t b = 0; b < buckets; ++b) {
        std::uint32_t last = size[b];
        if (last - first > 16) std::sort(buffer.begin() + first, buffer.begin() + last, less);
        first = last;
    }
    ProjectedPoint* a = buffer.data();
    for (std::size_t i = 1; i < n; ++i) {
        if (!(a[i].p < a[i - 1].p)) continue;
        ProjectedPoint v = a[i];
        std::size_t j = i;
        do { a[j] = a[j - 1]; --j; } while (j > 0 && a[j - 1].p > v.p);
        a[j] = v;
    }
    points.swap(buffer);
}

}  // namespace fsot
