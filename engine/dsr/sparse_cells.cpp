// The slot table of a sparse volume (see sparse_cells.h): one probe of the tree per 8³ leaf
// position of the active bounding box, in parallel over z slabs of slots.
#include "dsr/sparse_cells.h"

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>

#include <algorithm>
#include <limits>
#include <string>

#include "core/error.h"
#include "core/sparse_volume_vdb.h"

namespace voxlab::dsr {
namespace sparse_cells_internal {

/// Smallest and largest value of a slot's voxels inside the box (all 512 when the leaf lies
/// inside it): the box's range must be that of the densified box, nothing outside it.
template <class T>
std::pair<float, float> rangeInBox(const T* leaf, const int64_t origin[3], const int64_t lo[3], const int64_t hi[3]) {
  float mn = std::numeric_limits<float>::infinity(), mx = -mn;
  int64_t a[3], b[3];
  for (int d = 0; d < 3; ++d) {
    a[d] = std::max<int64_t>(0, lo[d] - origin[d]);
    b[d] = std::min<int64_t>(7, hi[d] - origin[d]);
  }
  for (int64_t x = a[0]; x <= b[0]; ++x)
    for (int64_t y = a[1]; y <= b[1]; ++y)
      for (int64_t z = a[2]; z <= b[2]; ++z) {
        const float v = float(leaf[(x << 6) | (y << 3) | z]);
        mn = std::min(mn, v);
        mx = std::max(mx, v);
      }
  return {mn, mx};
}

/// The frame and slot ranges of the active bounding box: the box densify() gives, its minimum
/// corner index 0 (the same origin arithmetic, so the same rays and the same default camera).
template <class T, class GridT>
SparseCellsOf<T> boxOf(const GridT& g) {
  const openvdb::CoordBBox box = g.evalActiveVoxelBoundingBox();
  if (box.empty()) throw InputError("sparse volume '" + g.getName() + "' has no active voxels");
  SparseCellsOf<T> c;
  const openvdb::Vec3d vs = g.voxelSize(), w = g.indexToWorld(box.min());
  c.frame.spacing = Vec3(vs.x(), vs.y(), vs.z());
  c.frame.origin = Vec3(w.x(), w.y(), w.z());
  for (int d = 0; d < 3; ++d) {
    c.box_lo[d] = box.min()[d];
    c.frame.n[d] = int64_t(box.max()[d]) - c.box_lo[d] + 1;
    c.slot_lo[d] = c.box_lo[d] >> 3;
    c.slot_n[d] = (int64_t(box.max()[d]) >> 3) - c.slot_lo[d] + 1;
  }
  checkedVolumeBytes(c.slot_n[0], c.slot_n[1], c.slot_n[2], sizeof(typename SparseCellsOf<T>::Slot),
                     "slot table of sparse volume '" + g.getName() + "'");
  c.slots.resize(size_t(c.slot_n[0] * c.slot_n[1] * c.slot_n[2]));
  return c;
}

/// What one z row of slots found: the value range inside the box and the leaves.
struct SlotRowStats {
  float lo = std::numeric_limits<float>::infinity(), hi = -std::numeric_limits<float>::infinity();
  uint64_t leaves = 0;
};

/// Fills slot `s` at grid origin `o` from the tree (a leaf's buffer, or the tile or background
/// value covering the 8³ position) and adds its in-box range to `row`.
template <class T, class Accessor>
void probeSlot(Accessor& acc, const SparseCellsOf<T>& c, const int64_t o[3], typename SparseCellsOf<T>::Slot& s,
               SlotRowStats& row) {
  const openvdb::Coord oc{int(o[0]), int(o[1]), int(o[2])};
  float in_lo, in_hi;
  if (const auto* leaf = acc.probeConstLeaf(oc)) {
    s.leaf = leaf->buffer().data();
    const auto mm = std::minmax_element(s.leaf, s.leaf + 512);
    s.lo = float(*mm.first);
    s.hi = float(*mm.second);
    int64_t hi[3];
    for (int d = 0; d < 3; ++d) hi[d] = c.box_lo[d] + c.frame.n[d] - 1;
    std::tie(in_lo, in_hi) = rangeInBox(s.leaf, o, c.box_lo, hi);
    ++row.leaves;
  } else {
    s.lo = s.hi = in_lo = in_hi = float(acc.getValue(oc));
  }
  row.lo = std::min(row.lo, in_lo);
  row.hi = std::max(row.hi, in_hi);
}

/// The slot table: one probe of the tree per 8³ position of the box, z rows in parallel (each
/// task with its own accessor; the tree is only read).
template <class T, class GridT>
SparseCellsOf<T> slotTable(const GridT& g, float& box_lo_value, float& box_hi_value) {
  SparseCellsOf<T> c = boxOf<T>(g);
  std::vector<SlotRowStats> rows(size_t(c.slot_n[2]));
  tbb::parallel_for(tbb::blocked_range<int64_t>(0, c.slot_n[2]), [&](const tbb::blocked_range<int64_t>& r) {
    auto acc = g.getConstAccessor();
    for (int64_t sz = r.begin(); sz < r.end(); ++sz)
      for (int64_t sy = 0; sy < c.slot_n[1]; ++sy)
        for (int64_t sx = 0; sx < c.slot_n[0]; ++sx) {
          const int64_t o[3] = {(sx + c.slot_lo[0]) * 8, (sy + c.slot_lo[1]) * 8, (sz + c.slot_lo[2]) * 8};
          probeSlot(acc, c, o, c.slots[size_t((sz * c.slot_n[1] + sy) * c.slot_n[0] + sx)], rows[size_t(sz)]);
        }
  });
  box_lo_value = std::numeric_limits<float>::infinity();
  box_hi_value = -box_lo_value;
  for (const SlotRowStats& row : rows) {
    box_lo_value = std::min(box_lo_value, row.lo);
    box_hi_value = std::max(box_hi_value, row.hi);
    c.leaf_slots += row.leaves;
  }
  return c;
}

}  // namespace sparse_cells_internal

size_t SparseCells::bytes() const {
  return std::visit([](const auto& c) { return c.slots.size() * sizeof(c.slots[0]); }, cells);
}

SparseCells sparseCells(std::shared_ptr<const SparseVolume> s) {
  using namespace sparse_cells_internal;
  SparseCells out;
  std::visit(
      [&](const auto& g) {
        using GridT = std::decay_t<decltype(*g)>;
        if constexpr (std::is_same_v<GridT, openvdb::FloatGrid>) out.cells = slotTable<float>(*g, out.lo, out.hi);
        else out.cells = slotTable<uint8_t>(*g, out.lo, out.hi);
      },
      s->impl().grid);
  out.grid = std::move(s);
  return out;
}

}  // namespace voxlab::dsr
