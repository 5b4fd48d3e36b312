#include "ui/render_cache.h"

namespace fsot::ui {

GLint RenderCache::current_framebuffer() const {
    GLint bound = 0;
    glGetIntegerv(GL_DRAW_FRAMEBUFFER_BINDING, &bound);
    return bound;
}

GLint RenderCache::begin_drawing(int width, int height) {
    const GLint previous = current_framebuffer();
    if (!framebuffer_) {
        framebuffer_ = GlFramebuffer::create();
        color_ = GlTexture::create();
    }
    glBindFramebuffer(GL_FRAMEBUFFER, framebuffer_.id());
    if (width != width_ || height != height_) {
        glBindTexture(GL_TEXTURE_2D, color_.id());
        glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA8, width, height, 0, GL_RGBA, GL_UNSIGNED_BYTE,
                     nullptr);
        glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
        glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
        glBindTexture(GL_TEXTURE_2D, 0);
        glFramebufferTexture2D(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_TEXTURE_2D, color_.id(), 0);
        width_ = width;
        height_ = height;
    }
    return previous;
}

void RenderCache::copy(GLint into, const GlViewport& target, const GlViewport& scissor) const {
    glBindFramebuffer(GL_READ_FRAMEBUFFER, framebuffer_.id());
    glBindFramebuffer(GL_DRAW_FRAMEBUFFER, GLuint(into));
    glEnable(GL_SCISSOR_TEST);  // blits obey the scissor: the view's clip rectangle
    glScissor(scissor.x, scissor.y, scissor.width, scissor.height);
    glBlitFramebuffer(0, 0, width_, height_, target.x, target.y, target.x + width_,
                      target.y + height_, GL_COLOR_BUFFER_BIT, GL_NEAREST);
    glBindFramebuffer(GL_FRAMEBUFFER, GLuint(into));
}

}  // namespace fsot::ui
