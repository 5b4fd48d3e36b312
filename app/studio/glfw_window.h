#pragma once
#include <string>
#include <vector>

#include "app/studio/window.h"

struct GLFWwindow;

namespace fsot::studio {

// The studio's desktop window: GLFW with an OpenGL 3.3 core context (Mesa llvmpipe under Xvfb
// as well as real GPUs), Dear ImGui with its GLFW and OpenGL3 backends, and files dropped on
// the window. One per process; throws an Error when no display or context is available.
class GlfwWindow final : public Window {
  public:
    GlfwWindow(int width, int height, const std::string& title);
    ~GlfwWindow() override;
    GlfwWindow(const GlfwWindow&) = delete;
    GlfwWindow& operator=(const GlfwWindow&) = delete;

    bool should_close() const override;
    void request_close() override;
    void cancel_close() override;
    void begin_frame(double wait_seconds) override;
    void wake() override;
    void render_ui() override;
    void swap() override;
    int framebuffer_width() const override;
    int framebuffer_height() const override;
    void client_rect(int* x, int* y, int* width, int* height) const override;
    std::vector<std::string> take_dropped_paths() override;
    std::vector<KeyPress> take_key_presses() override;
    float content_scale() const override;

  private:
    static void on_drop(GLFWwindow* window, int count, const char** paths);
    static void on_key(GLFWwindow* window, int key, int scancode, int action, int mods);
    GLFWwindow* window_ = nullptr;
    std::vector<std::string> dropped_;
    std::vector<KeyPress> presses_;
    void (*imgui_key_callback_)(GLFWwindow*, int, int, int, int) = nullptr;
};

}  // namespace fsot::studio
