#pragma once
#include <string>
#include <vector>

struct GLFWwindow;

namespace fsot::studio {

// The studio's window: GLFW with an OpenGL 3.3 core context (Mesa llvmpipe under Xvfb as
// well as real GPUs), Dear ImGui with its GLFW and OpenGL3 backends, and files dropped on
// the window. One per process; throws an Error when no display or context is available.
class GlfwWindow {
  public:
    GlfwWindow(int width, int height, const std::string& title);
    ~GlfwWindow();
    GlfwWindow(const GlfwWindow&) = delete;
    GlfwWindow& operator=(const GlfwWindow&) = delete;

    GLFWwindow* handle() const { return window_; }
    bool should_close() const;
    void request_close();

    // Polls events and starts an ImGui frame.
    void begin_frame();
    // Headless runs: the pointer (wherever Xvfb put it) must not hover anything, so that
    // screenshots do not depend on it.
    void ignore_mouse(bool ignore) { ignore_mouse_ = ignore; }
    // Draws the ImGui frame into the back buffer (cleared first).
    void render_ui();
    void swap();

    int framebuffer_width() const;
    int framebuffer_height() const;
    // Position of the client area on the screen and its size in screen coordinates.
    void client_rect(int* x, int* y, int* width, int* height) const;
    std::vector<std::string> take_dropped_paths();

    // Key presses since the last call, with their modifier bits (GLFW_MOD_*). Kept apart from
    // ImGui 1.86's key state, which only shows keys still held at the next frame: a press and
    // release within one frame (fast typing, xdotool) would be lost there.
    struct KeyPress {
        int key = 0, mods = 0;
    };
    std::vector<KeyPress> take_key_presses();
    std::string renderer_name() const;  // GL_RENDERER, e.g. "llvmpipe (LLVM 15.0.6, 256 bits)"

  private:
    static void on_drop(GLFWwindow* window, int count, const char** paths);
    static void on_key(GLFWwindow* window, int key, int scancode, int action, int mods);
    GLFWwindow* window_ = nullptr;
    std::vector<std::string> dropped_;
    std::vector<KeyPress> presses_;
    bool font_filter_set_ = false;
    bool ignore_mouse_ = false;
    void (*imgui_key_callback_)(GLFWwindow*, int, int, int, int) = nullptr;
};

}  // namespace fsot::studio
