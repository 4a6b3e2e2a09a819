#include "sensors/gl_shader.h"

#include <cstdio>

#include "sensors/egl_context.h"

namespace twin::sensors {

GLuint compileShaderOrThrow(GLenum type, const std::string& source, const std::string& who) {
  const GLuint s = glCreateShader(type);
  const char* text = source.c_str();
  glShaderSource(s, 1, &text, nullptr);
  glCompileShader(s);
  GLint ok = 0;
  glGetShaderiv(s, GL_COMPILE_STATUS, &ok);
  if (!ok) {
    char log[2048] = {0};
    glGetShaderInfoLog(s, sizeof(log), nullptr, log);
    glDeleteShader(s);
    throw EglError(who + ": shader compile failed: " + log);
  }
  return s;
}

std::string glEnumHex(GLenum code) {
  char text[16];
  std::snprintf(text, sizeof(text), "0x%X", static_cast<unsigned>(code));
  return text;
}

}  // namespace twin::sensors
