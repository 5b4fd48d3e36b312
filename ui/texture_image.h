#pragma once
#include <cstdint>
#include <vector>

#include "ui/gl_object.h"

namespace fsot::ui {

// A 2D texture filled from the host: spectrum images (RGBA8) and the target underlay (one
// 8-bit channel). Row 0 of the data is the top of the image.
class TextureImage {
  public:
    TextureImage() : texture_(GlTexture::create()) {}
    void upload_rgba8(int width, int height, const std::vector<std::uint8_t>& rgba, bool smooth);
    void upload_r8(int width, int height, const std::vector<std::uint8_t>& values, bool smooth);

    GLuint id() const { return texture_.id(); }
    int width() const { return width_; }
    int height() const { return height_; }
    bool empty() const { return width_ == 0; }

  private:
    void upload(int width, int height, GLint internal, GLenum format, const void* data,
                bool smooth);
    GlTexture texture_;
    int width_ = 0, height_ = 0;
};

}  // namespace fsot::ui
