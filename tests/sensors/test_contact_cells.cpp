// ContactCells::nearest (sensors/contact_cells.h) searches ring by ring; it must give the cell, and
// the squared distance's bits, that scanning every cell in order with a strict comparison gives:
// on random lattices with holes, for points inside, beside and far outside them, and for points
// exactly between cells (ties go to the first cell added).
#include <gtest/gtest.h>

#include <cstdint>
#include <limits>

#include "sensors/contact_cells.h"
#include "sensors/tactile_heightmap.h"

using namespace twin;

namespace {

struct Scan {
  const ContactCells::Cell* cell = nullptr;
  double r2 = 0;
};

// The definition: every cell, in the order added, the first strictly nearest kept.
Scan scanAll(const ContactCells& cells, double x, double y) {
  Scan s;
  double best = std::numeric_limits<double>::infinity();
  for (const ContactCells::Cell& c : cells.cells()) {
    const double r2 = (c.x_mm - x) * (c.x_mm - x) + (c.y_mm - y) * (c.y_mm - y);
    if (r2 < best) {
      best = r2;
      s.cell = &c;
    }
  }
  s.r2 = best;
  return s;
}

// A lattice as the pad builds it: every `step`-th pixel of a box, kept where `pressed` says.
template <typename Pressed>
void fill(ContactCells& cells, const TactileGrid& g, const PixelBox& box, int step, Pressed pressed) {
  cells.reset((box.u1 - box.u0) / step + 1, (box.v1 - box.v0) / step + 1, g.xMm(box.u0), g.yMm(box.v0),
              step * g.mm_per_px);
  for (int v = box.v0; v <= box.v1; v += step)
    for (int u = box.u0; u <= box.u1; u += step)
      if (pressed(u, v)) cells.add((u - box.u0) / step, (v - box.v0) / step, g.xMm(u), g.yMm(v), Eigen::Vector2d(u, v));
}

}  // namespace

TEST(ContactCells, RingSearchFindsTheScansCellOnRandomLatticesWithHoles) {
  TactileGrid g;
  std::uint64_t x = 0x243f6a8885a308d3ULL;
  auto next = [&x] {
    x ^= x << 13;
    x ^= x >> 7;
    x ^= x << 17;
    return x;
  };
  ContactCells cells;
  int queries = 0, far = 0;
  for (int trial = 0; trial < 200; ++trial) {
    PixelBox box;
    box.u0 = static_cast<int>(next() % 200);
    box.v0 = static_cast<int>(next() % 150);
    box.u1 = box.u0 + static_cast<int>(next() % 119);
    box.v1 = box.v0 + static_cast<int>(next() % 89);
    const int step = 1 + static_cast<int>(next() % 6);
    const std::uint64_t keep_per_256 = 8 + next() % 248;  // from sparse to nearly full
    fill(cells, g, box, step, [&](int, int) { return next() % 256 < keep_per_256; });
    for (int q = 0; q < 40; ++q) {
      // Anywhere on the pad and a little beyond, often far from a small box.
      const double u = -20.0 + static_cast<double>(next() % 36000) / 100.0;
      const double v = -20.0 + static_cast<double>(next() % 28000) / 100.0;
      const double qx = g.xMm(u), qy = g.yMm(v);
      const Scan want = scanAll(cells, qx, qy);
      double r2 = -1;
      const ContactCells::Cell* got = cells.nearest(qx, qy, r2);
      ASSERT_EQ(got, want.cell) << "trial " << trial << " query " << q;
      if (got != nullptr) {
        EXPECT_EQ(r2, want.r2);
        far += r2 > 25.0;  // over 5 mm away
      }
      ++queries;
    }
  }
  EXPECT_EQ(queries, 8000);
  EXPECT_GT(far, 200) << "the queries must include points far from the cells";
}

TEST(ContactCells, OfEquallyNearCellsTheFirstAddedWins) {
  TactileGrid g;
  g.mm_per_px = 0.0625;  // a power of two: the two distances below are exactly equal
  ContactCells cells;
  const PixelBox box{100, 100, 112, 112};  // a 3 x 3 lattice with step 6
  // Two cells side by side, and a point exactly between them: its nearest lattice point is the
  // second cell's (half a spacing rounds up), so the search meets the second cell first.
  fill(cells, g, box, 6, [](int u, int v) { return u <= 106 && v == 106; });
  ASSERT_EQ(cells.cells().size(), 2u);
  double r2 = 0;
  const ContactCells::Cell* got = cells.nearest(g.xMm(103), g.yMm(106), r2);
  EXPECT_EQ(got, &cells.cells()[0]);
  EXPECT_EQ(got, scanAll(cells, g.xMm(103), g.yMm(106)).cell);
  EXPECT_EQ(r2, 0.1875 * 0.1875);
  // Nudged toward the second: it wins.
  EXPECT_EQ(cells.nearest(g.xMm(103.01), g.yMm(106), r2), &cells.cells()[1]);
}

TEST(ContactCells, AnEmptyLatticeHasNoNearestCell) {
  ContactCells cells;
  double r2 = 0;
  EXPECT_EQ(cells.nearest(0, 0, r2), nullptr);
  cells.reset(4, 3, 0.0, 0.0, 0.5);
  EXPECT_TRUE(cells.empty());
  EXPECT_EQ(cells.nearest(1.0, -1.0, r2), nullptr);
  EXPECT_THROW(cells.add(4, 0, 2.0, 0.0, Eigen::Vector2d::Zero()), std::exception);
}
