#pragma once
#include "ui/gl_object.h"
#include "ui/point_buffer.h"
#include "ui/render_target.h"
#include "ui/shader_program.h"
#include "ui/texture_image.h"
#include "ui/view_mapping.h"

namespace fsot::ui {

struct PointDrawStyle {
    float radius_px = 3.0f;
    bool tiled = false;             // draw the 3x3 toroidal tiling around the set
    float outer_tile_alpha = 0.35f; // how strongly the eight copies show
    const TextureImage* underlay = nullptr;  // target density under the points, or none
    float underlay_opacity = 0.55f;
};

// Draws points as instanced sprites (one quad per point, a disc in the fragment shader) into
// a render target: the domain square on a darker canvas, the optional target underlay, then
// the points. Costs one draw call per tile whatever the point count.
class PointRenderer {
public:
    PointRenderer();
    void draw(const RenderTarget& target, const ViewMapping& mapping, const PointBuffer& points,
              const PointDrawStyle& style);

private:
    void clear_domain(const RenderTarget& target, const ViewMapping& mapping, bool tiled);
    void draw_underlay(const ViewMapping& mapping, const PointDrawStyle& style);
    void draw_points(const RenderTarget& target, const ViewMapping& mapping, const PointBuffer& points,
                     const PointDrawStyle& style);

    ShaderProgram point_program_, underlay_program_;
    GlBuffer corners_;
    GlVertexArray point_vao_, underlay_vao_;
};

}  // namespace fsot::ui
