// Builds without cairo: drawings are refused with a message that says how to get them.
#include "app/render/stipple_drawing.h"
#include "core/error.h"

namespace fsot {

bool can_render_stipples() { return false; }

void render_stipples(const std::string& path, const StippleDrawing&, const PointSet&, int, double) {
    throw Error("cannot draw '" + path +
                "': this build has no cairo (install libcairo2-dev and reconfigure), write a point file instead");
}

}  // namespace fsot
