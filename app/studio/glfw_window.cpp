#include "app/studio/glfw_window.h"

#include <cfloat>
#include <utility>

#include "ui/gl.h"
#define GLFW_INCLUDE_NONE
#include <GLFW/glfw3.h>
#include <backends/imgui_impl_glfw.h>
#include <backends/imgui_impl_opengl3.h>
#include <imgui.h>

#include "core/error.h"
#include "ui/theme.h"

namespace fsot::studio {
namespace {

// GLFW reports failures through a callback; keep the last one for the exception message.
std::string& last_glfw_error() {
    static std::string message;  // GLFW's callback has no user pointer before a window exists
    return message;
}

void on_glfw_error(int, const char* description) {
    last_glfw_error() = description ? description : "?";
}

}  // namespace

GlfwWindow::GlfwWindow(int width, int height, const std::string& title) {
    glfwSetErrorCallback(on_glfw_error);
    if (!glfwInit())
        throw Error("cannot open a window (no display? set DISPLAY or run under Xvfb): " +
                    last_glfw_error());
    glfwWindowHint(GLFW_CONTEXT_VERSION_MAJOR, 3);
    glfwWindowHint(GLFW_CONTEXT_VERSION_MINOR, 3);
    glfwWindowHint(GLFW_OPENGL_PROFILE, GLFW_OPENGL_CORE_PROFILE);
    glfwWindowHint(GLFW_OPENGL_FORWARD_COMPAT, GLFW_TRUE);
    glfwWindowHint(GLFW_SAMPLES, 0);
    window_ = glfwCreateWindow(width, height, title.c_str(), nullptr, nullptr);
    if (!window_) {
        glfwTerminate();
        throw Error("cannot create an OpenGL 3.3 core window: " + last_glfw_error());
    }
    glfwMakeContextCurrent(window_);
    // Pacing is done by the app (Xvfb has no vertical sync to wait for).
    glfwSwapInterval(0);
    glfwSetWindowUserPointer(window_, this);
    glfwSetDropCallback(window_, on_drop);

    IMGUI_CHECKVERSION();
    ImGui::CreateContext();
    ImGuiIO& io = ImGui::GetIO();
    io.IniFilename = nullptr;  // the layout is fixed and every run starts the same
    // No keyboard navigation: Space would both press the focused button and toggle play.
    ui::apply_theme();
    ImGui_ImplGlfw_InitForOpenGL(window_, true);
    ImGui_ImplOpenGL3_Init("#version 330 core");
    // Ours sees every press first, then hands the event on to ImGui's.
    imgui_key_callback_ = glfwSetKeyCallback(window_, on_key);
}

GlfwWindow::~GlfwWindow() {
    ImGui_ImplOpenGL3_Shutdown();
    ImGui_ImplGlfw_Shutdown();
    ImGui::DestroyContext();
    glfwDestroyWindow(window_);
    glfwTerminate();
}

bool GlfwWindow::should_close() const { return glfwWindowShouldClose(window_); }
void GlfwWindow::request_close() { glfwSetWindowShouldClose(window_, GLFW_TRUE); }
void GlfwWindow::cancel_close() { glfwSetWindowShouldClose(window_, GLFW_FALSE); }

void GlfwWindow::begin_frame(double wait_seconds) {
    if (wait_seconds > 0)
        glfwWaitEventsTimeout(wait_seconds);
    else
        glfwPollEvents();
    ImGui_ImplOpenGL3_NewFrame();
    set_font_filter();
    ImGui_ImplGlfw_NewFrame();
    if (ignore_mouse_) ImGui::GetIO().MousePos = ImVec2(-FLT_MAX, -FLT_MAX);
    ImGui::NewFrame();
}

void GlfwWindow::render_ui() {
    ImGui::Render();
    glBindFramebuffer(GL_FRAMEBUFFER, 0);
    glViewport(0, 0, framebuffer_width(), framebuffer_height());
    const ImVec4 bg = ImGui::GetStyle().Colors[ImGuiCol_WindowBg];
    glClearColor(bg.x, bg.y, bg.z, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT);
    ImGui_ImplOpenGL3_RenderDrawData(ImGui::GetDrawData());
}

void GlfwWindow::wake() { glfwPostEmptyEvent(); }

void GlfwWindow::swap() { glfwSwapBuffers(window_); }

int GlfwWindow::framebuffer_width() const {
    int w = 0, h = 0;
    glfwGetFramebufferSize(window_, &w, &h);
    return w;
}

int GlfwWindow::framebuffer_height() const {
    int w = 0, h = 0;
    glfwGetFramebufferSize(window_, &w, &h);
    return h;
}

void GlfwWindow::client_rect(int* x, int* y, int* width, int* height) const {
    glfwGetWindowPos(window_, x, y);
    glfwGetWindowSize(window_, width, height);
}

float GlfwWindow::content_scale() const {
    float x = 1, y = 1;
    glfwGetWindowContentScale(window_, &x, &y);
    return x > 0 ? x : 1.0f;
}

std::vector<std::string> GlfwWindow::take_dropped_paths() { return std::exchange(dropped_, {}); }

std::vector<Window::KeyPress> GlfwWindow::take_key_presses() { return std::exchange(presses_, {}); }

void GlfwWindow::on_key(GLFWwindow* window, int key, int scancode, int action, int mods) {
    auto* self = static_cast<GlfwWindow*>(glfwGetWindowUserPointer(window));
    if (action == GLFW_PRESS) self->presses_.push_back({key, mods});
    if (self->imgui_key_callback_) self->imgui_key_callback_(window, key, scancode, action, mods);
}

void GlfwWindow::on_drop(GLFWwindow* window, int count, const char** paths) {
    auto* self = static_cast<GlfwWindow*>(glfwGetWindowUserPointer(window));
    for (int i = 0; i < count; ++i) self->dropped_.push_back(paths[i]);
}

}  // namespace fsot::studio
