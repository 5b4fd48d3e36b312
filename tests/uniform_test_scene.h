#pragma once
// The scene most optimizer tests start from: n points in the unit cube of dimension `dim`, one
// class over all of them with a uniform target, K = 16 projections, 2 threads.
#include <cstddef>

#include "core/scene.h"

namespace fsot::test {

inline Scene uniform_test_scene(std::size_t n, int dim = 2, Boundary boundary = Boundary::Bounded) {
    Scene s;
    s.domain.dim = dim;
    s.domain.boundary = boundary;
    s.points.count = n;
    s.classes.push_back(ClassSpec{"all", 1.0, ClassFunction::box(0, 1), TargetSpec::uniform()});
    s.optimizer.projections = 16;
    s.optimizer.threads = 2;
    return s;
}

}  // namespace fsot::test
