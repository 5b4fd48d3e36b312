#include "ui/texture_image.h"

namespace fsot::ui {

void TextureImage::upload(int width, int height, GLint internal, GLenum format, const void* data,
                          bool smooth) {
    glBindTexture(GL_TEXTURE_2D, texture_.id());
    // Rows of one-byte texels are not 4-byte aligned in general.
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
    glTexImage2D(GL_TEXTURE_2D, 0, internal, width, height, 0, format, GL_UNSIGNED_BYTE, data);
    glPixelStorei(GL_UNPACK_ALIGNMENT, 4);
    GLint filter = smooth ? GL_LINEAR : GL_NEAREST;
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, filter);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, filter);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
    glBindTexture(GL_TEXTURE_2D, 0);
    width_ = width;
    height_ = height;
}

void TextureImage::upload_rgba8(int width, int height, const std::vector<std::uint8_t>& rgba,
                                bool smooth) {
    upload(width, height, GL_RGBA8, GL_RGBA, rgba.data(), smooth);
}

void TextureImage::upload_r8(int width, int height, const std::vector<std::uint8_t>& values,
                             bool smooth) {
    upload(width, height, GL_R8, GL_RED, values.data(), smooth);
}

}  // namespace fsot::ui
