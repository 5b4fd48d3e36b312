#include "ui/point_renderer.h"

#include <algorithm>
#include <cmath>

#include "ui/theme.h"

namespace fsot::ui {
namespace {

constexpr float kCorners[] = {-1, -1, 1, -1, -1, 1, 1, 1};  // a triangle strip

struct NdcMapping {
    float scale[2], offset[2];
};

// The unit square -> NDC transform equivalent to `mapping` (pixels, y down).
NdcMapping ndc_of(const ViewMapping& m) {
    NdcMapping n;
    n.scale[0] = float(2 * m.scale / m.width);
    n.scale[1] = float(2 * m.scale / m.height);
    n.offset[0] = float(2 * m.origin_x / m.width - 1);
    n.offset[1] = float(1 - 2 * m.origin_y / m.height);
    return n;
}

// The tiles to draw, the set itself last so that it stays on top of its copies.
template <class F>
void for_each_tile(bool tiled, F&& draw_tile) {
    if (tiled)
        for (int ty = -1; ty <= 1; ++ty)
            for (int tx = -1; tx <= 1; ++tx)
                if (tx || ty) draw_tile(float(tx), float(ty), false);
    draw_tile(0.0f, 0.0f, true);
}

}  // namespace

PointRenderer::PointRenderer()
    : point_program_("points.vert", "points.frag"),
      underlay_program_("underlay.vert", "underlay.frag"),
      corners_(GlBuffer::create()),
      point_vao_(GlVertexArray::create()),
      underlay_vao_(GlVertexArray::create()) {
    glBindBuffer(GL_ARRAY_BUFFER, corners_.id());
    glBufferData(GL_ARRAY_BUFFER, sizeof(kCorners), kCorners, GL_STATIC_DRAW);
    // The underlay is one quad per tile; points are point sprites (no corners).
    glBindVertexArray(underlay_vao_.id());
    glBindBuffer(GL_ARRAY_BUFFER, corners_.id());
    glEnableVertexAttribArray(0);
    glVertexAttribPointer(0, 2, GL_FLOAT, GL_FALSE, 0, nullptr);
    glBindVertexArray(0);
    glBindBuffer(GL_ARRAY_BUFFER, 0);
}

void PointRenderer::draw(const GlViewport& viewport, const GlViewport& scissor,
                         const ViewMapping& mapping, const PointBuffer& points,
                         const PointDrawStyle& style) {
    glViewport(viewport.x, viewport.y, viewport.width, viewport.height);
    clear_backgrounds(viewport, scissor, mapping, style.tiled, style.paper);
    glEnable(GL_SCISSOR_TEST);
    glScissor(scissor.x, scissor.y, scissor.width, scissor.height);
    glEnable(GL_BLEND);
    glBlendEquation(GL_FUNC_ADD);
    glBlendFuncSeparate(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA, GL_ONE, GL_ONE_MINUS_SRC_ALPHA);
    glDisable(GL_DEPTH_TEST);
    glDisable(GL_CULL_FACE);
    if (style.underlay && !style.underlay->empty()) draw_underlay(mapping, style);
    if (points.count() > 0) draw_points(viewport, mapping, points, style);
    glBindVertexArray(0);
    glUseProgram(0);
}

void PointRenderer::clear_backgrounds(const GlViewport& viewport, const GlViewport& scissor,
                                      const ViewMapping& mapping, bool tiled,
                                      const PaperStyle& paper) {
    const Rgb canvas = theme_color(ThemeColor::Canvas);
    const Rgb domain = !paper.on     ? theme_color(ThemeColor::Domain)
                       : paper.white ? Rgb{1.0f, 1.0f, 1.0f}
                                     : Rgb{0.0f, 0.0f, 0.0f};
    glEnable(GL_SCISSOR_TEST);
    glScissor(scissor.x, scissor.y, scissor.width, scissor.height);
    glClearColor(canvas.r, canvas.g, canvas.b, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT);
    // The domain square (and its tiles) as a lighter rectangle; on paper, the image's rectangle.
    const double lo = tiled ? -1 : 0,
                 hi_x = paper.on ? paper.extent_x
                        : tiled  ? 2
                                 : 1,
                 hi_y = paper.on ? paper.extent_y
                        : tiled  ? 2
                                 : 1;
    // Mapping pixels are y-down within the viewport; GL's are y-up from its bottom.
    double x0 = viewport.x + mapping.to_pixel_x(lo), x1 = viewport.x + mapping.to_pixel_x(hi_x);
    double y0 = viewport.y + viewport.height - mapping.to_pixel_y(lo);
    double y1 = viewport.y + viewport.height - mapping.to_pixel_y(hi_y);
    int left = int(std::floor(std::max(double(scissor.x), x0)));
    int right = int(std::ceil(std::min(double(scissor.x + scissor.width), x1)));
    int bottom = int(std::floor(std::max(double(scissor.y), y0)));
    int top = int(std::ceil(std::min(double(scissor.y + scissor.height), y1)));
    if (right <= left || top <= bottom) return;
    glScissor(left, bottom, right - left, top - bottom);
    glClearColor(domain.r, domain.g, domain.b, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT);
}

void PointRenderer::draw_underlay(const ViewMapping& mapping, const PointDrawStyle& style) {
    NdcMapping ndc = ndc_of(mapping);
    const Rgb tint = theme_color(ThemeColor::Underlay);
    underlay_program_.use();
    glUniform2fv(underlay_program_.uniform("domain_to_ndc_scale"), 1, ndc.scale);
    glUniform2fv(underlay_program_.uniform("domain_to_ndc_offset"), 1, ndc.offset);
    glUniform3f(underlay_program_.uniform("tint"), tint.r, tint.g, tint.b);
    glUniform1i(underlay_program_.uniform("density"), 0);
    glActiveTexture(GL_TEXTURE0);
    glBindTexture(GL_TEXTURE_2D, style.underlay->id());
    glBindVertexArray(underlay_vao_.id());
    for_each_tile(style.tiled, [&](float tx, float ty, bool main) {
        glUniform2f(underlay_program_.uniform("tile_offset"), tx, ty);
        glUniform1f(underlay_program_.uniform("opacity"),
                    style.underlay_opacity * (main ? 1.0f : style.outer_tile_alpha));
        glDrawArrays(GL_TRIANGLE_STRIP, 0, 4);
    });
    glBindTexture(GL_TEXTURE_2D, 0);
}

void PointRenderer::draw_points(const GlViewport& viewport, const ViewMapping& mapping,
                                const PointBuffer& points, const PointDrawStyle& style) {
    // Density-adaptive sprites: below a minimum size a sprite stays that size and its
    // opacity carries its coverage, so dense sets read as density instead of a solid blob.
    constexpr float kMinRadius = 0.75f;
    const float radius = std::max(style.radius_px, kMinRadius);
    const float density_alpha =
        std::min(1.0f, (style.radius_px / kMinRadius) * (style.radius_px / kMinRadius));
    const float size = 2 * radius + 1;  // + the antialiased edge
    // Point sprites are dropped whole when their centre leaves the viewport: draw into a
    // viewport wider by half a sprite (the scissor still keeps them in the view), so that
    // points at the view's edge are cut, not dropped.
    const int pad = int(std::ceil(size / 2)) + 1;
    ViewMapping wide = mapping;
    wide.origin_x += pad;
    wide.origin_y += pad;
    wide.width += 2 * pad;
    wide.height += 2 * pad;
    glViewport(viewport.x - pad, viewport.y - pad, viewport.width + 2 * pad,
               viewport.height + 2 * pad);
    const NdcMapping ndc = ndc_of(wide);
    point_program_.use();
    glUniform2fv(point_program_.uniform("domain_to_ndc_scale"), 1, ndc.scale);
    glUniform2fv(point_program_.uniform("domain_to_ndc_offset"), 1, ndc.offset);
    glUniform1f(point_program_.uniform("point_size"), size);
    glUniform1f(point_program_.uniform("density_alpha"), density_alpha);
    glUniform1f(point_program_.uniform("edge_softness"), std::min(1.0f, 1.5f / (radius + 0.5f)));
    glUniform1f(point_program_.uniform("rim_strength"),
                radius >= 2.5f && !style.paper.on ? 0.6f : 0.0f);
    // Paper: inks multiply what is under them (the shader writes mix(1, ink, coverage)),
    // lights add up; the alpha channel keeps the paper's.
    const int blend = !style.paper.on ? 0 : style.paper.white ? 1 : 2;
    glUniform1i(point_program_.uniform("blend_mode"), blend);
    if (blend == 1) glBlendFuncSeparate(GL_ZERO, GL_SRC_COLOR, GL_ZERO, GL_ONE);
    if (blend == 2) glBlendFuncSeparate(GL_SRC_ALPHA, GL_ONE, GL_ZERO, GL_ONE);
    glEnable(GL_PROGRAM_POINT_SIZE);

    glBindVertexArray(point_vao_.id());
    glBindBuffer(GL_ARRAY_BUFFER, points.position_buffer());
    glEnableVertexAttribArray(1);
    glVertexAttribPointer(1, 2, GL_FLOAT, GL_FALSE, 0, nullptr);
    glBindBuffer(GL_ARRAY_BUFFER, points.color_buffer());
    glEnableVertexAttribArray(2);
    glVertexAttribPointer(2, 4, GL_UNSIGNED_BYTE, GL_TRUE, 0, nullptr);
    glBindBuffer(GL_ARRAY_BUFFER, 0);

    for_each_tile(style.tiled, [&](float tx, float ty, bool main) {
        glUniform2f(point_program_.uniform("tile_offset"), tx, ty);
        glUniform1f(point_program_.uniform("tile_alpha"), main ? 1.0f : style.outer_tile_alpha);
        glDrawArrays(GL_POINTS, 0, GLsizei(points.count()));
    });
    glDisable(GL_PROGRAM_POINT_SIZE);
    glBlendFuncSeparate(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA, GL_ONE, GL_ONE_MINUS_SRC_ALPHA);
    glViewport(viewport.x, viewport.y, viewport.width, viewport.height);
}

}  // namespace fsot::ui
