// The grid of cells the isosurface traversals share (thesis §2.4, §2.6: "only the way the list of
// candidate cubes is produced differs"), and the bit volume of candidate cells they hand to the
// common tiler (the "3D array of bits" of §2.4.3 and §2.5.1).
#pragma once

#include <algorithm>
#include <cstdint>
#include <vector>

#include "core/volume.h"

namespace voxlab::isosurface {

/// @brief Grid points gx × gy × gz of a volume, padded by `pad` (0, or 1 with the virtual
/// shell) on every side: grid point g is voxel g - pad. Cell (i, j, k) has corner 0 at grid
/// point (i, j, k); there are (gx-1)(gy-1)(gz-1) cells.
struct CellGrid {
  int64_t pad = 0, gx = 0, gy = 0, gz = 0;
  int64_t cx() const { return std::max<int64_t>(gx - 1, 0); }
  int64_t cy() const { return std::max<int64_t>(gy - 1, 0); }
  int64_t cz() const { return std::max<int64_t>(gz - 1, 0); }
  uint64_t numCells() const { return uint64_t(cx()) * uint64_t(cy()) * uint64_t(cz()); }
  bool empty() const { return numCells() == 0; }
  template <class T>
  static CellGrid of(const Volume<T>& v, bool shell) {
    const int64_t p = shell ? 1 : 0;
    if (v.empty()) return {p, 0, 0, 0};
    return {p, v.nx() + 2 * p, v.ny() + 2 * p, v.nz() + 2 * p};
  }
};

/// @brief One bit per cell of a CellGrid, rows of x padded to whole 64-bit words, so that a
/// traversal in z, y, x order skips 64 empty cells with one comparison (§2.5.1).
class CellMask {
 public:
  CellMask() = default;
  explicit CellMask(const CellGrid& g)
      : cx_(g.cx()), cy_(g.cy()), cz_(g.cz()), wpr_((g.cx() + 63) / 64), bits_(size_t(wpr_ * g.cy() * g.cz()), 0) {}

  int64_t cx() const { return cx_; }
  int64_t cy() const { return cy_; }
  int64_t cz() const { return cz_; }
  int64_t wordsPerRow() const { return wpr_; }

  void set(int64_t i, int64_t j, int64_t k) { bits_[word(i, j, k)] |= uint64_t(1) << (i & 63); }
  /// set(i, j, k) with the row given as j + cy k.
  void setInRow(int64_t row, int64_t i) { bits_[size_t(row * wpr_ + (i >> 6))] |= uint64_t(1) << (i & 63); }
  bool test(int64_t i, int64_t j, int64_t k) const { return (bits_[word(i, j, k)] >> (i & 63)) & 1; }
  /// Sets cells [i0, i1) of row (j, k), a word at a time.
  void setRun(int64_t i0, int64_t i1, int64_t j, int64_t k) {
    uint64_t* w = row(j, k);
    while (i0 < i1) {
      const int64_t end = std::min(i1, (i0 | 63) + 1);  // the end of i0's word or of the run
      const int n = int(end - i0);
      w[i0 >> 6] |= (n == 64 ? ~uint64_t(0) : ((uint64_t(1) << n) - 1)) << (i0 & 63);
      i0 = end;
    }
  }
  const uint64_t* row(int64_t j, int64_t k) const { return bits_.data() + size_t((k * cy_ + j) * wpr_); }
  uint64_t* row(int64_t j, int64_t k) { return bits_.data() + size_t((k * cy_ + j) * wpr_); }
  /// True iff no bit of slab k is set.
  bool slabEmpty(int64_t k) const {
    const auto* b = row(0, k);
    return std::all_of(b, b + cy_ * wpr_, [](uint64_t w) { return w == 0; });
  }
  uint64_t count() const {
    uint64_t n = 0;
    for (uint64_t w : bits_) n += uint64_t(__builtin_popcountll(w));
    return n;
  }
  size_t bytes() const { return bits_.size() * sizeof(uint64_t); }
  void clear() { std::fill(bits_.begin(), bits_.end(), 0); }

 private:
  size_t word(int64_t i, int64_t j, int64_t k) const { return size_t((k * cy_ + j) * wpr_ + (i >> 6)); }
  int64_t cx_ = 0, cy_ = 0, cz_ = 0, wpr_ = 0;
  std::vector<uint64_t> bits_;
};

}  // namespace voxlab::isosurface
