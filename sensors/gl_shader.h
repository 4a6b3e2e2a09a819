#pragma once
// Compiling one GLSL ES shader on the current context, for the camera's renderer and the driver's
// floor benchmark alike.
#include <GLES3/gl3.h>

#include <string>

namespace twin::sensors {

/// Compiles `source` as a shader of `type` (GL_VERTEX_SHADER, GL_FRAGMENT_SHADER). Throws EglError
/// "<who>: shader compile failed: <the driver's log>" when it does not compile.
GLuint compileShaderOrThrow(GLenum type, const std::string& source, const std::string& who);

}  // namespace twin::sensors
