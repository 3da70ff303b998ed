// The tree side of sparseExtract(): which bricks may hold a crossing (planBricks), their samples
// (fetchBox) and the range of the dense run's samples (sparseSampleRange). A crossing cell has
// corners on both sides of tau; a leaf-sized slot of the tree that is not a leaf holds one
// constant (a tile value or the background), so a crossing cell either touches a leaf or has
// corners in two face-adjacent constant slots on different sides of tau (walk from one corner to
// the other one axis at a time), or, with the shell, a corner outside the active box.
#include <openvdb/tools/Dense.h>

#include <algorithm>
#include <limits>
#include <vector>

#include "core/error.h"
#include "core/sparse_volume_vdb.h"
#include "isosurface/sparse_extract.h"
#include "isosurface/sparse_internal.h"

namespace voxlab::isosurface {
namespace sparse_internal {
namespace {

constexpr int64_t kSlot = 8;  // the leaf node's edge (Tree4<T, 5, 4, 3>)

template <class F>
decltype(auto) visitGrid(const SparseVolume& s, F&& f) {
  return std::visit([&](const auto& g) -> decltype(auto) { return f(*g); }, s.impl().grid);
}

/// Bricks whose cells touch a voxel in [v0, v1] along one axis (cell c touches voxels c, c + 1).
std::pair<int64_t, int64_t> bricksTouching(int64_t v0, int64_t v1, int64_t size) {
  return {floorDiv(v0 - 1, size), floorDiv(v1, size)};
}

/// The candidate bricks as keys (z, y, x order when sorted), within the bricks of D's cells.
class BrickSet {
 public:
  BrickSet(const BrickPlan& p) : size_(p.size) {
    for (int a = 0; a < 3; ++a) {
      lo_[a] = floorDiv(p.lo[a] - p.pad, size_);
      hi_[a] = floorDiv(p.hi[a] + p.pad - 1, size_);
    }
  }
  /// Adds the bricks [b0, b1] (inclusive, per axis), clipped to D's.
  void add(const Index3& b0, const Index3& b1) {
    Index3 c0, c1;
    for (int a = 0; a < 3; ++a) {
      c0[a] = std::max(b0[a], lo_[a]);
      c1[a] = std::min(b1[a], hi_[a]);
      if (c0[a] > c1[a]) return;
    }
    for (int64_t z = c0[2]; z <= c1[2]; ++z)
      for (int64_t y = c0[1]; y <= c1[1]; ++y)
        for (int64_t x = c0[0]; x <= c1[0]; ++x) keys_.push_back(key({x, y, z}));
  }
  /// Adds the bricks whose cells touch a voxel of the box [v0, v1].
  void addTouching(const Index3& v0, const Index3& v1) {
    Index3 b0, b1;
    for (int a = 0; a < 3; ++a) std::tie(b0[a], b1[a]) = bricksTouching(v0[a], v1[a], size_);
    add(b0, b1);
  }
  const Index3& lo() const { return lo_; }
  const Index3& hi() const { return hi_; }
  /// The distinct bricks, z, y, x order.
  std::vector<Index3> sorted() {
    std::sort(keys_.begin(), keys_.end());
    keys_.erase(std::unique(keys_.begin(), keys_.end()), keys_.end());
    std::vector<Index3> out(keys_.size());
    for (size_t i = 0; i < keys_.size(); ++i) {
      const uint64_t k = keys_[i];
      out[i] = {lo_[0] + int64_t(k & kMask), lo_[1] + int64_t((k >> 21) & kMask), lo_[2] + int64_t(k >> 42)};
    }
    return out;
  }

 private:
  static constexpr uint64_t kMask = (uint64_t(1) << 21) - 1;
  uint64_t key(const Index3& b) const {
    return uint64_t(b[0] - lo_[0]) | uint64_t(b[1] - lo_[1]) << 21 | uint64_t(b[2] - lo_[2]) << 42;
  }
  int64_t size_;
  Index3 lo_, hi_;
  std::vector<uint64_t> keys_;
};

uint64_t slotKey(const openvdb::Coord& c) {
  const auto u = [](int v) { return uint64_t(uint32_t(v >> 3)) & ((uint64_t(1) << 21) - 1); };
  return u(c.x()) | u(c.y()) << 21 | u(c.z()) << 42;
}

/// The tree read through one accessor: whether a slot is a leaf, its value range.
template <class GridT>
class Slots {
 public:
  using ValueT = typename GridT::ValueType;
  Slots(const GridT& g, double tau) : acc_(g.getConstAccessor()), tau_(tau), leaves_(g.tree().leafCount()) {
    for (auto leaf = g.tree().cbeginLeaf(); leaf; ++leaf) {
      const ValueT* d = leaf->buffer().data();  // every voxel, active or not
      ValueT lo = d[0], hi = d[0];
      for (openvdb::Index n = 1; n < GridT::TreeType::LeafNodeType::SIZE; ++n) {
        lo = std::min(lo, d[n]);
        hi = std::max(hi, d[n]);
      }
      leaves_.findOrInsert(slotKey(leaf->origin()), uint32_t(ranges_.size()));
      ranges_.push_back({lo, hi});
    }
  }
  bool isLeaf(const openvdb::Coord& c) { return acc_.probeConstLeaf(c) != nullptr; }
  bool inside(ValueT v) const { return double(v) >= tau_; }
  ValueT value(const openvdb::Coord& c) { return acc_.getValue(c); }
  /// Every value the slot holding c can take (the whole leaf, or its one constant).
  std::pair<ValueT, ValueT> range(const openvdb::Coord& c) {
    if (!isLeaf(c)) {
      const ValueT v = acc_.getValue(c);
      return {v, v};
    }
    return ranges_[leaves_.find(slotKey(c), 0)];
  }
  /// The slot neighbouring c's across a face is constant and on the other side of tau from v.
  bool crossesTo(const openvdb::Coord& c, ValueT v) { return !isLeaf(c) && inside(acc_.getValue(c)) != inside(v); }

 private:
  typename GridT::ConstAccessor acc_;
  double tau_;
  KeyMap leaves_;
  std::vector<std::pair<ValueT, ValueT>> ranges_;
};

/// The bricks holding cells between the tile [t0, t1] of value v and a face-adjacent constant
/// slot on the other side of tau (the walk is clipped to D and its one-voxel margin).
template <class GridT>
void addTileFaces(Slots<GridT>& slots, const BrickPlan& p, const Index3& t0, const Index3& t1,
                  typename GridT::ValueType v, BrickSet& set) {
  Index3 w0, w1;  // the tile's part next to D, slot-aligned
  for (int a = 0; a < 3; ++a) {
    w0[a] = std::max(t0[a], floorDiv(p.lo[a] - 1, kSlot) * kSlot);
    w1[a] = std::min(t1[a], floorDiv(p.hi[a] + 1, kSlot) * kSlot + kSlot - 1);
    if (w0[a] > w1[a]) return;
  }
  for (int ax = 0; ax < 3; ++ax) {
    const int u = (ax + 1) % 3, w = (ax + 2) % 3;
    for (const int64_t across : {t0[ax] - 1, t1[ax] + 1}) {
      if (across < p.lo[ax] - 1 || across > p.hi[ax] + 1) continue;
      const int64_t cell = across < t0[ax] ? across : t1[ax];  // the cell between the two slots
      for (int64_t a = w0[u]; a <= w1[u]; a += kSlot)
        for (int64_t b = w0[w]; b <= w1[w]; b += kSlot) {
          Index3 n;
          n[ax] = across;
          n[u] = a;
          n[w] = b;
          if (!slots.crossesTo(openvdb::Coord(int(n[0]), int(n[1]), int(n[2])), v)) continue;
          Index3 v0, v1;
          v0[ax] = cell;
          v1[ax] = cell + 1;
          v0[u] = a;
          v1[u] = a + kSlot - 1;
          v0[w] = b;
          v1[w] = b + kSlot - 1;
          // cells touching both slots: along ax exactly `cell` (voxels cell, cell + 1)
          Index3 b0, b1;
          for (int q = 0; q < 3; ++q) std::tie(b0[q], b1[q]) = bricksTouching(v0[q], v1[q], p.size);
          b0[ax] = b1[ax] = floorDiv(cell, p.size);
          set.add(b0, b1);
        }
    }
  }
}

/// With the shell, the bricks on D's faces (their cells have corners on the virtual shell).
void addShellFaces(BrickSet& set) {
  for (int ax = 0; ax < 3; ++ax)
    for (const int64_t layer : {set.lo()[ax], set.hi()[ax]}) {
      Index3 b0 = set.lo(), b1 = set.hi();
      b0[ax] = b1[ax] = layer;
      set.add(b0, b1);
    }
}

/// Whether brick b's corner samples may lie on both sides of tau.
template <class GridT>
bool mayCross(Slots<GridT>& slots, const BrickPlan& p, const Index3& b) {
  using ValueT = typename GridT::ValueType;
  Index3 c0, c1;  // corner voxels within D
  bool shell = false;
  for (int a = 0; a < 3; ++a) {
    const int64_t first = std::max(b[a] * p.size, p.lo[a] - p.pad),
                  last = std::min(b[a] * p.size + p.size, p.hi[a] + p.pad);
    if (first >= last) return false;  // no cell of D
    shell |= p.pad && (first < p.lo[a] || last > p.hi[a]);
    c0[a] = std::max(first, p.lo[a]);
    c1[a] = std::min(last, p.hi[a]);
  }
  ValueT lo = std::numeric_limits<ValueT>::max(), hi = std::numeric_limits<ValueT>::lowest();
  for (int64_t z = floorDiv(c0[2], kSlot); z <= floorDiv(c1[2], kSlot); ++z)
    for (int64_t y = floorDiv(c0[1], kSlot); y <= floorDiv(c1[1], kSlot); ++y)
      for (int64_t x = floorDiv(c0[0], kSlot); x <= floorDiv(c1[0], kSlot); ++x) {
        const auto r = slots.range(openvdb::Coord(int(x * kSlot), int(y * kSlot), int(z * kSlot)));
        lo = std::min(lo, r.first);
        hi = std::max(hi, r.second);
      }
  return slots.inside(hi) && (!slots.inside(lo) || shell);
}

template <class GridT>
void planGrid(const GridT& g, double tau, BrickPlan& p) {
  Slots<GridT> slots(g, tau);
  BrickSet set(p);
  for (auto leaf = g.tree().cbeginLeaf(); leaf; ++leaf) {
    const openvdb::Coord o = leaf->origin();
    set.addTouching({o.x(), o.y(), o.z()}, {o.x() + kSlot - 1, o.y() + kSlot - 1, o.z() + kSlot - 1});
  }
  typename GridT::ValueAllCIter tile = g.cbeginValueAll();
  tile.setMaxDepth(GridT::ValueAllCIter::LEAF_DEPTH - 1);  // tiles only, never leaf voxels
  for (; tile; ++tile) {
    const openvdb::CoordBBox bb = tile.getBoundingBox();
    addTileFaces(slots, p, {bb.min().x(), bb.min().y(), bb.min().z()}, {bb.max().x(), bb.max().y(), bb.max().z()},
                 tile.getValue(), set);
  }
  if (p.pad) addShellFaces(set);
  const std::vector<Index3> all = set.sorted();
  p.candidates = all.size();
  for (const Index3& b : all)
    if (mayCross(slots, p, b)) p.bricks.push_back(b);
  p.skipped = p.candidates - p.bricks.size();
}

template <class T, class GridT>
void fetchFrom(const GridT& g, const Index3& lo, const Index3& hi, Volume<T>& v) {
  if constexpr (std::is_same_v<typename GridT::ValueType, T>) {
    const openvdb::CoordBBox box{openvdb::Coord(int(lo[0]), int(lo[1]), int(lo[2])),
                                 openvdb::Coord(int(hi[0]), int(hi[1]), int(hi[2]))};
    if (v.nx() != box.dim().x() || v.ny() != box.dim().y() || v.nz() != box.dim().z())
      v = Volume<T>(box.dim().x(), box.dim().y(), box.dim().z(), v.spacing(), v.origin());
    openvdb::tools::Dense<T, openvdb::tools::LayoutXYZ> dense(box, v.data());
    openvdb::tools::copyToDense(g, dense, /*serial=*/true);  // bricks are the parallel unit
  } else {
    throw std::logic_error("fetchBox: voxel type differs from the grid's");
  }
}

}  // namespace

BrickPlan planBricks(const SparseVolume& s, double tau, bool shell, int64_t brick_cells) {
  BrickPlan p;
  p.size = std::max<int64_t>(1, (brick_cells + kSlot - 1) / kSlot) * kSlot;
  p.pad = shell ? 1 : 0;
  visitGrid(s, [&](const auto& g) {
    const openvdb::CoordBBox box = g.evalActiveVoxelBoundingBox();
    if (box.empty()) return;
    p.lo = {box.min().x(), box.min().y(), box.min().z()};
    p.hi = {box.max().x(), box.max().y(), box.max().z()};
    const openvdb::Vec3d vs = g.voxelSize(), w = g.indexToWorld(box.min());
    p.spacing = Vec3(vs.x(), vs.y(), vs.z());
    p.origin = Vec3(w.x(), w.y(), w.z());
    for (int a = 0; a < 3; ++a)
      if ((p.hi[a] - p.lo[a] + 2 * p.pad) / p.size + 2 >= (int64_t(1) << 21))
        throw InputError("sparse isosurface: the active box is too large for the brick keys");
    planGrid(g, tau, p);
  });
  return p;
}

void fetchBox(const SparseVolume& s, const Index3& lo, const Index3& hi, Volume<float>& v) {
  visitGrid(s, [&](const auto& g) { fetchFrom(g, lo, hi, v); });
}
void fetchBox(const SparseVolume& s, const Index3& lo, const Index3& hi, Volume<uint8_t>& v) {
  visitGrid(s, [&](const auto& g) { fetchFrom(g, lo, hi, v); });
}

}  // namespace sparse_internal

std::pair<double, double> sparseSampleRange(const SparseVolume& s) {
  return sparse_internal::visitGrid(s, [](const auto& g) {
    const openvdb::CoordBBox box = g.evalActiveVoxelBoundingBox();
    if (box.empty()) return std::pair<double, double>(0, 0);
    double lo = std::numeric_limits<double>::infinity(), hi = -lo;
    uint64_t covered = 0;  // voxels of the box held by leaves and tiles; the rest read the background
    for (auto leaf = g.tree().cbeginLeaf(); leaf; ++leaf) {
      openvdb::CoordBBox part = leaf->getNodeBoundingBox();
      part.intersect(box);
      if (part.empty()) continue;
      covered += part.volume();
      if (part == leaf->getNodeBoundingBox()) {  // the whole leaf: its buffer in one sweep
        const auto* d = leaf->buffer().data();
        const auto mm = std::minmax_element(d, d + leaf->SIZE);
        lo = std::min(lo, double(*mm.first));
        hi = std::max(hi, double(*mm.second));
        continue;
      }
      for (auto it = part.begin(); it; ++it) {
        const double v = double(leaf->getValue(*it));
        lo = std::min(lo, v);
        hi = std::max(hi, v);
      }
    }
    auto tile = g.cbeginValueAll();
    tile.setMaxDepth(std::decay_t<decltype(g)>::ValueAllCIter::LEAF_DEPTH - 1);
    for (; tile; ++tile) {
      openvdb::CoordBBox part = tile.getBoundingBox();
      part.intersect(box);
      if (part.empty()) continue;
      covered += part.volume();
      lo = std::min(lo, double(tile.getValue()));
      hi = std::max(hi, double(tile.getValue()));
    }
    if (covered < box.volume()) {
      lo = std::min(lo, double(g.background()));
      hi = std::max(hi, double(g.background()));
    }
    return std::pair<double, double>(lo, hi);
  });
}

}  // namespace voxlab::isosurface
