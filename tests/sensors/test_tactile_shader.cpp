// The row shader the GelSight image uses (TactileShader::shadeRow, vectorised) against the scalar
// reference shadingRatio, over slopes up to 60 degrees, depths across the gel and partial
// sensitivity; untouched pixels must come out exactly 1 so the background is reproduced bit for bit.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "sensors/tactile_render.h"

using namespace twin;

TEST(TactileShader, RowMatchesTheScalarReferenceAndLeavesUntouchedPixelsAtOne) {
  for (int shininess : {1, 20, 37, 1000}) {
    TactileOptics o;
    o.shininess = shininess;
    const Eigen::Matrix3d L = tactileLightDirections(o);
    const TactileShader shader(o, L);
    const int n = 401;
    std::vector<float> gx(n), gy(n), d(n), nbh(n), sens(n), out(3 * n);
    for (int i = 0; i < n; ++i) {
      const double a = 2 * M_PI * i / 37.0, slope = std::tan(M_PI / 3 * (i % 11) / 10.0);
      gx[i] = static_cast<float>(slope * std::cos(a));
      gy[i] = static_cast<float>(slope * std::sin(a));
      d[i] = static_cast<float>(3.9 * (i % 13) / 12.0);
      nbh[i] = (i % 7 == 0) ? 0.f : 1.f;
      sens[i] = static_cast<float>(0.25 + 0.75 * (i % 5) / 4.0);
    }
    for (const float* s : {static_cast<const float*>(nullptr), static_cast<const float*>(sens.data())}) {
      shader.shadeRow(gx.data(), gy.data(), d.data(), nbh.data(), s, n, out.data());
      for (int i = 0; i < n; ++i) {
        const Eigen::Vector3f ref = shadingRatio(o, L, gx[i], gy[i], d[i]);
        const float w = s ? s[i] : 1.f;
        for (int c = 0; c < 3; ++c) {
          if (nbh[i] == 0.f) {
            ASSERT_EQ(out[3 * i + c], 1.f) << "untouched pixel " << i;
          } else {
            const float expect = 1.f + w * (ref[c] - 1.f);
            ASSERT_NEAR(out[3 * i + c], expect, 2e-5f * std::max(1.f, std::abs(expect)))
                << "shininess " << shininess << " pixel " << i << " channel " << c;
          }
        }
      }
    }
  }
}
