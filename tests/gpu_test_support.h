#pragma once
// Helpers for the GPU tests: skipping cleanly where no CUDA device (or no CUDA build) is, and
// the measures the CPU/GPU comparisons use.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include "app/backend/backend.h"
#include "core/point_set.h"
#include "core/scene.h"
#include "tests/catch.h"

namespace fsot::test {

// True when the GPU tests can run; otherwise prints why they are skipped, in the line whose
// start CTest looks for (tests/CMakeLists.txt).
inline bool gpu_present() {
    std::string name;
    if (cuda_available(&name)) return true;
    std::printf("GPU test skipped: no CUDA device present or this build has no CUDA backend\n");
    return false;
}

}  // namespace fsot::test

// At the top of a GPU test: where no GPU is, the test is reported as skipped, never as passed.
// Catch2 3.3 and later skip it themselves (SKIP); Catch2 2 has no skip, so the test returns and
// the line gpu_present() prints makes CTest report it skipped (SKIP_REGULAR_EXPRESSION in
// tests/CMakeLists.txt); run outside CTest, Catch2 2 shows the warning.
#ifdef SKIP
#define FSOT_REQUIRE_GPU_OR_SKIP()                                            \
    do {                                                                      \
        if (!::fsot::test::gpu_present())                                     \
            SKIP("no CUDA device present or this build has no CUDA backend"); \
    } while (0)
#else
#define FSOT_REQUIRE_GPU_OR_SKIP()                                                     \
    do {                                                                               \
        if (!::fsot::test::gpu_present()) {                                            \
            WARN("skipped: no CUDA device present or this build has no CUDA backend"); \
            return;                                                                    \
        }                                                                              \
    } while (0)
#endif

namespace fsot::test {

inline Scene with_backend(Scene s, BackendChoice b) {
    s.optimizer.backend = b;
    return s;
}

// Largest coordinate difference; toroidal coordinates compare on the circle.
inline double max_difference(const PointSet& a, const PointSet& b, bool toroidal) {
    double worst = 0;
    for (std::size_t i = 0; i < a.coords.size(); ++i) {
        double d = std::fabs(a.coords[i] - b.coords[i]);
        if (toroidal) d = std::min(d, 1 - d);
        worst = std::max(worst, d);
    }
    return worst;
}

// Coordinates that differ by more than `tol`, as a fraction of all.
inline double fraction_differing(const PointSet& a, const PointSet& b, bool toroidal, double tol) {
    std::size_t n = 0;
    for (std::size_t i = 0; i < a.coords.size(); ++i) {
        double d = std::fabs(a.coords[i] - b.coords[i]);
        if (toroidal) d = std::min(d, 1 - d);
        n += d > tol;
    }
    return double(n) / double(a.coords.size());
}

inline std::vector<std::size_t> index_range(std::size_t lo, std::size_t hi) {
    std::vector<std::size_t> v;
    for (std::size_t i = lo; i < hi; ++i) v.push_back(i);
    return v;
}

}  // namespace fsot::test
