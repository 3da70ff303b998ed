// The cells of a sparse volume as direct surface rendering reads them (§4.4 on a SparseVolume):
// a table with one slot per 8³ leaf position of the OpenVDB tree over the active bounding box,
// holding the leaf's voxel buffer or, for a tile or the background, its single value, and the
// slot's value range. Voxel lookups are one table read and one buffer read, without the tree
// walk of an accessor; the slot ranges let the transverse-cell bit volume skip every block of
// cells that cannot hold a crossing. The frame is the box densify() gives (its minimum corner is
// index 0), so the same samples render to the same image as the dense volume.
//
// OpenVDB-free on purpose (included by direct.h): the table is built from the tree in
// sparse_cells.cpp, the only file of dsr/ that includes OpenVDB.
#pragma once

#include <cstdint>
#include <memory>
#include <variant>
#include <vector>

#include "core/sparse_volume.h"
#include "core/vec.h"

namespace voxlab::dsr {

/// @brief Index frame of a box of voxels: voxel (i, j, k) at origin + (i, j, k) · spacing, as
/// Volume<T> (the same arithmetic, so dense and sparse rays are bit-identical).
struct CellFrame {
  int64_t n[3] = {0, 0, 0};
  Vec3 spacing{1, 1, 1};
  Vec3 origin{0, 0, 0};
  Vec3 worldMin() const { return origin; }
  Vec3 worldMax() const { return origin + cmul(Vec3(double(n[0] - 1), double(n[1] - 1), double(n[2] - 1)), spacing); }
  Vec3 worldToIndex(const Vec3& p) const { return cdiv(p - origin, spacing); }
};

/// The index frame of a dense volume.
inline CellFrame frameOf(const Volume<float>& vol) {
  CellFrame f;
  f.n[0] = vol.nx();
  f.n[1] = vol.ny();
  f.n[2] = vol.nz();
  f.spacing = vol.spacing();
  f.origin = vol.origin();
  return f;
}

/// @brief The slot table of one grid of T voxels (float or uint8), read as float like toFloat.
template <class T>
class SparseCellsOf {
 public:
  /// One 8³ leaf position: a leaf's buffer (x slowest, OpenVDB's order), or null and the value
  /// of the tile or background that covers it (then lo = hi = that value).
  struct Slot {
    const T* leaf = nullptr;
    float lo = 0, hi = 0;  ///< range of the slot's 512 values
  };

  CellFrame frame;
  int64_t box_lo[3] = {0, 0, 0};   ///< grid coordinate of index (0, 0, 0)
  int64_t slot_lo[3] = {0, 0, 0};  ///< slot coordinate (grid >> 3) of slots[0]
  int64_t slot_n[3] = {0, 0, 0};   ///< slots per axis
  std::vector<Slot> slots;         ///< x fastest
  uint64_t leaf_slots = 0;         ///< slots holding a leaf

  const Slot& slotOfGrid(int64_t gx, int64_t gy, int64_t gz) const {
    return slots[size_t((((gz >> 3) - slot_lo[2]) * slot_n[1] + ((gy >> 3) - slot_lo[1])) * slot_n[0] +
                        ((gx >> 3) - slot_lo[0]))];
  }
  /// The value of voxel (i, j, k) of the box (index space), as float.
  float at(int64_t i, int64_t j, int64_t k) const {
    const int64_t gx = i + box_lo[0], gy = j + box_lo[1], gz = k + box_lo[2];
    const Slot& s = slotOfGrid(gx, gy, gz);
    return s.leaf ? float(s.leaf[((gx & 7) << 6) | ((gy & 7) << 3) | (gz & 7)]) : s.lo;
  }
  /// The eight corner values of cell (i, j, k) (bit 0 = x, 1 = y, 2 = z), as Volume<float> gives them.
  void corners(int64_t i, int64_t j, int64_t k, double cv[8]) const {
    const int64_t gx = i + box_lo[0], gy = j + box_lo[1], gz = k + box_lo[2];
    if ((gx & 7) != 7 && (gy & 7) != 7 && (gz & 7) != 7) {  // all eight in one slot
      const Slot& s = slotOfGrid(gx, gy, gz);
      if (!s.leaf) {
        for (int q = 0; q < 8; ++q) cv[q] = double(s.lo);
        return;
      }
      const T* p = s.leaf + (((gx & 7) << 6) | ((gy & 7) << 3) | (gz & 7));
      for (int q = 0; q < 8; ++q) cv[q] = double(float(p[((q & 1) << 6) | ((q & 2) << 2) | ((q & 4) >> 2)]));
      return;
    }
    for (int q = 0; q < 8; ++q) cv[q] = double(at(i + (q & 1), j + ((q >> 1) & 1), k + ((q >> 2) & 1)));
  }
  /// The central-difference gradients of the eight corners of cell (i, j, k) (bit 0 = x, 1 = y,
  /// 2 = z), one-sided on the box's border: the arithmetic of Volume::gradient on the densified
  /// box, from one gather of the 4³ voxels their stencils read (a normal costs 64 reads of a few
  /// nearby slots instead of 48 independent table lookups).
  void cornerGradients(int64_t i, int64_t j, int64_t k, Vec3 g[8]) const {
    float v[4][4][4];  // [z][y][x]: voxels (i, j, k) - 1 ... + 2; outside the box unread
    gather(i - 1, j - 1, k - 1, v);
    const int64_t base[3] = {i, j, k};
    for (int q = 0; q < 8; ++q) {
      const int64_t c[3] = {i + (q & 1), j + ((q >> 1) & 1), k + ((q >> 2) & 1)};
      double d[3];
      for (int axis = 0; axis < 3; ++axis) {
        int64_t lo[3] = {c[0], c[1], c[2]}, hi[3] = {c[0], c[1], c[2]};
        if (c[axis] > 0) lo[axis] = c[axis] - 1;
        if (c[axis] < frame.n[axis] - 1) hi[axis] = c[axis] + 1;
        const double h = double(hi[axis] - lo[axis]);
        auto val = [&](const int64_t p[3]) {
          return double(v[p[2] - base[2] + 1][p[1] - base[1] + 1][p[0] - base[0] + 1]);
        };
        d[axis] = h == 0 ? 0.0 : (val(hi) - val(lo)) / (h * frame.spacing[axis]);
      }
      g[q] = {d[0], d[1], d[2]};
    }
  }

 private:
  /// v[z][y][x] = voxel (x0 + x, y0 + y, z0 + z) for the 4³ positions inside the box.
  void gather(int64_t x0, int64_t y0, int64_t z0, float v[4][4][4]) const {
    const int64_t o[3] = {x0, y0, z0};
    int64_t part[3][4], off[3][4];
    bool in[3][4];
    for (int a = 0; a < 3; ++a)
      for (int d = 0; d < 4; ++d) {
        const int64_t p = o[a] + d, gp = p + box_lo[a];
        in[a][d] = p >= 0 && p < frame.n[a];
        part[a][d] = (gp >> 3) - slot_lo[a];
        off[a][d] = (gp & 7) << (6 - 3 * a);
      }
    for (int z = 0; z < 4; ++z) {
      if (!in[2][z]) continue;
      for (int y = 0; y < 4; ++y) {
        if (!in[1][y]) continue;
        const int64_t row = (part[2][z] * slot_n[1] + part[1][y]) * slot_n[0];
        for (int x = 0; x < 4; ++x) {
          if (!in[0][x]) continue;
          const Slot& s = slots[size_t(row + part[0][x])];
          v[z][y][x] = s.leaf ? float(s.leaf[off[0][x] | off[1][y] | off[2][z]]) : s.lo;
        }
      }
    }
  }
};

/// @brief The cells of a SparseVolume: its slot table (float or uint8 voxels), the value range
/// of the box (as Volume::range of the densified box) and the grid, kept alive.
struct SparseCells {
  std::variant<SparseCellsOf<float>, SparseCellsOf<uint8_t>> cells;
  std::shared_ptr<const SparseVolume> grid;
  float lo = 0, hi = 0;  ///< value range over the box
  const CellFrame& frame() const {
    return std::visit([](const auto& c) -> const CellFrame& { return c.frame; }, cells);
  }
  /// Bytes of the slot table (the grid itself not counted).
  size_t bytes() const;
};

/// @brief The slot table of `s` over its active bounding box (the box densify() gives).
/// @throws InputError for an empty grid, a box with fewer than 2 voxels along an axis, or a
///         slot table over maxVolumeBytes().
SparseCells sparseCells(std::shared_ptr<const SparseVolume> s);

}  // namespace voxlab::dsr
