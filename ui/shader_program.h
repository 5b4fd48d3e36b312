#pragma once
#include <string>

#include "ui/gl.h"

namespace fsot::ui {

// A linked GLSL program from two files of shaders/ (built into the executable). Compile and
// link failures throw an Error carrying the driver's log.
class ShaderProgram {
  public:
    ShaderProgram(const std::string& vertex_file, const std::string& fragment_file);
    ~ShaderProgram();
    ShaderProgram(const ShaderProgram&) = delete;
    ShaderProgram& operator=(const ShaderProgram&) = delete;

    void use() const { glUseProgram(program_); }
    // -1 when the program has no such (active) uniform; glUniform* ignore -1.
    GLint uniform(const char* name) const { return glGetUniformLocation(program_, name); }

  private:
    GLuint program_ = 0;
};

}  // namespace fsot::ui
