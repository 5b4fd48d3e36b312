#pragma once
#include "ui/gl_object.h"
#include "ui/point_buffer.h"
#include "ui/shader_program.h"
#include "ui/texture_image.h"
#include "ui/view_mapping.h"

namespace fsot::ui {

// A stippling as it is printed (app/render/stipple_drawing.h): the image's rectangle of the
// domain as paper, the dots in their inks, multiplied on white paper (cyan over yellow is
// green) or added up as lights on black.
struct PaperStyle {
    bool on = false;
    bool white = true;                 // inks on white; else lights on black
    float extent_x = 1, extent_y = 1;  // the paper: [0, extent_x] x [0, extent_y]
};

struct PointDrawStyle {
    float radius_px = 3.0f;
    bool tiled = false;                      // draw the 3x3 toroidal tiling around the set
    float outer_tile_alpha = 0.35f;          // how strongly the eight copies show
    const TextureImage* underlay = nullptr;  // target density under the points, or none
    float underlay_opacity = 0.55f;
    PaperStyle paper;
};

// A rectangle of the current framebuffer in GL's convention (origin at the bottom left).
struct GlViewport {
    int x = 0, y = 0, width = 1, height = 1;
};

// Draws points as point sprites (one vertex per point, a disc in the fragment shader)
// straight into a viewport of the current framebuffer, clipped to `scissor`: the domain
// square (a scissored clear), the optional target underlay, then the points. One draw call
// per tile whatever the point count. Backgrounds are scissored clears, which cost next to
// nothing even on a software rasterizer (llvmpipe is fill-rate bound).
class PointRenderer {
  public:
    PointRenderer();
    void draw(const GlViewport& viewport, const GlViewport& scissor, const ViewMapping& mapping,
              const PointBuffer& points, const PointDrawStyle& style);

  private:
    // The canvas (the whole view) and the domain square (with its tiles), as scissored clears.
    void clear_backgrounds(const GlViewport& viewport, const GlViewport& scissor,
                           const ViewMapping& mapping, bool tiled, const PaperStyle& paper);
    void draw_underlay(const ViewMapping& mapping, const PointDrawStyle& style);
    void draw_points(const GlViewport& viewport, const ViewMapping& mapping,
                     const PointBuffer& points, const PointDrawStyle& style);

    ShaderProgram point_program_, underlay_program_;
    GlBuffer corners_;
    GlVertexArray point_vao_, underlay_vao_;
};

}  // namespace fsot::ui
