#pragma once
#include <string>
#include <vector>

namespace fsot::studio {

// Where the studio draws: an OpenGL 3.3 core context with Dear ImGui set up on it, and the
// input the frame loop reads. GlfwWindow is the desktop window; EglOffscreenWindow renders
// into an offscreen framebuffer for headless runs on machines without a display.
class Window {
  public:
    virtual ~Window() = default;

    virtual bool should_close() const = 0;
    virtual void request_close() = 0;
    // Clears a close request (from the window's close button) that the app has taken over.
    virtual void cancel_close() {}
    // Takes the events that came (waiting up to `wait_seconds` for one when that is > 0: the
    // app idles so when nothing changes) and starts an ImGui frame.
    virtual void begin_frame(double wait_seconds = 0) = 0;
    // Ends a wait in begin_frame early; callable from any thread (the workers call it when
    // a result is ready).
    virtual void wake() {}
    // Headless runs: the pointer (wherever Xvfb put it) must not hover anything, so that
    // screenshots do not depend on it.
    void ignore_mouse(bool ignore) { ignore_mouse_ = ignore; }
    // Draws the ImGui frame into the frame's colour buffer (cleared first), which stays bound
    // for reading until swap().
    virtual void render_ui() = 0;
    virtual void swap() = 0;

    virtual int framebuffer_width() const = 0;
    virtual int framebuffer_height() const = 0;
    // The GL framebuffer the frame is drawn into (0: the window's back buffer).
    virtual unsigned int framebuffer() const { return 0; }
    // Position of the client area on the screen and its size in screen coordinates.
    virtual void client_rect(int* x, int* y, int* width, int* height) const = 0;
    virtual std::vector<std::string> take_dropped_paths() = 0;

    // Key presses since the last call, with their modifier bits (GLFW_MOD_*). Kept apart from
    // ImGui 1.86's key state, which only shows keys still held at the next frame: a press and
    // release within one frame (fast typing, xdotool) would be lost there.
    struct KeyPress {
        int key = 0, mods = 0;
    };
    virtual std::vector<KeyPress> take_key_presses() = 0;
    std::string renderer_name() const;  // GL_RENDERER, e.g. "llvmpipe (LLVM 15.0.6, 256 bits)"

    // The monitor's content scale (HiDPI: 2 on a 200% display); 1 offscreen.
    virtual float content_scale() const { return 1.0f; }
    // Restyles the UI and remakes the font at `scale` (between frames).
    void apply_ui_scale(float scale);
    float ui_scale() const { return ui_scale_; }

  protected:
    // For both kinds: the font atlas sampled with nearest filtering (see the .cpp), once.
    void set_font_filter();
    bool ignore_mouse_ = false;

  private:
    bool font_filter_set_ = false;
    float ui_scale_ = 1.0f;
};

}  // namespace fsot::studio
