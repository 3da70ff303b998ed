// What sparse_extract.cpp (the tiling and the join) and sparse_bricks.cpp (the tree) share.
// OpenVDB-free. Internal header: include it only from engine/isosurface/sparse_*.cpp.
#pragma once

#include <cstdint>
#include <vector>

#include "core/sparse_volume.h"
#include "core/volume.h"

namespace voxlab::isosurface::sparse_internal {

/// Floor division (index coordinates of a tree may be negative).
inline int64_t floorDiv(int64_t a, int64_t b) { return a >= 0 ? a / b : -((-a + b - 1) / b); }

/// @brief The bricks of a sparse volume that may hold a crossing. Index coordinates are the
/// tree's; the dense volume D of the dense run is the active box [lo, hi]. Cell c (voxels c and
/// c + 1 per axis) exists for c in [lo - pad, hi + pad); brick b holds cells [b * size, b * size +
/// size) of them.
struct BrickPlan {
  Index3 lo{0, 0, 0}, hi{-1, -1, -1};
  int64_t size = 16, pad = 0;
  Vec3 origin, spacing;        ///< D's origin and spacing, exactly as densify() sets them
  std::vector<Index3> bricks;  ///< the bricks to tile, in z, y, x order
  uint64_t candidates = 0, skipped = 0;
  bool empty() const { return lo[0] > hi[0]; }
};

/// @brief The plan of `s` at threshold tau. Candidates: the bricks whose corner samples touch a
/// leaf; the bricks holding cells between two face-adjacent constant slots (tiles, background) on
/// different sides of tau; with the shell, the bricks on D's faces. A candidate is skipped when
/// every value its corner samples can take (whole leaves, tile values) is on one side of tau and
/// no corner is on the shell.
BrickPlan planBricks(const SparseVolume& s, double tau, bool shell, int64_t brick_cells);

/// The samples of voxels [lo, hi] (inclusive, tree index coordinates) into `v` (resized), the
/// values densify() gives them.
void fetchBox(const SparseVolume& s, const Index3& lo, const Index3& hi, Volume<float>& v);
void fetchBox(const SparseVolume& s, const Index3& lo, const Index3& hi, Volume<uint8_t>& v);

/// @brief A map from 64-bit keys to 32-bit values, open addressing with linear probing: the
/// brick faces' edge keys and the leaves' slots, where std::unordered_map's nodes would cost more
/// than the tiling.
class KeyMap {
 public:
  explicit KeyMap(size_t expected) {
    size_t cap = 16;
    shift_ = 60;
    while (cap < 2 * expected) {
      cap <<= 1;
      --shift_;
    }
    keys_.assign(cap, kEmpty);
    values_.resize(cap);
  }
  /// The value of `key`, or inserts `value` and returns it.
  uint32_t findOrInsert(uint64_t key, uint32_t value) {
    for (size_t i = slot(key);; i = (i + 1) & (keys_.size() - 1)) {
      if (keys_[i] == key) return values_[i];
      if (keys_[i] == kEmpty) {
        keys_[i] = key;
        values_[i] = value;
        return value;
      }
    }
  }
  /// The value of `key`, or `none`.
  uint32_t find(uint64_t key, uint32_t none) const {
    for (size_t i = slot(key);; i = (i + 1) & (keys_.size() - 1)) {
      if (keys_[i] == key) return values_[i];
      if (keys_[i] == kEmpty) return none;
    }
  }
  size_t bytes() const { return keys_.size() * (sizeof(uint64_t) + sizeof(uint32_t)); }

 private:
  static constexpr uint64_t kEmpty = ~uint64_t(0);
  size_t slot(uint64_t key) const { return size_t((key * 0x9E3779B97F4A7C15ull) >> shift_); }  // Fibonacci hashing
  int shift_ = 60;
  std::vector<uint64_t> keys_;
  std::vector<uint32_t> values_;
};

}  // namespace voxlab::isosurface::sparse_internal
