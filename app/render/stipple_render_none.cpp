// Builds without cairo: drawings are refused with a message that says how to get them.
#include "app/render/stipple_drawing.h"
#include "core/error.h"

namespace fsot {

bool can_render_stipples() { return false; }

void render_stipples(const std::string& path, const StippleDrawing& d, const PointSet& points, int,
                     double page_mm) {
    if (path.size() > 4 && path.substr(path.size() - 4) == ".svg")
        return write_stipple_svg(path, d, points, page_mm);
    throw Error("cannot draw '" + path +
                "': this build has no cairo for PNG and PDF (install libcairo2-dev and "
                "reconfigure); .svg and point files work");
}

}  // namespace fsot
