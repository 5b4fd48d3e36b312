#include "app/studio/window.h"

#include <backends/imgui_impl_opengl3.h>
#include <imgui.h>

#include <cstdint>

#include "ui/gl.h"
#include "ui/theme.h"

namespace fsot::studio {

std::string Window::renderer_name() const {
    const GLubyte* name = glGetString(GL_RENDERER);
    return name ? reinterpret_cast<const char*>(name) : "unknown";
}

void Window::apply_ui_scale(float scale) {
    ui::apply_theme(scale);
    ImGui_ImplOpenGL3_DestroyFontsTexture();
    ImGui_ImplOpenGL3_CreateFontsTexture();
    font_filter_set_ = false;
    ui_scale_ = scale;
}

void Window::set_font_filter() {
    if (font_filter_set_) return;
    // The OpenGL3 backend makes the font atlas in its first NewFrame, with linear filtering.
    // Glyphs sit on whole pixels, so nearest sampling looks the same and is much cheaper on a
    // software rasterizer (llvmpipe), where every ImGui pixel samples the atlas.
    const GLuint atlas = GLuint(reinterpret_cast<std::uintptr_t>(ImGui::GetIO().Fonts->TexID));
    glBindTexture(GL_TEXTURE_2D, atlas);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
    glBindTexture(GL_TEXTURE_2D, 0);
    font_filter_set_ = true;
}

}  // namespace fsot::studio
