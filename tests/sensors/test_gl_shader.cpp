// The GL helpers the renderer and the floor benchmark share (sensors/gl_shader.h): error messages
// must name GL codes as the specification writes them, and a shader that does not compile must
// say so with the driver's log.
#include <gtest/gtest.h>

#include <string>

#include "sensors/egl_context.h"
#include "sensors/gl_shader.h"

using namespace twin::sensors;

TEST(GlShader, GlCodesAreWrittenInHexadecimal) {
  EXPECT_EQ(glEnumHex(GL_INVALID_OPERATION), "0x502");
  EXPECT_EQ(glEnumHex(GL_FRAMEBUFFER_INCOMPLETE_ATTACHMENT), "0x8CD6");
  EXPECT_EQ(glEnumHex(GL_NO_ERROR), "0x0");
}

TEST(GlShader, AShaderThatDoesNotCompileThrowsWithWhoAndTheLog) {
  auto ctx = EglContext::create();
  const std::string good = "#version 300 es\nvoid main() { gl_Position = vec4(0.0); }\n";
  EXPECT_NE(compileShaderOrThrow(GL_VERTEX_SHADER, good, "test"), 0u);
  try {
    compileShaderOrThrow(GL_VERTEX_SHADER, "#version 300 es\nvoid main() { undeclared = 1.0; }\n", "test");
    FAIL() << "a shader with an undeclared name compiled";
  } catch (const EglError& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("test: shader compile failed"), std::string::npos) << what;
    EXPECT_NE(what.find("undeclared"), std::string::npos) << "no driver log in: " << what;
  }
}
