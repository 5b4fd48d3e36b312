#include "app/studio/egl_offscreen_window.h"

#include <backends/imgui_impl_opengl3.h>
#include <imgui.h>

#include <cfloat>

#include "app/egl/egl_context.h"
#include "core/error.h"
#include "ui/gl.h"
#include "ui/theme.h"

namespace fsot::studio {

EglOffscreenWindow::EglOffscreenWindow(int width, int height)
    : context_(std::make_unique<EglContext>()), width_(width), height_(height) {
    if (!context_->ok())
        throw Error("--offscreen: no headless OpenGL 3.3 context through EGL (" +
                    context_->why_not() + ")");
    glGenRenderbuffers(1, &color_);
    glBindRenderbuffer(GL_RENDERBUFFER, color_);
    glRenderbufferStorage(GL_RENDERBUFFER, GL_RGBA8, width, height);
    glGenFramebuffers(1, &framebuffer_);
    glBindFramebuffer(GL_FRAMEBUFFER, framebuffer_);
    glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, color_);
    if (glCheckFramebufferStatus(GL_FRAMEBUFFER) != GL_FRAMEBUFFER_COMPLETE)
        throw Error("--offscreen: cannot make a " + std::to_string(width) + " x " +
                    std::to_string(height) + " framebuffer");

    IMGUI_CHECKVERSION();
    ImGui::CreateContext();
    ImGuiIO& io = ImGui::GetIO();
    io.IniFilename = nullptr;
    io.BackendPlatformName = "fsot offscreen";
    ui::apply_theme();
    ImGui_ImplOpenGL3_Init("#version 330 core");
}

EglOffscreenWindow::~EglOffscreenWindow() {
    ImGui_ImplOpenGL3_Shutdown();
    ImGui::DestroyContext();
    glDeleteFramebuffers(1, &framebuffer_);
    glDeleteRenderbuffers(1, &color_);
}

void EglOffscreenWindow::begin_frame(double) {
    ImGui_ImplOpenGL3_NewFrame();
    set_font_filter();
    ImGuiIO& io = ImGui::GetIO();
    io.DisplaySize = ImVec2(float(width_), float(height_));
    io.DisplayFramebufferScale = ImVec2(1, 1);
    io.DeltaTime = 1.0f / 60.0f;  // no clock in the UI's state: frames render the same every run
    io.MousePos = ImVec2(-FLT_MAX, -FLT_MAX);
    ImGui::NewFrame();
}

void EglOffscreenWindow::render_ui() {
    ImGui::Render();
    glBindFramebuffer(GL_FRAMEBUFFER, framebuffer_);
    glViewport(0, 0, width_, height_);
    const ImVec4 bg = ImGui::GetStyle().Colors[ImGuiCol_WindowBg];
    glClearColor(bg.x, bg.y, bg.z, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT);
    ImGui_ImplOpenGL3_RenderDrawData(ImGui::GetDrawData());
}

// Nothing to present; a flush keeps the GPU busy with this frame while the next is built.
void EglOffscreenWindow::swap() { glFlush(); }

void EglOffscreenWindow::client_rect(int* x, int* y, int* width, int* height) const {
    *x = *y = 0;
    *width = width_;
    *height = height_;
}

}  // namespace fsot::studio
