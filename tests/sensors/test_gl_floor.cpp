// The driver's floor (sensors/gl_floor.h), which `twin bench --camera` prints beside the camera's
// frame cost: it must really draw and read back, and refuse arguments it cannot time.
#include <gtest/gtest.h>

#include <cmath>

#include "core/error.h"
#include "sensors/egl_context.h"
#include "sensors/gl_floor.h"

using namespace twin::sensors;

TEST(GlFloor, DrawsAndTimesEveryTargetCount) {
  auto ctx = EglContext::create();
  for (int targets = 1; targets <= 3; ++targets) {
    // Throws if the image's centre was not drawn: a frame that timed nothing is not a floor.
    const double ms = glFloorFrameMs(targets, 64, 48, 8, 3);
    EXPECT_TRUE(std::isfinite(ms) && ms > 0) << targets << " targets: " << ms << " ms";
  }
}

TEST(GlFloor, SizeThatIsNotAMultipleOfTheGridIsCovered) {
  auto ctx = EglContext::create();
  EXPECT_GT(glFloorFrameMs(3, 37, 23, 50, 1), 0.0);
}

TEST(GlFloor, RefusesArgumentsItCannotTime) {
  auto ctx = EglContext::create();
  EXPECT_THROW(glFloorFrameMs(0, 64, 48, 8, 1), twin::InvariantError);
  EXPECT_THROW(glFloorFrameMs(4, 64, 48, 8, 1), twin::InvariantError);
  EXPECT_THROW(glFloorFrameMs(1, 0, 48, 8, 1), twin::InvariantError);
  EXPECT_THROW(glFloorFrameMs(1, 64, 48, 1, 1), twin::InvariantError);
  EXPECT_THROW(glFloorFrameMs(1, 64, 48, 8, 0), twin::InvariantError);
}
