#pragma once
#include <utility>

#include "ui/gl.h"

namespace fsot::ui {

// A move-only owner of one OpenGL object name. Empty (0) until `create()`, which needs a
// current context; destroyed with the owner.
template <class Kind>
class GlObject {
  public:
    GlObject() = default;
    static GlObject create() {
        GlObject o;
        Kind::generate(1, &o.id_);
        return o;
    }
    ~GlObject() { reset(); }
    GlObject(GlObject&& other) noexcept : id_(std::exchange(other.id_, 0)) {}
    GlObject& operator=(GlObject&& other) noexcept {
        if (this != &other) {
            reset();
            id_ = std::exchange(other.id_, 0);
        }
        return *this;
    }
    GlObject(const GlObject&) = delete;
    GlObject& operator=(const GlObject&) = delete;

    GLuint id() const { return id_; }
    explicit operator bool() const { return id_ != 0; }
    void reset() {
        if (id_) Kind::destroy(1, &id_);
        id_ = 0;
    }

  private:
    GLuint id_ = 0;
};

struct GlBufferKind {
    static void generate(GLsizei n, GLuint* ids) { glGenBuffers(n, ids); }
    static void destroy(GLsizei n, const GLuint* ids) { glDeleteBuffers(n, ids); }
};
struct GlVertexArrayKind {
    static void generate(GLsizei n, GLuint* ids) { glGenVertexArrays(n, ids); }
    static void destroy(GLsizei n, const GLuint* ids) { glDeleteVertexArrays(n, ids); }
};
struct GlTextureKind {
    static void generate(GLsizei n, GLuint* ids) { glGenTextures(n, ids); }
    static void destroy(GLsizei n, const GLuint* ids) { glDeleteTextures(n, ids); }
};
struct GlFramebufferKind {
    static void generate(GLsizei n, GLuint* ids) { glGenFramebuffers(n, ids); }
    static void destroy(GLsizei n, const GLuint* ids) { glDeleteFramebuffers(n, ids); }
};

using GlBuffer = GlObject<GlBufferKind>;
using GlVertexArray = GlObject<GlVertexArrayKind>;
using GlTexture = GlObject<GlTextureKind>;
using GlFramebuffer = GlObject<GlFramebufferKind>;

}  // namespace fsot::ui
