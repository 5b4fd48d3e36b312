#pragma once
#include "ui/gl_object.h"

namespace fsot::ui {

// An offscreen RGBA8 colour buffer that a view draws into and ImGui shows as an image. The
// texture keeps its name across resizes, so an ImGui::Image recorded earlier in the frame
// still shows the new content.
class RenderTarget {
public:
    RenderTarget();
    // Reallocates only when the size changed.
    void resize(int width, int height);
    // Binds the framebuffer and sets the viewport to it.
    void bind() const;
    static void unbind();

    GLuint texture() const { return color_.id(); }
    int width() const { return width_; }
    int height() const { return height_; }

private:
    GlFramebuffer framebuffer_;
    GlTexture color_;
    int width_ = 0, height_ = 0;
};

}  // namespace fsot::ui
