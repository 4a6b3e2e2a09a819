#include "sensors/tactile_block_mask.h"

#include "sensors/vector_clones.h"

namespace twin {
namespace {

// out = 1 - (any of centre, left, right, up, down) over one row; the row's ends see no neighbour
// beyond the field, and `up` / `down` are a zero row at the field's edge.
TWIN_VECTOR_CLONES
void validRow(const std::uint8_t* __restrict up, const std::uint8_t* __restrict mid, const std::uint8_t* __restrict down,
              std::uint8_t* __restrict out, int n) {
  out[0] = !(mid[0] | (n > 1 ? mid[1] : 0) | up[0] | down[0]);
  for (int i = 1; i + 1 < n; ++i) out[i] = (mid[i] | mid[i - 1] | mid[i + 1] | up[i] | down[i]) ^ 1;
  if (n > 1) out[n - 1] = !(mid[n - 1] | mid[n - 2] | up[n - 1] | down[n - 1]);
}

// Erosion (all of the cross) or dilation (any of it) of a 0/1 row; outside the field a block's
// neighbour is the block itself, so the field's edge neither erodes nor grows a patch.
TWIN_VECTOR_CLONES
void morphRow(const std::uint8_t* __restrict up, const std::uint8_t* __restrict mid, const std::uint8_t* __restrict down,
              std::uint8_t* __restrict out, int n, bool erode) {
  if (erode) {
    for (int i = 1; i + 1 < n; ++i) out[i] = mid[i] & mid[i - 1] & mid[i + 1] & up[i] & down[i];
  } else {
    for (int i = 1; i + 1 < n; ++i) out[i] = mid[i] | mid[i - 1] | mid[i + 1] | up[i] | down[i];
  }
  for (int i : {0, n - 1}) {
    const std::uint8_t l = i > 0 ? mid[i - 1] : mid[i], r = i + 1 < n ? mid[i + 1] : mid[i];
    out[i] = erode ? (mid[i] & l & r & up[i] & down[i]) : (mid[i] | l | r | up[i] | down[i]);
  }
}

void morph(const std::vector<std::uint8_t>& in, std::vector<std::uint8_t>& out, int bw, int bh, bool erode) {
  out.resize(in.size());
  for (int by = 0; by < bh; ++by) {
    const std::uint8_t* mid = &in[by * bw];
    morphRow(by > 0 ? mid - bw : mid, mid, by + 1 < bh ? mid + bw : mid, &out[by * bw], bw, erode);
  }
}

// Fills each connected hole (4-connected invalid blocks) in `raw` when most of the valid blocks
// around it are in contact.
void fillHoles(const std::uint8_t* valid, int bw, int bh, BlockMaskScratch& s) {
  const int nb = bw * bh;
  s.filled = s.raw;
  s.seen.assign(nb, 0);
  for (int start = 0; start < nb; ++start) {
    if (valid[start] || s.seen[start]) continue;
    s.holes.clear();
    s.holes.push_back(start);
    s.seen[start] = 1;
    int ring_on = 0, ring_all = 0;
    for (std::size_t h = 0; h < s.holes.size(); ++h) {
      const int k = s.holes[h], bx = k % bw, by = k / bw;
      const int nbr[4] = {bx > 0 ? k - 1 : -1, bx + 1 < bw ? k + 1 : -1, by > 0 ? k - bw : -1, by + 1 < bh ? k + bw : -1};
      for (int q : nbr) {
        if (q < 0) continue;
        if (!valid[q]) {
          if (!s.seen[q]) {
            s.seen[q] = 1;
            s.holes.push_back(q);
          }
        } else {
          ++ring_all;
          ring_on += s.raw[q];
        }
      }
    }
    if (2 * ring_on > ring_all)
      for (int k : s.holes) s.filled[k] = 1;
  }
}

}  // namespace

void markValidBlocks(const std::uint8_t* dark, int bw, int bh, BlockMaskScratch& s, std::uint8_t* valid) {
  s.zero_row.assign(bw, 0);
  const std::uint8_t* zero = s.zero_row.data();
  for (int by = 0; by < bh; ++by) {
    const std::uint8_t* mid = dark + by * bw;
    validRow(by > 0 ? mid - bw : zero, mid, by + 1 < bh ? mid + bw : zero, valid + by * bw, bw);
  }
}

void contactMaskFromBlocks(const float* diff_sum, const std::uint8_t* valid, int bw, int bh, float diff_threshold_sum,
                           BlockMaskScratch& s, std::vector<std::uint8_t>& mask) {
  const int nb = bw * bh;
  s.raw.resize(nb);
  for (int k = 0; k < nb; ++k) s.raw[k] = valid[k] & (diff_sum[k] > diff_threshold_sum);
  fillHoles(valid, bw, bh, s);
  morph(s.filled, s.raw, bw, bh, true);
  morph(s.raw, mask, bw, bh, false);
}

}  // namespace twin
