// The GelSight pipeline's block mask (sensors/tactile_block_mask.h) on small hand-drawn grids:
// dark blocks and their 4 neighbours carry no data, a block is in contact above the threshold,
// marker holes take the vote of their ring, and the opening removes isolated blocks and thin lines
// while patches keep their size but for their corners, with the field's edges left alone.
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "sensors/tactile_block_mask.h"

using namespace twin;

namespace {

// Rows of '0' / '1' (or '.' / '#') to bytes, row-major.
std::vector<std::uint8_t> grid(const std::vector<std::string>& rows) {
  std::vector<std::uint8_t> g;
  for (const std::string& r : rows)
    for (char c : r) g.push_back(c == '1' || c == '#' ? 1 : 0);
  return g;
}

std::vector<std::string> draw(const std::vector<std::uint8_t>& g, int bw) {
  std::vector<std::string> rows;
  for (std::size_t i = 0; i < g.size(); i += bw) {
    std::string r;
    for (int j = 0; j < bw; ++j) r += g[i + j] ? '#' : '.';
    rows.push_back(r);
  }
  return rows;
}

// Block differences: 10 where `on`, 0 elsewhere; threshold 5.
std::vector<float> diffs(const std::vector<std::uint8_t>& on) {
  std::vector<float> d(on.size());
  for (std::size_t i = 0; i < on.size(); ++i) d[i] = on[i] ? 10.f : 0.f;
  return d;
}

}  // namespace

TEST(TactileBlockMask, DarkBlocksAndTheirFourNeighboursCarryNoData) {
  const int bw = 5, bh = 4;
  const auto dark = grid({"#....",  //
                          ".....",  //
                          "...#.",  //
                          "....."});
  std::vector<std::uint8_t> valid(bw * bh);
  BlockMaskScratch s;
  markValidBlocks(dark.data(), bw, bh, s, valid.data());
  EXPECT_EQ(draw(valid, bw), (std::vector<std::string>{"..###",  //
                                                        ".##.#",  //
                                                        "##...",  //
                                                        "###.#"}));
}

TEST(TactileBlockMask, AMarkerInsideAPatchIsFilledAndOneOnItsRimIsNot) {
  const int bw = 9, bh = 7;
  // A band of contact over columns 1-5. Two markers, each a cross of 5 invalid blocks: one inside
  // the band (all of its ring in contact: filled) and one centred just outside its right edge
  // (5 of 12 ring blocks in contact: not filled, so the band does not grow toward it, and the one
  // band block under the cross stays unknown).
  const auto on = grid({".#####...", ".#####...", ".#####...", ".#####...", ".#####...", ".#####...", ".#####..."});
  const auto valid = grid({"#########",  //
                           "###.#####",  //
                           "##...####",  //
                           "###.##.##",  //
                           "#####...#",  //
                           "######.##",  //
                           "#########"});
  std::vector<std::uint8_t> mask;
  BlockMaskScratch s;
  contactMaskFromBlocks(diffs(on).data(), valid.data(), bw, bh, 5.f, s, mask);
  EXPECT_EQ(draw(mask, bw), (std::vector<std::string>{".#####...",  //
                                                       ".#####...",  //
                                                       ".#####...",  //
                                                       ".#####...",  //
                                                       ".####....",  //
                                                       ".#####...",  //
                                                       ".#####..."}));
}

TEST(TactileBlockMask, TheOpeningDropsIsolatedBlocksAndThinLinesAndRoundsCorners) {
  const int bw = 9, bh = 6;
  // A 4 x 4 patch in the field's corner (outside the field a block's neighbour is itself, so its
  // edges stay; its one inner corner goes), an isolated block and a one-block-wide line (gone).
  const auto on = grid({"####.....",  //
                        "####..#..",  //
                        "####.....",  //
                        "####.....",  //
                        ".........",  //
                        "....####."});
  const std::vector<std::uint8_t> valid(bw * bh, 1);
  std::vector<std::uint8_t> mask;
  BlockMaskScratch s;
  contactMaskFromBlocks(diffs(on).data(), valid.data(), bw, bh, 5.f, s, mask);
  EXPECT_EQ(draw(mask, bw), (std::vector<std::string>{"####.....",  //
                                                       "####.....",  //
                                                       "####.....",  //
                                                       "###......",  //
                                                       ".........",  //
                                                       "........."}));
}

TEST(TactileBlockMask, BelowTheThresholdNothingIsInContact) {
  const int bw = 4, bh = 4;
  const std::vector<float> d(bw * bh, 5.f);  // equal to the threshold: not above it
  const std::vector<std::uint8_t> valid(bw * bh, 1);
  std::vector<std::uint8_t> mask;
  BlockMaskScratch s;
  contactMaskFromBlocks(d.data(), valid.data(), bw, bh, 5.f, s, mask);
  EXPECT_EQ(mask, std::vector<std::uint8_t>(bw * bh, 0));
  contactMaskFromBlocks(std::vector<float>(bw * bh, 5.01f).data(), valid.data(), bw, bh, 5.f, s, mask);
  EXPECT_EQ(mask, std::vector<std::uint8_t>(bw * bh, 1));
}
