#include "app/egl/egl_context.h"

#include <EGL/egl.h>
#include <EGL/eglext.h>

#include <vector>

#include "ui/gl.h"

namespace fsot {
namespace {

template <class F>
F egl_function(const char* name) {
    return reinterpret_cast<F>(eglGetProcAddress(name));
}

// The EGL display to use, or EGL_NO_DISPLAY.
EGLDisplay pick_display() {
    auto query_devices = egl_function<PFNEGLQUERYDEVICESEXTPROC>("eglQueryDevicesEXT");
    auto query_attrib = egl_function<PFNEGLQUERYDEVICEATTRIBEXTPROC>("eglQueryDeviceAttribEXT");
    auto platform_display =
        egl_function<PFNEGLGETPLATFORMDISPLAYEXTPROC>("eglGetPlatformDisplayEXT");
    if (query_devices && platform_display) {
        EGLint count = 0;
        std::vector<EGLDeviceEXT> devices(16);
        if (query_devices(EGLint(devices.size()), devices.data(), &count) && count > 0) {
            devices.resize(std::size_t(count));
            EGLDeviceEXT chosen = devices[0];
            for (EGLDeviceEXT d : devices) {
                EGLAttrib cuda = -1;
                if (query_attrib && query_attrib(d, EGL_CUDA_DEVICE_NV, &cuda) && cuda == 0) {
                    chosen = d;
                    break;
                }
            }
            eglGetError();  // a device without the CUDA attribute leaves an error behind
            EGLDisplay dpy = platform_display(EGL_PLATFORM_DEVICE_EXT, chosen, nullptr);
            if (dpy != EGL_NO_DISPLAY) return dpy;
        }
    }
    return eglGetDisplay(EGL_DEFAULT_DISPLAY);
}

}  // namespace

EglContext::EglContext() {
    EGLDisplay dpy = pick_display();
    EGLint major = 0, minor = 0;
    if (dpy == EGL_NO_DISPLAY || !eglInitialize(dpy, &major, &minor)) {
        why_not_ = "no EGL display";
        return;
    }
    display_ = dpy;
    if (!eglBindAPI(EGL_OPENGL_API)) {
        why_not_ = "EGL has no desktop OpenGL";
        return;
    }
    // Any surface type (the default asks for windows, which a device display has none of).
    const EGLint config_attribs[] = {EGL_SURFACE_TYPE, 0, EGL_RENDERABLE_TYPE, EGL_OPENGL_BIT,
                                     EGL_NONE};
    EGLConfig config;
    EGLint configs = 0;
    if (!eglChooseConfig(dpy, config_attribs, &config, 1, &configs) || configs < 1) {
        why_not_ = "no EGL config for OpenGL";
        return;
    }
    const EGLint context_attribs[] = {EGL_CONTEXT_MAJOR_VERSION,
                                      3,
                                      EGL_CONTEXT_MINOR_VERSION,
                                      3,
                                      EGL_CONTEXT_OPENGL_PROFILE_MASK,
                                      EGL_CONTEXT_OPENGL_CORE_PROFILE_BIT,
                                      EGL_NONE};
    EGLContext ctx = eglCreateContext(dpy, config, EGL_NO_CONTEXT, context_attribs);
    if (ctx == EGL_NO_CONTEXT) {
        why_not_ = "eglCreateContext failed";
        return;
    }
    // Surfaceless (EGL_KHR_surfaceless_context): users draw into framebuffer objects.
    if (!eglMakeCurrent(dpy, EGL_NO_SURFACE, EGL_NO_SURFACE, ctx)) {
        eglDestroyContext(dpy, ctx);
        why_not_ = "eglMakeCurrent without a surface failed";
        return;
    }
    context_ = ctx;
    if (const GLubyte* r = glGetString(GL_RENDERER)) renderer_ = reinterpret_cast<const char*>(r);
}

EglContext::~EglContext() {
    if (!display_) return;
    eglMakeCurrent(display_, EGL_NO_SURFACE, EGL_NO_SURFACE, EGL_NO_CONTEXT);
    if (context_) eglDestroyContext(display_, context_);
    eglTerminate(display_);
}

}  // namespace fsot
