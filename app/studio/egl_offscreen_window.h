#pragma once
#include <memory>
#include <string>
#include <vector>

#include "app/studio/window.h"

namespace fsot {
class EglContext;  // app/egl/egl_context.h
}

namespace fsot::studio {

// The studio without a display: an EGL context (on the CUDA device where there is one) drawing
// into an offscreen framebuffer of a fixed size, Dear ImGui with its OpenGL3 backend and no
// platform backend (no input: the mouse is nowhere, no keys, no drops). For headless runs
// (--frames, --screenshot, --bench-frames) on GPU servers and in CI without X.
class EglOffscreenWindow final : public Window {
  public:
    EglOffscreenWindow(int width, int height);  // throws an Error when EGL has no context
    ~EglOffscreenWindow() override;
    EglOffscreenWindow(const EglOffscreenWindow&) = delete;
    EglOffscreenWindow& operator=(const EglOffscreenWindow&) = delete;

    bool should_close() const override { return close_; }
    void request_close() override { close_ = true; }
    void begin_frame(double wait_seconds) override;  // never waits: there is no input
    void render_ui() override;
    void swap() override;
    int framebuffer_width() const override { return width_; }
    int framebuffer_height() const override { return height_; }
    unsigned int framebuffer() const override { return framebuffer_; }
    void client_rect(int* x, int* y, int* width, int* height) const override;
    std::vector<std::string> take_dropped_paths() override { return {}; }
    std::vector<KeyPress> take_key_presses() override { return {}; }

  private:
    std::unique_ptr<EglContext> context_;
    int width_ = 0, height_ = 0;
    unsigned int framebuffer_ = 0, color_ = 0;
    bool close_ = false;
};

}  // namespace fsot::studio
