#pragma once
// Small GL helpers shared by the camera's renderer and the driver's floor benchmark: compiling one
// GLSL ES shader on the current context, and naming a GL code in an error message.
#include <GLES3/gl3.h>

#include <string>

namespace twin::sensors {

/// Compiles `source` as a shader of `type` (GL_VERTEX_SHADER, GL_FRAGMENT_SHADER). Throws EglError
/// "<who>: shader compile failed: <the driver's log>" when it does not compile.
GLuint compileShaderOrThrow(GLenum type, const std::string& source, const std::string& who);

/// A GL enum as the headers and the specification write it, e.g. "0x502" for GL_INVALID_OPERATION.
std::string glEnumHex(GLenum code);

}  // namespace twin::sensors
