// The transverse-cell bit volume of §4.4.2 from a sparse volume's slot table (sparse_cells.h):
// a block of 8³ cells reads the values of its own slot and of the seven slots after it, so when
// no threshold lies in the union of those slots' ranges (min < τ <= max fails for the union, so
// for every cell) the block stays empty without reading a voxel. Only the blocks around the
// surface (in a narrow band: the leaves where the band changes sign) test their cells, with the
// dense build's rule, so the bits are the dense bits of the densified box.
#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>

#include <algorithm>
#include <atomic>

#include "dsr/direct.h"
#include "dsr/dsr_internal.h"

namespace voxlab::dsr {
namespace sparse_bits_internal {

/// Whether some threshold lies in the union of the value ranges of slots s0 ... s1 (inclusive,
/// slot coordinates relative to slots[0]).
template <class T>
bool slotsMayCross(const SparseCellsOf<T>& c, const int64_t s0[3], const int64_t s1[3],
                   const std::vector<double>& taus) {
  float lo = std::numeric_limits<float>::infinity(), hi = -lo;
  for (int64_t z = s0[2]; z <= s1[2]; ++z)
    for (int64_t y = s0[1]; y <= s1[1]; ++y)
      for (int64_t x = s0[0]; x <= s1[0]; ++x) {
        const auto& s = c.slots[size_t((z * c.slot_n[1] + y) * c.slot_n[0] + x)];
        lo = std::min(lo, s.lo);
        hi = std::max(hi, s.hi);
      }
  for (double tau : taus)
    if (double(lo) < tau && tau <= double(hi)) return true;
  return false;
}

/// Whether the cells of block (bx, by, bz) (slot coordinates relative to slots[0]) may be
/// transverse: some threshold lies in the range of the slots their corners read.
template <class T>
bool mayCross(const SparseCellsOf<T>& c, int64_t bx, int64_t by, int64_t bz, const std::vector<double>& taus) {
  const int64_t s0[3] = {bx, by, bz};
  const int64_t s1[3] = {std::min(bx + 1, c.slot_n[0] - 1), std::min(by + 1, c.slot_n[1] - 1),
                         std::min(bz + 1, c.slot_n[2] - 1)};
  return slotsMayCross(c, s0, s1, taus);
}

/// Sets the transverse bits of the cells of block (bx, by, bz) that lie in the box.
template <class T>
void testBlock(const SparseCellsOf<T>& c, int64_t bx, int64_t by, int64_t bz, const std::vector<double>& taus,
               uint64_t* words, int64_t cy, int64_t wpr) {
  int64_t a[3], b[3];
  const int64_t blk[3] = {bx, by, bz};
  for (int d = 0; d < 3; ++d) {  // the block's cells, local to the box (cells end one voxel early)
    const int64_t g0 = (blk[d] + c.slot_lo[d]) * 8;
    a[d] = std::max<int64_t>(g0, c.box_lo[d]) - c.box_lo[d];
    b[d] = std::min<int64_t>(g0 + 7, c.box_lo[d] + c.frame.n[d] - 2) - c.box_lo[d];
  }
  double cv[8];
  for (int64_t k = a[2]; k <= b[2]; ++k)
    for (int64_t j = a[1]; j <= b[1]; ++j) {
      uint64_t* row = words + (k * cy + j) * wpr;
      for (int64_t i = a[0]; i <= b[0]; ++i) {
        c.corners(i, j, k, cv);
        if (dsr_internal::transverse(cv, taus)) row[i >> 6] |= uint64_t(1) << (i & 63);
      }
    }
}

/// Whether the cells of box-aligned block (bi, bj, bk) (TransverseBits' blocks: cells 8 b ...
/// 8 b + 7 of the box) may be transverse: some threshold lies in the range of the slots their
/// corners (voxels 8 b ... 8 b + 8) read.
template <class T>
bool mayCrossBox(const SparseCellsOf<T>& c, int64_t bi, int64_t bj, int64_t bk, const std::vector<double>& taus) {
  const int64_t b[3] = {bi, bj, bk};
  int64_t s0[3], s1[3];
  for (int d = 0; d < 3; ++d) {
    const int64_t v0 = b[d] * 8, v1 = std::min<int64_t>(v0 + 8, c.frame.n[d] - 1);
    s0[d] = ((v0 + c.box_lo[d]) >> 3) - c.slot_lo[d];
    s1[d] = ((v1 + c.box_lo[d]) >> 3) - c.slot_lo[d];
  }
  return slotsMayCross(c, s0, s1, taus);
}

}  // namespace sparse_bits_internal

template <class T>
void TransverseBits::fillLinesFrom(const SparseCellsOf<T>& c, const std::vector<double>& thresholds) {
  using namespace sparse_bits_internal;
  dsr_internal::checkFrame(c.frame);
  allocate(c.frame.n[0] - 1, c.frame.n[1] - 1, c.frame.n[2] - 1);
  checkedVolumeBytes(bx_, by_, bz_, sizeof(uint32_t), "the block index of the transverse-cell bits");
  std::atomic<uint64_t> examined{0};
  fillLines([&](int64_t bi, int64_t bj, int64_t bk, uint64_t w[8]) {
    if (!mayCrossBox(c, bi, bj, bk, thresholds)) return;
    examined.fetch_add(1, std::memory_order_relaxed);
    dsr_internal::blockLine(c, bi, bj, bk, thresholds, w);
  });
  blocks_examined_ = examined.load();
  finish();
}

template <class T>
void TransverseBits::fillFrom(const SparseCellsOf<T>& c, const std::vector<double>& thresholds) {
  using namespace sparse_bits_internal;
  dsr_internal::checkFrame(c.frame);
  checkedVolumeBytes((c.frame.n[0] + 62) / 64, c.frame.n[1] - 1, c.frame.n[2] - 1, sizeof(uint64_t),
                     "the transverse-cell bit volume");
  allocate(c.frame.n[0] - 1, c.frame.n[1] - 1, c.frame.n[2] - 1);
  // Blocks of cells: a slot's block holds the cells whose lowest corner lies in the slot; the
  // last cell of the box lies in the slot of voxel n - 2.
  int64_t nb[3];
  for (int d = 0; d < 3; ++d) nb[d] = ((c.box_lo[d] + c.frame.n[d] - 2) >> 3) - c.slot_lo[d] + 1;
  std::vector<uint64_t> examined(size_t(nb[2]), 0);
  // One z row of blocks per task: its cells are whole z slabs of the fine level, so no two tasks
  // write the same word.
  tbb::parallel_for(tbb::blocked_range<int64_t>(0, nb[2]), [&](const tbb::blocked_range<int64_t>& r) {
    for (int64_t bz = r.begin(); bz < r.end(); ++bz)
      for (int64_t by = 0; by < nb[1]; ++by)
        for (int64_t bx = 0; bx < nb[0]; ++bx) {
          if (!mayCross(c, bx, by, bz, thresholds)) continue;
          ++examined[size_t(bz)];
          testBlock(c, bx, by, bz, thresholds, words_.data(), cy_, wpr_);
        }
  });
  for (uint64_t e : examined) blocks_examined_ += e;
  finish();
}

TransverseBits::TransverseBits(const SparseCells& s, const std::vector<double>& thresholds, Traversal layout)
    : layout_(layout) {
  std::visit(
      [&](const auto& c) {
        if (layout_ == Traversal::blocks) fillLinesFrom(c, thresholds);
        else fillFrom(c, thresholds);
      },
      s.cells);
}

}  // namespace voxlab::dsr
