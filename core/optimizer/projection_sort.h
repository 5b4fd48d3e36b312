#pragma once
#include <cstddef>
#include <cstdint>

namespace fsot {

// Packed to 12 bytes (no padding after the index): the CPU optimizer holds two arrays of them
// per thread, as long as a projection's kept set, and a million points make that memory count
// (docs/bench.md, "Memory"). x86-64 and ARMv8 load unaligned doubles at full speed.
struct __attribute__((packed)) ProjectedPoint {
    double p;             // projection theta . x
    std::uint32_t index;  // point (or target sample) index
};
static_assert(sizeof(ProjectedPoint) == 12, "ProjectedPoint is packed");

// Sorts by p. Projections of a point set spread over a known interval, so a distribution sort
// (about one bucket per element, then insertion within buckets) runs in linear time: several
// times faster than a comparison sort for the thousands of keys of a projection. Crowded
// buckets (strongly clustered data) fall back to std::sort, so the worst case stays n log n.
// Ties keep no particular order; the order is deterministic for given input. Sorts the n
// `points` in place, with room for n more at `buffer` (overwritten) and one bucket count per
// point at `counts` (n of them, overwritten; 4 bytes each). The caller owns both, so that one
// block can hold them and then other arrays (docs/bench.md, "Memory").
void sort_projected(ProjectedPoint* points, std::size_t n, ProjectedPoint* buffer,
                    std::uint32_t* counts);

// The same for plain values (a sampled target's projected samples, whose order is all the bins
// need): n values sorted in place, n more of scratch at `buffer`, n counts at `counts`.
void sort_values(double* values, std::size_t n, double* buffer, std::uint32_t* counts);

// A value with its radix key (12 bytes, packed as ProjectedPoint is).
struct __attribute__((packed)) KeyedValue {
    std::uint32_t key;
    double value;
};
static_assert(sizeof(KeyedValue) == 12, "KeyedValue is packed");

// The same order for many values (2^16 and more: a sampled target's projected draws), about
// twice as fast as sort_values there: a radix sort on 22-bit keys that place each value in the
// values' range (two passes of 11 bits), then an insertion pass for the values of equal keys
// (a comparison sort where they crowd). Sorts the n `values` in place, with room for n keyed
// values at `keyed` (overwritten).
void radix_sort_values(double* values, std::size_t n, KeyedValue* keyed);

}  // namespace fsot
