#include "isosurface/octree.h"

#include <tbb/parallel_for.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>

#include "core/error.h"
#include "isosurface/tiler_impl.h"

namespace voxlab::isosurface {

namespace {

int highestBit(int64_t x) { return x > 0 ? 63 - __builtin_clzll(uint64_t(x)) : -1; }

struct Block {
  int32_t b[3];  ///< origin cell
  int32_t r[3];  ///< range: cells b .. b + r inclusive
};

/// Child x (bit i = branches upward in direction i) of a node branching with code p on bit k:
/// eq. 2.6 (range) and eq. 2.7 (origin).
Block childOf(const Block& n, int k, unsigned x, unsigned p) {
  Block c;
  for (int i = 0; i < 3; ++i) {
    const bool up = (x >> i) & 1, branches = (p >> i) & 1;
    c.b[i] = n.b[i] + (up ? (1 << k) : 0);
    c.r[i] = up ? n.r[i] - (1 << k) : (branches ? (1 << k) - 1 : n.r[i]);
  }
  return c;
}

}  // namespace

template <class T>
struct OctreeImpl {
  static void build(BonoOctree& t, const Volume<T>& vol, bool shell) {
    t.grid_ = CellGrid::of(vol, shell);
    t.type_ = Volume<T>::type();
    const CellGrid& g = t.grid_;
    if (g.empty()) return;
    const int64_t R[3] = {g.cx() - 1, g.cy() - 1, g.cz() - 1};
    int k = std::max({highestBit(R[0]), highestBit(R[1]), highestBit(R[2]), 0});
    t.top_k_ = k;
    // Breadth-first: level 0 is the root; each level branches on bit k, k-1, ..., 1; the last
    // level holds the leaves (ranges 0 or 1: 1 to 8 cells).
    std::vector<Block> level{Block{{0, 0, 0}, {int32_t(R[0]), int32_t(R[1]), int32_t(R[2])}}};
    std::vector<Block> leaves;
    t.place_.clear();
    t.code_.clear();
    t.first_child_.clear();
    uint64_t level_first = 0, next_first = 1;
    for (;; --k) {
      t.place_.push_back(level_first);
      if (k <= 0) {
        leaves = std::move(level);
        break;
      }
      std::vector<Block> next;
      next.reserve(level.size() * 4);
      for (const Block& n : level) {
        unsigned p = 0;
        for (int i = 0; i < 3; ++i) p |= unsigned((n.r[i] >> k) & 1) << i;
        t.code_.push_back(uint8_t(p));
        t.first_child_.push_back(uint32_t(next_first + next.size()));
        for (unsigned x = 0; x < 8; ++x)
          if ((x & ~p) == 0) next.push_back(childOf(n, k, x, p));
      }
      level_first = next_first;
      next_first += next.size();
      level = std::move(next);
    }
    t.num_internal_ = t.code_.size();
    t.num_nodes_ = t.num_internal_ + leaves.size();
    if (t.num_nodes_ >= uint64_t(std::numeric_limits<uint32_t>::max()))
      throw InputError("octree: too many nodes for 32-bit child indices");
    t.code_.resize(t.num_nodes_, 0);
    t.minmax_.assign(t.num_nodes_ * 2 * sizeof(T), 0);
    T* mm = reinterpret_cast<T*>(t.minmax_.data());
    const int64_t pad = g.pad;
    // Leaves: min / max over their 8 to 27 real samples; shell samples set the flag.
    const uint64_t leaf0 = t.num_internal_;
    tbb::parallel_for(tbb::blocked_range<size_t>(0, leaves.size(), 4096), [&](const tbb::blocked_range<size_t>& rg) {
      for (size_t l = rg.begin(); l != rg.end(); ++l) {
        const Block& bl = leaves[l];
        T lo = std::numeric_limits<T>::max(), hi = std::numeric_limits<T>::lowest();
        bool touches_shell = false;
        for (int64_t gk = bl.b[2]; gk <= bl.b[2] + bl.r[2] + 1; ++gk)
          for (int64_t gj = bl.b[1]; gj <= bl.b[1] + bl.r[1] + 1; ++gj)
            for (int64_t gi = bl.b[0]; gi <= bl.b[0] + bl.r[0] + 1; ++gi) {
              const int64_t i = gi - pad, j = gj - pad, kk = gk - pad;
              if (i < 0 || j < 0 || kk < 0 || i >= vol.nx() || j >= vol.ny() || kk >= vol.nz()) {
                touches_shell = true;
                continue;
              }
              const T v = vol.at(i, j, kk);
              lo = std::min(lo, v);
              hi = std::max(hi, v);
            }
        const size_t id = size_t(leaf0 + l);
        t.code_[id] = touches_shell ? 8 : 0;
        mm[2 * id] = lo;
        mm[2 * id + 1] = hi;
      }
    });
    // Internal nodes bottom-up (children have larger ids than their parent).
    for (int64_t id = int64_t(t.num_internal_) - 1; id >= 0; --id) {
      const unsigned p = t.code_[size_t(id)] & 7u;
      const int nchild = 1 << __builtin_popcount(p);
      T lo = std::numeric_limits<T>::max(), hi = std::numeric_limits<T>::lowest();
      bool sh = false;
      for (int c = 0; c < nchild; ++c) {
        const size_t cid = size_t(t.first_child_[size_t(id)]) + size_t(c);
        lo = std::min(lo, mm[2 * cid]);
        hi = std::max(hi, mm[2 * cid + 1]);
        sh |= (t.code_[cid] & 8) != 0;
      }
      mm[2 * id] = lo;
      mm[2 * id + 1] = hi;
      if (sh) t.code_[size_t(id)] |= 8;
    }
  }

  static void query(const BonoOctree& t, double tau, CellMask& mask, OctreeQueryStats& st) {
    if (t.num_nodes_ == 0) return;
    const T* mm = reinterpret_cast<const T*>(t.minmax_.data());
    struct Item {
      uint32_t id;
      int k;  ///< bit this node branches on; <= 0 for a leaf
      Block bl;
    };
    std::vector<Item> stack;
    stack.push_back(
        {0, t.top_k_,
         Block{{0, 0, 0}, {int32_t(t.grid_.cx() - 1), int32_t(t.grid_.cy() - 1), int32_t(t.grid_.cz() - 1)}}});
    while (!stack.empty()) {
      const Item it = stack.back();
      stack.pop_back();
      ++st.nodes_visited;
      const uint8_t code = t.code_[it.id];
      const bool below = (code & 8) || double(mm[2 * it.id]) < tau;
      if (!below || double(mm[2 * it.id + 1]) < tau) continue;
      if (it.k <= 0) {
        ++st.leaves_selected;
        const Block& b = it.bl;
        for (int32_t k = b.b[2]; k <= b.b[2] + b.r[2]; ++k)
          for (int32_t j = b.b[1]; j <= b.b[1] + b.r[1]; ++j) mask.setRun(b.b[0], b.b[0] + b.r[0] + 1, j, k);
        st.candidate_cells += uint64_t(b.r[0] + 1) * uint64_t(b.r[1] + 1) * uint64_t(b.r[2] + 1);
        continue;
      }
      const unsigned p = code & 7u;
      uint32_t child = t.first_child_[it.id];
      // Push in reverse so children pop in order (in-order traversal).
      std::array<Item, 8> kids;
      int n = 0;
      for (unsigned x = 0; x < 8; ++x)
        if ((x & ~p) == 0) kids[size_t(n++)] = {child++, it.k - 1, childOf(it.bl, it.k, x, p)};
      for (int c = n - 1; c >= 0; --c) stack.push_back(kids[size_t(c)]);
    }
  }
};

BonoOctree BonoOctree::build(const AnyVolume& vol, bool shell) {
  BonoOctree t;
  std::visit([&](const auto& v) { OctreeImpl<typename std::decay_t<decltype(v)>::value_type>::build(t, v, shell); },
             vol);
  return t;
}

void BonoOctree::candidates(double tau, CellMask& mask, OctreeQueryStats* stats) const {
  OctreeQueryStats st;
  switch (type_) {
    case VoxelType::u8: OctreeImpl<uint8_t>::query(*this, tau, mask, st); break;
    case VoxelType::i16: OctreeImpl<int16_t>::query(*this, tau, mask, st); break;
    case VoxelType::u16: OctreeImpl<uint16_t>::query(*this, tau, mask, st); break;
    case VoxelType::f32: OctreeImpl<float>::query(*this, tau, mask, st); break;
  }
  st.mask_bytes = mask.bytes();
  if (stats) *stats = st;
}

uint64_t BonoOctree::thesisNodeCount(const CellGrid& g) {
  if (g.empty()) return 0;
  const int64_t r1 = g.cx() - 1, r2 = g.cy() - 1, r3 = g.cz() - 1;
  int k = std::max({highestBit(r1), highestBit(r2), highestBit(r3), 0});
  uint64_t nodes = 1;
  while (k > 0) {  // the thesis's loop, verbatim
    nodes += uint64_t((r1 >> k) + 1) * uint64_t((r2 >> k) + 1) * uint64_t((r3 >> k) + 1);
    k = k - 1;
  }
  return nodes;
}

uint64_t BonoOctree::bytes() const {
  return num_nodes_ * (2 * voxelTypeBytes(type_) + 1) + num_internal_ * sizeof(uint32_t) +
         place_.size() * sizeof(uint64_t);
}

Mesh extractOctree(const BonoOctree& tree, const AnyVolume& vol, double tau, const McOptions& opt, McStats* stats,
                   OctreeQueryStats* qstats) {
  OctreeQueryStats qs;
  Mesh m = detail::extractMasked(vol, tau, opt, stats, "octree", &tree.grid(), tree.type(), /*superset=*/true,
                                 [&](const auto&, CellMask& mask) { tree.candidates(tau, mask, &qs); });
  if (qstats) *qstats = qs;
  return m;
}

}  // namespace voxlab::isosurface
