#include "core/error.h"
#include "core/optimizer.h"

namespace fsot {
std::unique_ptr<Optimizer> make_cpu_optimizer(const Scene&) { throw Error("not yet"); }
}  // namespace fsot
