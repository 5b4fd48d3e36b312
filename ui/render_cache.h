#pragma once
#include "ui/gl_object.h"
#include "ui/point_renderer.h"

namespace fsot::ui {

// An offscreen copy of a view: drawn into only when what the view shows changed, and copied
// to the screen (one blit, whatever it holds) on every other frame. Large point sets on a
// software rasterizer cost hundreds of milliseconds to draw and nothing to copy, and the UI
// redraws far more often than the optimizer publishes points.
class RenderCache {
  public:
    // Makes the cache `width` x `height` (keeping its storage when the size is the same) and
    // binds it for drawing; draw with the viewport (0, 0, width, height). Returns the
    // framebuffer that was bound, for copy().
    GLint begin_drawing(int width, int height);
    // Copies the cache into `target` of framebuffer `into` (clipped to `scissor`) and leaves
    // `into` bound.
    void copy(GLint into, const GlViewport& target, const GlViewport& scissor) const;
    GLint current_framebuffer() const;

  private:
    GlFramebuffer framebuffer_;
    GlTexture color_;
    int width_ = 0, height_ = 0;
};

}  // namespace fsot::ui
