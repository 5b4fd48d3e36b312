#pragma once
// A headless OpenGL 3.3 core context through EGL, current on the creating thread: on the EGL
// device that is CUDA device 0 where there is one (NVIDIA's EGL_NV_device_cuda), else on the
// first EGL device (Mesa's software device), else on the default display. No window, no X
// server: the studio's offscreen mode and the interop tests draw into framebuffer objects.
#include <string>

namespace fsot {

class EglContext {
  public:
    EglContext();  // never throws: check ok() and why_not()
    ~EglContext();
    EglContext(const EglContext&) = delete;
    EglContext& operator=(const EglContext&) = delete;

    bool ok() const { return context_ != nullptr; }
    const std::string& why_not() const { return why_not_; }
    const std::string& renderer() const { return renderer_; }  // GL_RENDERER

  private:
    void* display_ = nullptr;
    void* context_ = nullptr;
    std::string why_not_, renderer_;
};

}  // namespace fsot
