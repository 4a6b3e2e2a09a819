#pragma once
// The contact mask of the GelSight pipeline (sensors/tactile_features.h), on its blocks of 2 x 2
// pixels: which blocks carry photometric data, which of those differ from the reference frame by
// more than the threshold, marker holes filled by a vote of the blocks around them, and an opening
// that removes isolated noise blocks. Row loops over 0/1 bytes, so that the vectoriser takes them.
#include <cstdint>
#include <vector>

namespace twin {

struct BlockMaskScratch {
  std::vector<std::uint8_t> raw, filled, seen, zero_row;
  std::vector<int> holes;
};

/// valid[k] = 1 where block k and its 4 neighbours hold no dark pixel (marker, dead pixel): a
/// marker's anti-aliased rim is neither marker nor gel, and would read as contact. bw x bh blocks.
void markValidBlocks(const std::uint8_t* dark, int bw, int bh, BlockMaskScratch& s, std::uint8_t* valid);

/// The contact mask (0/1 per block). diff_sum[k] is block k's summed |image - gain x background|
/// over its values; a valid block is in contact when that sum exceeds diff_threshold_sum. Holes
/// (connected invalid blocks, one marker typically) take the majority of the valid blocks that ring
/// them, so a marker inside a patch does not punch a hole and one on its rim does not grow it.
/// Then an opening with a 3 x 3 cross: isolated blocks go, patches keep their size.
void contactMaskFromBlocks(const float* diff_sum, const std::uint8_t* valid, int bw, int bh, float diff_threshold_sum,
                           BlockMaskScratch& s, std::vector<std::uint8_t>& mask);

}  // namespace twin
