// The sparse voxeliser's blocks (voxeliseMeshSparse, voxelise_sparse.cpp): the 8^3 blocks of the
// grid that can hold eq. 5.4 band voxels, and in each the states, band and distances the dense
// phases give those voxels, computed from the block and a halo of two voxels only.
//
// Why the chosen blocks are enough. A band voxel lies within two voxels of a pair of adjacent
// voxels whose states differ (or of an "on" voxel, or of the grid's border when it is inside).
// States change only where a row crossing lies between two voxels (a mesh or cap triangle within
// a voxel), where the cap term of the winding sign may decide (its bound reaches 1/4), or, with
// parity signs, in the shadow along +x of an edge used an odd number of times (the rays on either
// side of it count different parities). Blocks near none of these and off the border have one
// state throughout, so they hold no band voxel; their sign is the one signedFloodFill gives them
// from the neighbouring blocks, which by the same argument agree with them.
//
// States use the row scan's own triangles, crossings and tie rule (voxelise_scan.h) and the
// winding decision's exact evaluation where the dense path's bound asks for one (the walk and the
// blocks of winding.h decide the same signs), so every voxel gets the dense state, band and
// distance (voxel_search.h) bit for bit.
#include <tbb/combinable.h>
#include <tbb/concurrent_hash_map.h>
#include <tbb/task_arena.h>
#include <tbb/enumerable_thread_specific.h>
#include <tbb/parallel_for.h>
#include <tbb/parallel_sort.h>

#include <algorithm>
#include <atomic>
#include <cmath>
#include <iterator>
#include <map>
#include <tuple>

#include "core/cancel.h"
#include "core/progress.h"
#include "core/stage.h"  // Timer
#include "voxelise/closest_packet.h"
#include "voxelise/voxel_search.h"
#include "voxelise/voxelise_internal.h"
#include "voxelise/voxelise_scan.h"

namespace voxlab::voxelise::voxelise_internal {
namespace {

constexpr int64_t kH = 2;               // halo of the band rule: 27-sums of 6-neighbours
constexpr int64_t kW = kLeaf + 2 * kH;  // states per block edge
constexpr double kMargin = 4;           // voxels between a triangle's box and the blocks it may change

uint64_t leafKey(int64_t li, int64_t lj, int64_t lk) {
  return (uint64_t(lk) << 42) | (uint64_t(lj) << 21) | uint64_t(li);
}
int64_t keyI(uint64_t k) { return int64_t(k & 0x1fffff); }
int64_t keyJ(uint64_t k) { return int64_t((k >> 21) & 0x1fffff); }
int64_t keyK(uint64_t k) { return int64_t(k >> 42); }

/// Inclusive leaf index ranges of a world box grown by `margin` voxels, clipped to the grid;
/// empty (lo > hi) when the box misses it.
struct LeafBox {
  int64_t lo[3], hi[3];
  bool empty() const { return lo[0] > hi[0] || lo[1] > hi[1] || lo[2] > hi[2]; }
};

LeafBox leafBox(const Vec3& wlo, const Vec3& whi, double margin, const Grid& g) {
  LeafBox b;
  const double lo[3] = {wlo.x, wlo.y, wlo.z}, hi[3] = {whi.x, whi.y, whi.z};
  const double org[3] = {g.origin.x, g.origin.y, g.origin.z}, h[3] = {g.spacing.x, g.spacing.y, g.spacing.z};
  const int64_t n[3] = {g.nx, g.ny, g.nz};
  for (int a = 0; a < 3; ++a) {
    const double v0 = std::floor((lo[a] - org[a]) / h[a] - margin), v1 = std::ceil((hi[a] - org[a]) / h[a] + margin);
    if (v1 < 0 || v0 > double(n[a] - 1)) {
      b.lo[a] = 1, b.hi[a] = 0;
      continue;
    }
    b.lo[a] = int64_t(std::max(0.0, v0)) / kLeaf;
    b.hi[a] = int64_t(std::min(double(n[a] - 1), v1)) / kLeaf;
  }
  return b;
}

void addBox(const LeafBox& b, std::vector<uint64_t>& out) {
  if (b.empty()) return;
  for (int64_t k = b.lo[2]; k <= b.hi[2]; ++k)
    for (int64_t j = b.lo[1]; j <= b.hi[1]; ++j)
      for (int64_t i = b.lo[0]; i <= b.hi[0]; ++i) out.push_back(leafKey(i, j, k));
}

void sortUnique(std::vector<uint64_t>& v) {
  std::sort(v.begin(), v.end());
  v.erase(std::unique(v.begin(), v.end()), v.end());
}

/// Appends every thread's list to `out` (reserved once), freeing each list as it goes: the peak
/// is the lists and the result, not twice that.
void moveInto(tbb::enumerable_thread_specific<std::vector<uint64_t>>& local, std::vector<uint64_t>& out) {
  size_t total = out.size();
  for (const auto& v : local) total += v.size();
  out.reserve(total);
  for (auto& v : local) {
    out.insert(out.end(), v.begin(), v.end());
    std::vector<uint64_t>().swap(v);
  }
}

/// The blocks near a triangle of the mesh or of its caps (their crossings change states).
void trianglesNear(const Mesh& mesh, const BoundaryCaps& caps, const Grid& g, std::vector<uint64_t>& out) {
  tbb::enumerable_thread_specific<std::vector<uint64_t>> local;
  tbb::parallel_for(tbb::blocked_range<size_t>(0, mesh.numTriangles()), [&](const tbb::blocked_range<size_t>& r) {
    auto& v = local.local();
    for (size_t f = r.begin(); f != r.end(); ++f) {
      const Vec3 a = mesh.vertex(mesh.triangles[3 * f]), b = mesh.vertex(mesh.triangles[3 * f + 1]),
                 c = mesh.vertex(mesh.triangles[3 * f + 2]);
      addBox(leafBox(vmin(vmin(a, b), c), vmax(vmax(a, b), c), kMargin, g), v);
    }
    // Neighbouring triangles name the same blocks many times over: keep each thread's list short.
    if (v.size() > (size_t(1) << 20)) sortUnique(v);
  });
  moveInto(local, out);
  for (const auto& cc : caps.components)
    for (const auto& t : cc.triangles)
      addBox(leafBox(vmin(vmin(t[0], t[1]), t[2]), vmax(vmax(t[0], t[1]), t[2]), kMargin, g), out);
}

/// Parity signs: the blocks in the +x shadow of every edge used by an odd number of triangles
/// (vertices welded by position, as the caps are).
void oddEdgeShadows(const Mesh& mesh, const Grid& g, std::vector<uint64_t>& out) {
  std::map<std::array<float, 3>, uint32_t> weld;
  std::vector<Vec3> pos;
  std::vector<uint32_t> id(mesh.numVertices());
  for (size_t v = 0; v < mesh.numVertices(); ++v) {
    const std::array<float, 3> key = {mesh.positions[3 * v], mesh.positions[3 * v + 1], mesh.positions[3 * v + 2]};
    auto [it, fresh] = weld.emplace(key, uint32_t(pos.size()));
    if (fresh) pos.push_back(mesh.vertex(uint32_t(v)));
    id[v] = it->second;
  }
  std::map<std::pair<uint32_t, uint32_t>, int> uses;
  for (size_t f = 0; f < mesh.numTriangles(); ++f)
    for (int e = 0; e < 3; ++e) {
      const uint32_t a = id[mesh.triangles[3 * f + e]], b = id[mesh.triangles[3 * f + (e + 1) % 3]];
      if (a != b) uses[{std::min(a, b), std::max(a, b)}] ^= 1;
    }
  const Vec3 gmax = g.pos(g.nx - 1, 0, 0);
  for (const auto& [e, odd] : uses) {
    if (!odd) continue;
    const Vec3 lo = vmin(pos[e.first], pos[e.second]);
    Vec3 hi = vmax(pos[e.first], pos[e.second]);
    hi.x = std::max(hi.x, gmax.x);
    addBox(leafBox(lo, hi, kMargin, g), out);
  }
}

/// The scan triangles listed per yz tile of 8 x 8 rows, each in the tiles its rows (± the halo)
/// meet (CSR, in triangle order).
struct RowTiles {
  int64_t ty = 0, tz = 0;
  std::vector<uint32_t> start, list;
  const uint32_t* begin(int64_t lj, int64_t lk) const { return list.data() + start[size_t(lk * ty + lj)]; }
  const uint32_t* end(int64_t lj, int64_t lk) const { return list.data() + start[size_t(lk * ty + lj) + 1]; }
};

RowTiles rowTiles(const ScanLists& sl, const Grid& g) {
  RowTiles t;
  t.ty = (g.ny + kLeaf - 1) / kLeaf, t.tz = (g.nz + kLeaf - 1) / kLeaf;
  auto forTiles = [&](const ScanTri& s, auto&& visit) {
    const int64_t j0 = std::max<int64_t>(0, s.j0 - kH) / kLeaf, j1 = std::min(g.ny - 1, s.j1 + kH) / kLeaf;
    const int64_t k0 = std::max<int64_t>(0, s.k0 - kH) / kLeaf, k1 = std::min(g.nz - 1, s.k1 + kH) / kLeaf;
    for (int64_t k = k0; k <= k1; ++k)
      for (int64_t j = j0; j <= j1; ++j) visit(size_t(k * t.ty + j));
  };
  t.start.assign(size_t(t.ty * t.tz) + 1, 0);
  for (const auto& s : sl.tris) forTiles(s, [&](size_t q) { ++t.start[q + 1]; });
  for (size_t q = 1; q < t.start.size(); ++q) t.start[q] += t.start[q - 1];
  t.list.resize(t.start.back());
  std::vector<uint32_t> fill(t.start.begin(), t.start.end() - 1);
  for (uint32_t i = 0; i < sl.tris.size(); ++i) forTiles(sl.tris[i], [&](size_t q) { t.list[fill[q]++] = i; });
  return t;
}

/// The sorted crossings of row (j, k) from its tile's triangles: the dense scan's crossings.
void rowCrossings(const ScanLists& sl, const RowTiles& tiles, const Grid& g, int64_t j, int64_t k,
                  std::vector<Crossing>& out) {
  out.clear();
  const P2 p{g.origin.y + double(j) * g.spacing.y, g.origin.z + double(k) * g.spacing.z};
  for (const uint32_t* q = tiles.begin(j / kLeaf, k / kLeaf); q != tiles.end(j / kLeaf, k / kLeaf); ++q) {
    const ScanTri& t = sl.tris[*q];
    if (j < t.j0 || j > t.j1 || k < t.k0 || k > t.k1 || !covers(t, p)) continue;
    const double x = t.a.x - (t.n.y * (p.y - t.a.y) + t.n.z * (p.z - t.a.z)) / t.n.x;
    out.push_back({x, *q, t.step, t.cap});
  }
  std::sort(out.begin(), out.end());
}

/// What the blocks phase shares: the scan, the caps, the candidate lists of the distances.
struct SparseScene {
  const Mesh& mesh;
  const VoxeliseOptions& o;
  const Grid& g;
  BoundaryCaps caps;
  std::unique_ptr<RimBound> rim;  ///< winding sign: the caps' rim for the block decision
  ScanLists scan;
  RowTiles tiles;
  std::vector<PreparedTriangle> tris;
  double R = 0;                          ///< cull radius (world)
  std::vector<uint64_t> keys;            ///< the candidate blocks, sorted (z, y, x)
  std::vector<uint32_t> cstart, clist;   ///< per 4^3 brick of each candidate block the triangles within R (CSR)
  std::vector<CandidateSphere> spheres;  ///< per triangle (gathered through clist: a sphere per list entry
                                         ///< would cost 32 bytes per (brick, triangle) pair)

  int64_t index(uint64_t key) const {
    const auto it = std::lower_bound(keys.begin(), keys.end(), key);
    return it != keys.end() && *it == key ? int64_t(it - keys.begin()) : -1;
  }
};

/// One row of a block column: its crossings and, for the winding sign, the caps near it.
struct BlockRow {
  bool in_grid = false;
  std::vector<Crossing> cr;
  std::vector<NearCap> near;
  double tail = 0;
  std::vector<std::pair<int64_t, int64_t>> ranges;  ///< where the cap bound may reach 1/4 (capRanges)
};

/// The sorted crossings of the w x w rows (jlo.., klo..) of row tile (lj, lk) into rows[kk * w +
/// jj] (rows outside the grid stay empty): each triangle visits only the rows it spans, so a
/// window costs its crossings, not rows x triangles. The same crossings as rowCrossings.
void windowCrossings(const ScanLists& sl, const RowTiles& tiles, const Grid& g, int64_t jlo, int64_t klo, int64_t w,
                     std::vector<BlockRow>& rows) {
  for (auto& r : rows) r.cr.clear();
  const int64_t lj = std::max<int64_t>(0, jlo + kH) / kLeaf, lk = std::max<int64_t>(0, klo + kH) / kLeaf;
  for (const uint32_t* q = tiles.begin(lj, lk); q != tiles.end(lj, lk); ++q) {
    const ScanTri& t = sl.tris[*q];
    const int64_t ja = std::max({jlo, t.j0, int64_t(0)}), jb = std::min({jlo + w - 1, t.j1, g.ny - 1});
    const int64_t ka = std::max({klo, t.k0, int64_t(0)}), kb = std::min({klo + w - 1, t.k1, g.nz - 1});
    for (int64_t k = ka; k <= kb; ++k)
      for (int64_t j = ja; j <= jb; ++j) {
        const P2 p{g.origin.y + double(j) * g.spacing.y, g.origin.z + double(k) * g.spacing.z};
        if (!covers(t, p)) continue;
        const double x = t.a.x - (t.n.y * (p.y - t.a.y) + t.n.z * (p.z - t.a.z)) / t.n.x;
        rows[size_t((k - klo) * w + (j - jlo))].cr.push_back({x, *q, t.step, t.cap});
      }
  }
  for (auto& r : rows) std::sort(r.cr.begin(), r.cr.end());
}

/// The state of voxels i0..i1 (inclusive, in the grid) of one row by the dense row scan's rules
/// (+1 inside, -1 outside, 0 on the surface), and their closed-chain winding numbers. Where the
/// cap term may decide the winding sign, kWindingPending for decideWindingBlocks (|wind| < 100)
/// or the exact decision.
void rowStates(const SparseScene& sc, const BlockRow& row, int64_t j, int64_t k, int64_t i0, int64_t i1, int8_t* out,
               int8_t* winds, uint64_t& nexact) {
  const VoxeliseOptions& o = sc.o;
  const bool winding = o.sign == SignRule::Winding;
  const double x0 = o.origin.x, hx = o.spacing.x, eps_on = 1e-9 * o.spacing.x;
  const auto& cr = row.cr;
  size_t c = 0, ri = 0;
  int parity = 0, wind = 0;
  for (int64_t i = i0; i <= i1; ++i) {
    const double xi = x0 + double(i) * hx;
    for (; c < cr.size() && cr[c].x < xi - eps_on; ++c) {
      if (!cr[c].cap) parity ^= 1;
      wind += cr[c].step;
    }
    winds[i - i0] = int8_t(std::clamp(wind, -127, 127));
    bool on = false;
    for (size_t d = c; d < cr.size() && cr[d].x <= xi + eps_on; ++d)
      if (!cr[d].cap) on = true;
    if (on) {
      out[i - i0] = 0;
      continue;
    }
    bool inside = o.sign == SignRule::Parity ? parity != 0 : wind != 0;
    while (ri < row.ranges.size() && row.ranges[ri].second < i) ++ri;
    if (winding && ri < row.ranges.size() && row.ranges[ri].first <= i) {
      double bnd = row.tail;
      for (const auto& nc : row.near) {
        const double dx = xi - nc.ax;
        bnd += nc.m * capBoundTerm(nc.r, dx * dx + nc.dyz2);
      }
      if (bnd >= 0.25 && std::abs(wind) < 100) {
        out[i - i0] = kWindingPending;
        continue;
      }
      if (bnd >= 0.25) {
        double slack;
        inside = std::fabs(capDecisiveWinding(sc.caps, sc.g.pos(i, j, k), wind, slack)) >= 0.5;
        ++nexact;
      }
    }
    out[i - i0] = inside ? 1 : -1;
  }
}

/// Work counts of the blocks phase.
struct BlockCounts {
  uint64_t crossings = 0, exact = 0, band = 0, on = 0, kept = 0, block_evaluations = 0, block_voxels = 0;
  DistanceCounts dist;
};

/// The winding decisions of the grid's 8^3 tiles that hold voxels the cap term may decide, each
/// tile's states computed and decided once (decideWindingBlocks on the tile, the dense path's
/// tiling) however many blocks' halos reach it: the exact evaluations are the costly part.
class PendingTiles {
 public:
  explicit PendingTiles(const SparseScene& sc) : sc_(sc) {}

  /// The decided states of tile `key` ([z][y][x], -1 outside the grid); computed on first use.
  const std::array<int8_t, 512>& decide(uint64_t key, BlockCounts& n) {
    {
      Map::const_accessor r;  // a shared lock for tiles already decided: most lookups
      if (map_.find(r, key)) return *r->second;
    }
    Map::accessor a;
    // Isolated: a thread holding the entry's lock must not pick up another block that waits for it.
    if (map_.insert(a, key)) tbb::this_task_arena::isolate([&] { a->second = compute(key, n); });
    return *a->second;
  }

 private:
  using Map = tbb::concurrent_hash_map<uint64_t, std::unique_ptr<std::array<int8_t, 512>>>;

  std::unique_ptr<std::array<int8_t, 512>> compute(uint64_t key, BlockCounts& n) const {
    const Grid& g = sc_.g;
    const int64_t i0 = keyI(key) * kLeaf, j0 = keyJ(key) * kLeaf, k0 = keyK(key) * kLeaf;
    auto S = std::make_unique<std::array<int8_t, 512>>();
    std::array<int8_t, 512> W{};
    S->fill(-1);
    std::vector<BlockRow> rows(size_t(kLeaf * kLeaf));
    windowCrossings(sc_.scan, sc_.tiles, g, j0, k0, kLeaf, rows);
    const int64_t i1 = std::min(g.nx - 1, i0 + kLeaf - 1);
    for (int64_t k = k0; k < std::min(g.nz, k0 + kLeaf); ++k)
      for (int64_t j = j0; j < std::min(g.ny, j0 + kLeaf); ++j) {
        BlockRow& row = rows[size_t((k - k0) * kLeaf + (j - j0))];
        row.tail =
            nearCaps(sc_.caps, g.origin.y + double(j) * g.spacing.y, g.origin.z + double(k) * g.spacing.z, row.near);
        capRanges(row.near, row.tail, g.nx, g.origin.x, g.spacing.x, row.ranges);
        const size_t r = size_t(((k - k0) * kLeaf + (j - j0)) * kLeaf);
        rowStates(sc_, row, j, k, i0, i1, S->data() + r, W.data() + r, n.exact);
      }
    const WindingGrid wg{kLeaf, kLeaf, kLeaf, g.origin, g.spacing, S->data(), W.data(), {i0, j0, k0}};
    const WindingBlockCounters wb = decideWindingBlocks(sc_.caps, *sc_.rim, wg);
    n.exact += wb.exact_voxels;
    n.block_evaluations += wb.block_evaluations;
    n.block_voxels += wb.block_voxels;
    return S;
  }

  const SparseScene& sc_;
  Map map_;
};

/// Per-thread scratch of one block column.
struct ColumnScratch {
  std::vector<BlockRow> rows{size_t(kW * kW)};
  int8_t S[kW][kW][kW];   ///< [z][y][x] states of block + halo; -1 outside the grid
  int8_t W[kW][kW][kW];   ///< closed-chain winding numbers of the same voxels
  uint8_t F[kW][kW][kW];  ///< full flags (1 outside the grid)
};

/// A band voxel whose distance waits for the exact BVH query: block, offset and position.
struct Deferred {
  SparseBlock* block;
  uint32_t offset;
  float sign;  ///< of the voxel's value: +1 or -1 by its state and the inside convention
  Vec3 p;
};

class BlockColumn {
 public:
  BlockColumn(const SparseScene& sc, const VoxelSearch& search, PendingTiles& pending, size_t first, size_t last)
      : sc_(sc),
        pending_(pending),
        g_(sc.g),
        search_(search),
        first_(first),
        last_(last),
        lj_(keyJ(sc.keys[first])),
        lk_(keyK(sc.keys[first])) {}

  void run(ColumnScratch& s, std::vector<std::unique_ptr<SparseBlock>>& out, std::vector<Deferred>& deferred,
           std::vector<uint64_t>& wanted, BlockCounts& n) const {
    prepareRows(s, n);
    for (size_t b = first_; b < last_; ++b) out[b] = block(b, s, deferred, wanted, n);
  }

 private:
  int64_t j0() const { return lj_ * kLeaf - kH; }
  int64_t k0() const { return lk_ * kLeaf - kH; }

  void prepareRows(ColumnScratch& s, BlockCounts& n) const {
    windowCrossings(sc_.scan, sc_.tiles, g_, j0(), k0(), kW, s.rows);
    for (int64_t kk = 0; kk < kW; ++kk)
      for (int64_t jj = 0; jj < kW; ++jj) {
        BlockRow& r = s.rows[size_t(kk * kW + jj)];
        const int64_t j = j0() + jj, k = k0() + kk;
        r.in_grid = j >= 0 && j < g_.ny && k >= 0 && k < g_.nz;
        r.near.clear();
        r.ranges.clear();
        r.tail = 0;
        if (!r.in_grid) continue;
        n.crossings += r.cr.size();
        if (sc_.o.sign == SignRule::Winding) {
          r.tail = nearCaps(sc_.caps, g_.origin.y + double(j) * g_.spacing.y, g_.origin.z + double(k) * g_.spacing.z,
                            r.near);
          capRanges(r.near, r.tail, g_.nx, g_.origin.x, g_.spacing.x, r.ranges);
        }
      }
  }

  /// States of block b and its halo into s.S, full flags into s.F.
  void states(int64_t i0, ColumnScratch& s, BlockCounts& n) const {
    std::memset(s.S, -1, sizeof s.S);
    const int64_t lo = std::max<int64_t>(0, i0), hi = std::min(g_.nx - 1, i0 + kW - 1);
    for (int64_t kk = 0; kk < kW; ++kk)
      for (int64_t jj = 0; jj < kW; ++jj) {
        const BlockRow& r = s.rows[size_t(kk * kW + jj)];
        if (r.in_grid && lo <= hi)
          rowStates(sc_, r, j0() + jj, k0() + kk, lo, hi, &s.S[kk][jj][lo - i0], &s.W[kk][jj][lo - i0], n.exact);
      }
    if (sc_.rim) decidePending(i0, s, n);
    fullFlags(i0, s);
  }

  /// Full flags (the 27 states around a voxel all equal and non-zero: their sum is ±27), by
  /// separable sums over x, y, z; 1 outside the grid and on the halo's outer layer (unused).
  void fullFlags(int64_t i0, ColumnScratch& s) const {
    static_assert(kW == 12, "the sums below assume a 12-voxel block with halo");
    int8_t A[kW][kW][kW], B[kW][kW][kW];
    for (int64_t z = 0; z < kW; ++z)
      for (int64_t y = 0; y < kW; ++y)
        for (int64_t x = 1; x + 1 < kW; ++x) A[z][y][x] = int8_t(s.S[z][y][x - 1] + s.S[z][y][x] + s.S[z][y][x + 1]);
    for (int64_t z = 0; z < kW; ++z)
      for (int64_t y = 1; y + 1 < kW; ++y)
        for (int64_t x = 1; x + 1 < kW; ++x) B[z][y][x] = int8_t(A[z][y - 1][x] + A[z][y][x] + A[z][y + 1][x]);
    std::memset(s.F, 1, sizeof s.F);
    for (int64_t z = 1; z + 1 < kW; ++z)
      for (int64_t y = 1; y + 1 < kW; ++y)
        for (int64_t x = 1; x + 1 < kW; ++x) {
          const int c = B[z - 1][y][x] + B[z][y][x] + B[z + 1][y][x];
          s.F[z][y][x] = uint8_t((c == 27) | (c == -27) | !inGrid(i0 + x, j0() + y, k0() + z));
        }
  }

  /// The pending voxels of the block, from the decisions of the grid's 8^3 tiles holding them
  /// (PendingTiles: each tile decided once, as the dense path's blocks decide it).
  void decidePending(int64_t i0, ColumnScratch& s, BlockCounts& n) const {
    const std::array<int8_t, 512>* tile = nullptr;
    uint64_t tile_key = ~uint64_t(0);
    for (int64_t z = 0; z < kW; ++z)
      for (int64_t y = 0; y < kW; ++y)
        for (int64_t x = 0; x < kW; ++x) {
          if (s.S[z][y][x] != kWindingPending) continue;
          const int64_t i = i0 + x, j = j0() + y, k = k0() + z;
          const uint64_t key = leafKey(i / kLeaf, j / kLeaf, k / kLeaf);
          if (key != tile_key) tile = &pending_.decide(key, n), tile_key = key;
          s.S[z][y][x] = (*tile)[size_t(((k % kLeaf) * kLeaf + j % kLeaf) * kLeaf + i % kLeaf)];
        }
  }

  /// Where the cap term turned a sign (state != (wind != 0)), the region it turned may go on past
  /// this block: the blocks within kMargin voxels of each such voxel are wanted too.
  void capTurns(int64_t i0, const ColumnScratch& s, std::vector<uint64_t>& wanted) const {
    int64_t lo[3] = {kW, kW, kW}, hi[3] = {-1, -1, -1};
    for (int64_t z = 0; z < kW; ++z)
      for (int64_t y = 0; y < kW; ++y)
        for (int64_t x = 0; x < kW; ++x) {
          if (!inGrid(i0 + x, j0() + y, k0() + z)) continue;
          const int8_t st = s.S[z][y][x];
          if (st == 0 || (st > 0) == (s.W[z][y][x] != 0)) continue;
          const int64_t p[3] = {x, y, z};
          for (int a = 0; a < 3; ++a) lo[a] = std::min(lo[a], p[a]), hi[a] = std::max(hi[a], p[a]);
        }
    if (hi[0] < 0) return;
    const Vec3 a = g_.pos(i0 + lo[0], j0() + lo[1], k0() + lo[2]), b = g_.pos(i0 + hi[0], j0() + hi[1], k0() + hi[2]);
    addBox(leafBox(a, b, kMargin, g_), wanted);
  }

  bool inGrid(int64_t i, int64_t j, int64_t k) const {
    return i >= 0 && j >= 0 && k >= 0 && i < g_.nx && j < g_.ny && k < g_.nz;
  }

  std::unique_ptr<SparseBlock> block(size_t b, ColumnScratch& s, std::vector<Deferred>& deferred,
                                     std::vector<uint64_t>& wanted, BlockCounts& n) const {
    const int64_t li = keyI(sc_.keys[b]), i0 = li * kLeaf - kH;
    states(i0, s, n);
    if (sc_.rim) capTurns(i0, s, wanted);
    auto blk = std::make_unique<SparseBlock>();
    blk->origin = {li * kLeaf, lj_ * kLeaf, lk_ * kLeaf};
    const double far = sc_.o.far_voxels * std::min({g_.spacing.x, g_.spacing.y, g_.spacing.z});
    const float sgn_in = sc_.o.inside_positive ? 1.f : -1.f;
    uint32_t seed = 0xffffffffu;  // the nearest triangle of the previous band voxel of the block
    bool any = false;
    for (int64_t x = 0; x < kLeaf; ++x)
      for (int64_t y = 0; y < kLeaf; ++y)
        for (int64_t z = 0; z < kLeaf; ++z) {
          const uint32_t off = uint32_t((x << 6) | (y << 3) | z);
          const int64_t X = x + kH, Y = y + kH, Z = z + kH;
          const int64_t i = blk->origin[0] + x, j = blk->origin[1] + y, k = blk->origin[2] + z;
          const int8_t st = s.S[Z][Y][X];
          blk->value[off] = float(-sgn_in * far);
          if (!inGrid(i, j, k)) continue;
          blk->inside += st > 0;
          if (st > 0) blk->value[off] = float(sgn_in * far);
          if (st == 0) {
            blk->value[off] = 0.f;
            blk->setActive(off);
            ++n.on;
            any = true;
            continue;
          }
          const bool all = s.F[Z][Y][X] & s.F[Z][Y][X - 1] & s.F[Z][Y][X + 1] & s.F[Z][Y - 1][X] & s.F[Z][Y + 1][X] &
                           s.F[Z - 1][Y][X] & s.F[Z + 1][Y][X];
          if (all) continue;
          blk->setActive(off);
          ++n.band;
          any = true;
          const Vec3 p = g_.pos(i, j, k);
          const size_t list = b * 8 + size_t((x >> 2) | ((y >> 2) << 1) | ((z >> 2) << 2));
          const size_t c0 = sc_.cstart[list], c1 = sc_.cstart[list + 1];
          const double d = search_.gathered(p, sc_.clist.data() + c0, sc_.spheres.data(), c1 - c0, seed, n.dist);
          const float sign = st > 0 ? sgn_in : -sgn_in;
          // Nothing within the cull radius (e.g. where the winding number changes across a
          // hole): the exact BVH query below, as the dense band's fallback.
          if (d > sc_.R) {
            ++n.dist.fb;
            deferred.push_back({blk.get(), off, sign, p});
          }
          blk->value[off] = sign * float(d);
        }
    if (!any) return nullptr;
    ++n.kept;
    return blk;
  }

  const SparseScene& sc_;
  PendingTiles& pending_;
  const Grid& g_;
  const VoxelSearch& search_;
  const size_t first_, last_;
  const int64_t lj_, lk_;
};

/// Parity or winding state of one voxel away from every state change (the border blocks' test).
bool insideFar(const SparseScene& sc, int64_t i, int64_t j, int64_t k) {
  std::vector<Crossing> cr;
  rowCrossings(sc.scan, sc.tiles, sc.g, j, k, cr);
  const double xi = sc.g.origin.x + double(i) * sc.g.spacing.x, eps_on = 1e-9 * sc.g.spacing.x;
  int parity = 0, wind = 0;
  for (const auto& c : cr) {
    if (!(c.x < xi - eps_on)) break;
    if (!c.cap) parity ^= 1;
    wind += c.step;
  }
  return sc.o.sign == SignRule::Parity ? parity != 0 : wind != 0;
}

/// Blocks within the halo of the grid's border that are inside (their border voxels are band
/// voxels: outside the grid counts as outside) and not chosen yet.
void insideBorder(const SparseScene& sc, std::vector<uint64_t>& out) {
  const Grid& g = sc.g;
  const int64_t L[3] = {(g.nx + kLeaf - 1) / kLeaf, (g.ny + kLeaf - 1) / kLeaf, (g.nz + kLeaf - 1) / kLeaf};
  const int64_t n[3] = {g.nx, g.ny, g.nz};
  auto border = [&](int a, int64_t l) { return l * kLeaf < kH || (l + 1) * kLeaf > n[a] - kH; };
  auto visit = [&](int64_t i, int64_t j, int64_t k) {
    const uint64_t key = leafKey(i, j, k);
    if (std::binary_search(sc.keys.begin(), sc.keys.end(), key)) return;
    if (insideFar(sc, i * kLeaf, j * kLeaf, k * kLeaf)) out.push_back(key);
  };
  for (int64_t k = 0; k < L[2]; ++k)
    for (int64_t j = 0; j < L[1]; ++j) {
      if (border(1, j) || border(2, k)) {
        for (int64_t i = 0; i < L[0]; ++i) visit(i, j, k);
        continue;
      }
      for (int64_t i = 0; i < L[0]; ++i)
        if (border(0, i)) visit(i, j, k);
    }
}

/// The first candidate blocks: near triangles and caps, odd-edge shadows, inside border blocks.
/// Where the cap term turns a sign, the blocks around are added as they are found (sparseBlocks).
void chooseBlocks(SparseScene& sc) {
  std::vector<uint64_t> keys;
  trianglesNear(sc.mesh, sc.caps, sc.g, keys);
  if (sc.o.sign == SignRule::Parity) oddEdgeShadows(sc.mesh, sc.g, keys);
  sortUnique(keys);
  sc.keys = std::move(keys);
  std::vector<uint64_t> border;
  insideBorder(sc, border);
  if (border.empty()) return;
  sc.keys.insert(sc.keys.end(), border.begin(), border.end());
  sortUnique(sc.keys);
}

/// Per 4^3 brick of each candidate block (the dense band's bricks, binTriangles) the mesh
/// triangles whose box grown by R meets it, in triangle order: list b * 8 + sub, sub = the
/// brick's (x, y, z) half of the block as bits 0, 1, 2.
void candidateLists(SparseScene& sc) {
  constexpr int64_t kB = kLeaf / 2;
  const Grid& g = sc.g;
  auto brick = [&](double w, double org, double h, int64_t n) {
    return std::clamp<int64_t>(int64_t(std::floor((w - org) / h)), 0, n - 1) / kB;
  };
  const Vec3 gmax = g.pos(g.nx - 1, g.ny - 1, g.nz - 1);
  // The lists of triangle f's bricks: visit(list) for each.
  auto forLists = [&](uint32_t f, auto&& visit) {
    const auto& t = sc.tris[f];
    const Vec3 R(sc.R, sc.R, sc.R), lo = vmin(vmin(t.p1, t.p2), t.p3) - R, hi = vmax(vmax(t.p1, t.p2), t.p3) + R;
    if (hi.x < g.origin.x || hi.y < g.origin.y || hi.z < g.origin.z || lo.x > gmax.x || lo.y > gmax.y || lo.z > gmax.z)
      return;
    const int64_t b0[3] = {brick(lo.x, g.origin.x, g.spacing.x, g.nx), brick(lo.y, g.origin.y, g.spacing.y, g.ny),
                           brick(lo.z, g.origin.z, g.spacing.z, g.nz)};
    const int64_t b1[3] = {brick(hi.x, g.origin.x, g.spacing.x, g.nx), brick(hi.y, g.origin.y, g.spacing.y, g.ny),
                           brick(hi.z, g.origin.z, g.spacing.z, g.nz)};
    for (int64_t bk = b0[2]; bk <= b1[2]; ++bk)
      for (int64_t bj = b0[1]; bj <= b1[1]; ++bj)
        for (int64_t bi = b0[0]; bi <= b1[0]; ++bi) {
          const int64_t q = sc.index(leafKey(bi / 2, bj / 2, bk / 2));
          if (q >= 0) visit(size_t(q) * 8 + size_t((bi & 1) | ((bj & 1) << 1) | ((bk & 1) << 2)));
        }
  };
  // Count, place, then sort each list by triangle: the lists are built in place, with no
  // (list, triangle) pairs held in between (they were the peak of the sparse voxeliser's memory).
  const size_t nlists = sc.keys.size() * 8;
  std::vector<std::atomic<uint32_t>> fill(nlists);
  const tbb::blocked_range<uint32_t> all(0, uint32_t(sc.tris.size()));
  tbb::parallel_for(all, [&](const auto& r) {
    for (uint32_t f = r.begin(); f != r.end(); ++f)
      forLists(f, [&](size_t l) { fill[l].fetch_add(1, std::memory_order_relaxed); });
  });
  sc.cstart.assign(nlists + 1, 0);
  for (size_t l = 0; l < nlists; ++l) sc.cstart[l + 1] = sc.cstart[l] + fill[l].load(std::memory_order_relaxed);
  for (size_t l = 0; l < nlists; ++l) fill[l].store(sc.cstart[l], std::memory_order_relaxed);
  sc.clist.resize(sc.cstart.back());
  tbb::parallel_for(all, [&](const auto& r) {
    for (uint32_t f = r.begin(); f != r.end(); ++f)
      forLists(f, [&](size_t l) { sc.clist[fill[l].fetch_add(1, std::memory_order_relaxed)] = f; });
  });
  tbb::parallel_for(size_t(0), nlists,
                    [&](size_t l) { std::sort(sc.clist.begin() + sc.cstart[l], sc.clist.begin() + sc.cstart[l + 1]); });
}

/// The exact BVH distances of the band voxels with nothing within the cull radius.
void deferredDistances(const SparseScene& sc, const std::vector<Deferred>& fb) {
  if (fb.empty()) return;
  const ClosestPacketBVH bvh(sc.mesh, 8);
  tbb::parallel_for(size_t(0), (fb.size() + 63) / 64, [&](size_t pk) {
    alignas(64) double X[64] = {}, Y[64] = {}, Z[64] = {}, D[64];
    uint32_t T[64];
    const size_t b = pk * 64, n = std::min<size_t>(64, fb.size() - b);
    for (size_t m = 0; m < n; ++m) X[m] = fb[b + m].p.x, Y[m] = fb[b + m].p.y, Z[m] = fb[b + m].p.z;
    ClosestPacketBVH::Counters pc;
    bvh.query(int(n), X, Y, Z, nullptr, nullptr, 0, D, T, pc);
    for (size_t m = 0; m < n; ++m) fb[b + m].block->value[fb[b + m].offset] = fb[b + m].sign * float(D[m]);
  });
}

void add(BlockCounts& a, const BlockCounts& b) {
  a.crossings += b.crossings;
  a.exact += b.exact;
  a.band += b.band;
  a.on += b.on;
  a.kept += b.kept;
  a.block_evaluations += b.block_evaluations;
  a.block_voxels += b.block_voxels;
  a.dist.dc += b.dist.dc;
  a.dist.cp += b.dist.cp;
  a.dist.fb += b.dist.fb;
}

/// One round over the blocks of sc.keys, column by column in parallel: the blocks holding band
/// voxels into `blocks`, their deferred distances into `fb`; returns the blocks wanted next.
std::vector<uint64_t> blockRound(SparseScene& sc, PendingTiles& pending,
                                 std::vector<std::unique_ptr<SparseBlock>>& blocks, std::vector<Deferred>& fb,
                                 BlockCounts& total) {
  candidateLists(sc);
  std::vector<size_t> columns;  // first block of each run of one (y, z) block column
  for (size_t b = 0; b < sc.keys.size(); ++b)
    if (b == 0 || (sc.keys[b] >> 21) != (sc.keys[b - 1] >> 21)) columns.push_back(b);
  columns.push_back(sc.keys.size());
  const size_t ncol = columns.size() - 1;
  std::vector<std::unique_ptr<SparseBlock>> out(sc.keys.size());
  std::vector<std::vector<Deferred>> deferred(ncol);
  std::vector<std::vector<uint64_t>> wanted(ncol);
  const VoxelSearch search(sc.tris, sc.o, sc.R);
  tbb::enumerable_thread_specific<ColumnScratch> scratch;
  tbb::combinable<BlockCounts> counts;
  ProgressTask progress("sparse blocks", ncol);
  tbb::parallel_for(size_t(0), ncol, [&](size_t c) {
    checkCancelled();
    progress.tick();
    BlockColumn(sc, search, pending, columns[c], columns[c + 1])
        .run(scratch.local(), out, deferred[c], wanted[c], counts.local());
  });
  counts.combine_each([&](const BlockCounts& n) { add(total, n); });
  for (auto& b : out)
    if (b) blocks.push_back(std::move(b));
  std::vector<uint64_t> next;
  for (size_t c = 0; c < ncol; ++c) {
    fb.insert(fb.end(), deferred[c].begin(), deferred[c].end());
    next.insert(next.end(), wanted[c].begin(), wanted[c].end());
  }
  return next;
}

}  // namespace

std::vector<std::unique_ptr<SparseBlock>> sparseBlocks(const Mesh& mesh, const VoxeliseOptions& o, const Grid& g,
                                                       VoxeliseStats& st) {
  Timer timer;
  SparseScene sc{mesh, o, g, {}, {}, {}, {}, {}, 0, {}, {}, {}, {}};
  if (o.sign == SignRule::Winding) {
    sc.caps = makeBoundaryCaps(mesh);
    sc.rim = std::make_unique<RimBound>(sc.caps);
    st.boundary_edges = sc.caps.boundary_edges;
    st.cap_triangles = sc.caps.cap_triangles;
  }
  sc.scan = scanLists(mesh, sc.caps, o, g.nz);
  sc.tiles = rowTiles(sc.scan, g);
  sc.tris = prepareTriangles(mesh, st);
  sc.R = o.cull_voxels * std::max({o.spacing.x, o.spacing.y, o.spacing.z});
  sc.spheres.resize(sc.tris.size());
  for (size_t f = 0; f < sc.tris.size(); ++f)
    sc.spheres[f] = {sc.tris[f].centre.x, sc.tris[f].centre.y, sc.tris[f].centre.z, sc.tris[f].radius};
  chooseBlocks(sc);
  st.state_ms = timer.ms();

  timer.reset();
  std::vector<std::unique_ptr<SparseBlock>> blocks;
  std::vector<Deferred> fb;
  std::vector<uint64_t> done;
  BlockCounts total;
  PendingTiles pending(sc);
  // Rounds: the chosen blocks, then the blocks next to where the cap term turned signs, until no
  // new block is wanted (the regions it turns touch the caps: the maximum principle for w_C).
  while (!sc.keys.empty()) {
    std::vector<uint64_t> wanted = blockRound(sc, pending, blocks, fb, total);
    done.insert(done.end(), sc.keys.begin(), sc.keys.end());
    sortUnique(done);
    sortUnique(wanted);
    sc.keys.clear();
    std::set_difference(wanted.begin(), wanted.end(), done.begin(), done.end(), std::back_inserter(sc.keys));
  }
  st.sparse_blocks = done.size();
  st.crossings = total.crossings;
  st.exact_winding_voxels = total.exact;
  st.winding_block_evaluations = total.block_evaluations;
  st.winding_block_voxels = total.block_voxels;
  st.band_voxels = total.band;
  st.on_voxels = total.on;
  st.sparse_leaves = total.kept;
  st.distance_computations = total.dist.dc;
  st.closest_part_computations = total.dist.cp;
  st.fallback_voxels = total.dist.fb;
  st.band_ms = timer.ms();

  timer.reset();
  // The scan and the candidate lists are done with: their memory goes before the BVH's comes.
  sc.scan = {};
  sc.tiles = {};
  sc.tris = {};
  sc.spheres = {};
  sc.cstart = {};
  sc.clist = {};
  deferredDistances(sc, fb);
  st.distance_ms = timer.ms();
  std::sort(blocks.begin(), blocks.end(), [](const auto& a, const auto& b) {
    return std::tie(a->origin[2], a->origin[1], a->origin[0]) < std::tie(b->origin[2], b->origin[1], b->origin[0]);
  });
  return blocks;
}

}  // namespace voxlab::voxelise::voxelise_internal
