// Phase 1 of voxeliseMesh: the state field (eq. 5.2) by scan conversion along x rows, with
// exactly antisymmetric edge functions and a top-left tie rule (watertight). Sign rules: parity
// of the crossings (the thesis's closed meshes) or the generalised winding number |w| >= 1/2 of
// the mesh closed by cone caps over its chain boundary (winding.h): w_M = crossings − w_C, with
// w_C evaluated only where a bound says it may decide the sign.
#include <tbb/blocked_range.h>
#include <tbb/combinable.h>
#include <tbb/enumerable_thread_specific.h>
#include <tbb/parallel_for.h>

#include <algorithm>
#include <cmath>
#include <cstring>

#include "core/cancel.h"
#include "core/progress.h"
#include "voxelise/voxelise_internal.h"
#include "voxelise/voxelise_scan.h"
#include "voxelise/winding.h"

namespace voxlab::voxelise::voxelise_internal {
namespace {

/// Per-thread scratch of the row scan.
struct RowScratch {
  std::vector<std::vector<Crossing>> rows;  ///< crossings per row of a slice
  std::vector<NearCap> near;
  std::vector<double> chunkG;  ///< the walk's gradient bounds per chunk and voxel pair
  std::vector<std::pair<int64_t, int64_t>> ranges;
};

constexpr int64_t kChunk = 8;  // voxels per x chunk of the gradient bound

/// The walk near the caps along one row. Off the mesh, w_M − (crossings of M so far) is smooth
/// except at the rim ∂M, and by Biot–Savart |∇w_M(p)| <= Σ_e len_e / (4π dist(p, e)²) over the
/// rim edges. So after one exact evaluation w0 at voxel i0, w_M(i) lies within `slack` (the
/// summed bound over the steps since i0) of est = w0 + (mesh crossings since i0), and the
/// decision |w_M| >= 1/2 needs no new evaluation while that interval excludes ±1/2. The bound per
/// step comes from chunks of kChunk voxels: Σ_e len_e / (dist(chunk centre, e) − half chunk)²,
/// far components by their ball.
class RowWalk {
 public:
  RowWalk(const BoundaryCaps& caps, const RimBound& rim, const VoxeliseOptions& o, const Grid& g, double yj, double zk,
          std::vector<double>& chunkG)
      : caps_(caps),
        rim_(rim),
        o_(o),
        g_(g),
        yj_(yj),
        zk_(zk),
        nchunks_((g.nx + kChunk - 1) / kChunk),
        chunkG_(chunkG) {}

  void stop() { walking_ = false; }

  /// Whether voxel (i, j, k), whose closed-chain winding number is `wind` (`wind_mesh` of it
  /// from the mesh), is inside: by the walk's bound where it decides, else exactly (counted).
  bool inside(int64_t i, int64_t j, int64_t k, int wind, int wind_mesh, uint64_t& nexact) {
    if (walking_ && o_.winding_walk) {
      slack_ += stepBound(i) * o_.spacing.x;
      const double w = std::fabs(est_ + double(wind_mesh - wind_mesh0_));
      if (w - slack_ > 0.5 + 1e-9) return true;
      if (w + slack_ < 0.5 - 1e-9) return false;
    }
    // Exact over the components that matter here; the others only if the decision is close.
    est_ = capDecisiveWinding(caps_, g_.pos(i, j, k), wind, slack_);
    walking_ = true;
    wind_mesh0_ = wind_mesh;
    ++nexact;
    return std::fabs(est_) >= 0.5;
  }

 private:
  /// Bound on |∇w_M| over voxels i0..i1 of this row (cached per span in g).
  double spanBound(double& g, int64_t i0, int64_t i1) const {
    if (g >= 0) return g;
    const double half = 0.5 * double(i1 - i0) * o_.spacing.x;
    const Vec3 mid(o_.origin.x + 0.5 * double(i0 + i1) * o_.spacing.x, yj_, zk_);
    g = rim_.gradient(mid, half);
    return g;
  }
  /// The bound for the step from voxel s - 1 to s: the chunks of kChunk voxels holding both,
  /// refined to pairs of voxels where that is large (near a rim).
  double stepBound(int64_t s) const {
    const int64_t nx = g_.nx;
    auto chunk = [&](int64_t ch) {
      return spanBound(chunkG_[size_t(ch)], ch * kChunk, std::min(nx - 1, ch * kChunk + kChunk - 1));
    };
    const double coarse = std::max(chunk((s - 1) / kChunk), chunk(s / kChunk));
    if (coarse * o_.spacing.x < 0.01) return coarse;
    auto pair = [&](int64_t q) { return spanBound(chunkG_[size_t(nchunks_ + q)], 2 * q, std::min(nx - 1, 2 * q + 1)); };
    return std::min(coarse, std::max(pair((s - 1) / 2), pair(s / 2)));
  }

  const BoundaryCaps& caps_;
  const RimBound& rim_;
  const VoxeliseOptions& o_;
  const Grid& g_;
  const double yj_, zk_;
  const int64_t nchunks_;
  std::vector<double>& chunkG_;
  bool walking_ = false;
  double est_ = 0, slack_ = 0;
  int wind_mesh0_ = 0;
};

/// The row scan of the state field, slice by slice.
class StateScan {
 public:
  StateScan(const VoxeliseOptions& o, const Grid& g, const BoundaryCaps& caps, const ScanLists& lists,
            const RimBound& rim, int8_t* S, int8_t* W)
      : o_(o), g_(g), caps_(caps), lists_(lists), rim_(rim), S_(S), W_(W) {}

  /// Slice k: its rows' crossings, then each row; adds to the crossing and exact-evaluation counts.
  void slice(int64_t k, RowScratch& s, uint64_t& ncross, uint64_t& nexact) const {
    s.rows.resize(size_t(g_.ny));
    for (auto& r : s.rows) r.clear();
    const double zk = o_.origin.z + double(k) * o_.spacing.z;
    for (uint32_t q = lists_.kstart[size_t(k)]; q < lists_.kstart[size_t(k) + 1]; ++q) {
      const ScanTri& t = lists_.tris[lists_.klist[q]];
      for (int64_t j = t.j0; j <= t.j1; ++j) {
        const P2 p{o_.origin.y + double(j) * o_.spacing.y, zk};
        if (!covers(t, p)) continue;
        const double x = t.a.x - (t.n.y * (p.y - t.a.y) + t.n.z * (p.z - t.a.z)) / t.n.x;
        s.rows[size_t(j)].push_back({x, lists_.klist[q], t.step, t.cap});
      }
    }
    for (int64_t j = 0; j < g_.ny; ++j) {
      auto& cr = s.rows[size_t(j)];
      ncross += cr.size();
      std::sort(cr.begin(), cr.end());
      row(j, k, zk, cr, s, nexact);
    }
  }

 private:
  /// Row (j, k) from its sorted crossings.
  void row(int64_t j, int64_t k, double zk, const std::vector<Crossing>& cr, RowScratch& s, uint64_t& nexact) const {
    const int64_t nx = g_.nx;
    const bool winding = o_.sign == SignRule::Winding;
    const double yj = o_.origin.y + double(j) * o_.spacing.y;
    s.near.clear();
    const double tail = winding ? nearCaps(caps_, yj, zk, s.near) : 0.0;
    if (winding && !s.near.empty()) s.chunkG.assign(size_t((nx + kChunk - 1) / kChunk + (nx + 1) / 2), -1.0);
    const double x0 = o_.origin.x, hx = o_.spacing.x, eps_on = 1e-9 * o_.spacing.x;
    auto xAt = [&](int64_t i) { return x0 + double(i) * hx; };
    s.ranges.clear();
    if (winding) capRanges(s.near, tail, nx, x0, hx, s.ranges);
    RowWalk walk(caps_, rim_, o_, g_, yj, zk, s.chunkG);
    int8_t* srow = &S_[g_.lin(0, j, k)];
    size_t c = 0, ri = 0;
    int parity = 0, wind = 0, wind_mesh = 0;
    int64_t i = 0;
    while (i < nx) {
      while (ri < s.ranges.size() && s.ranges[ri].second < i) ++ri;
      const bool in_range = ri < s.ranges.size() && s.ranges[ri].first <= i;
      const double xi = xAt(i);
      for (; c < cr.size() && cr[c].x < xi - eps_on; ++c) {
        if (!cr[c].cap) {
          parity ^= 1;
          wind_mesh += cr[c].step;
        }
        wind += cr[c].step;
      }
      bool on = false;
      for (size_t d = c; d < cr.size() && cr[d].x <= xi + eps_on; ++d)
        if (!cr[d].cap) on = true;
      if (on) {
        srow[i++] = 0;
        walk.stop();
        continue;
      }
      if (!in_range) {
        // Voxels i .. iend-1 lie before the next crossing's window and the next range: same state.
        int64_t iend = ri < s.ranges.size() ? s.ranges[ri].first : nx;
        if (c < cr.size()) {
          const double thr = cr[c].x - eps_on;
          int64_t ic = std::clamp<int64_t>(int64_t(std::ceil((thr - x0) / hx)), i + 1, nx);
          while (ic > i + 1 && !(xAt(ic - 1) < thr)) --ic;
          while (ic < nx && xAt(ic) < thr) ++ic;
          iend = std::min(iend, ic);
        }
        const bool inside = o_.sign == SignRule::Parity ? parity != 0 : wind != 0;
        std::memset(srow + i, inside ? 1 : -1, size_t(iend - i));
        walk.stop();
        i = iend;
        continue;
      }
      double bnd = tail;
      for (const auto& nc : s.near) {
        const double dx = xi - nc.ax;
        bnd += nc.m * capBoundTerm(nc.r, dx * dx + nc.dyz2);
      }
      // |w_M| = |w_M' - w_C| >= 1/2 (either orientation of the mesh counts as inside).
      if (bnd >= 0.25 && W_ && std::abs(wind) < 100) {  // decided later, block by block
        srow[i] = kWindingPending;
        W_[g_.lin(i, j, k)] = int8_t(wind);
        walk.stop();
        ++i;
        continue;
      }
      bool inside;
      if (bnd >= 0.25) {
        inside = walk.inside(i, j, k, wind, wind_mesh, nexact);
      } else {
        inside = wind != 0;
        walk.stop();
      }
      srow[i++] = inside ? 1 : -1;
    }
  }

  const VoxeliseOptions& o_;
  const Grid& g_;
  const BoundaryCaps& caps_;
  const ScanLists& lists_;
  const RimBound& rim_;
  int8_t* const S_;
  int8_t* const W_;  ///< closed-chain winding numbers of pending voxels (block decision), or null
};

}  // namespace

std::unique_ptr<int8_t[]> stateField(const Mesh& mesh, const VoxeliseOptions& o, const Grid& g, VoxeliseStats& st) {
  BoundaryCaps caps;
  if (o.sign == SignRule::Winding) {
    caps = makeBoundaryCaps(mesh);
    st.boundary_edges = caps.boundary_edges;
    st.cap_triangles = caps.cap_triangles;
  }
  const ScanLists lists = scanLists(mesh, caps, o, g.nz);
  const RimBound rim(caps);
  // Every voxel is written by the row scan (no serial initialisation; the pages are first
  // touched by the threads that fill them).
  std::unique_ptr<int8_t[]> S(new int8_t[g.nvox]);
  // Blocks: the voxels near a cap wait for decideWindingBlocks with their closed-chain winding.
  const bool blocks = o.sign == SignRule::Winding && o.winding_blocks && !caps.components.empty();
  std::unique_ptr<int8_t[]> W(blocks ? new int8_t[g.nvox] : nullptr);
  const StateScan scan(o, g, caps, lists, rim, S.get(), W.get());
  tbb::combinable<uint64_t> c_cross, c_exactw;
  tbb::enumerable_thread_specific<RowScratch> scratch;
  ProgressTask state_progress("state", uint64_t(g.nz));
  tbb::parallel_for(tbb::blocked_range<int64_t>(0, g.nz, 1), [&](const tbb::blocked_range<int64_t>& kr) {
    RowScratch& s = scratch.local();
    for (int64_t k = kr.begin(); k != kr.end(); ++k) {
      checkCancelled();
      state_progress.tick();
      uint64_t ncross = 0, nexact = 0;
      scan.slice(k, s, ncross, nexact);
      c_cross.local() += ncross;
      c_exactw.local() += nexact;
    }
  });
  st.crossings = c_cross.combine(std::plus<uint64_t>());
  st.exact_winding_voxels = c_exactw.combine(std::plus<uint64_t>());
  if (blocks) {
    const WindingBlockCounters wb =
        decideWindingBlocks(caps, rim, {g.nx, g.ny, g.nz, o.origin, o.spacing, S.get(), W.get()});
    st.exact_winding_voxels += wb.exact_voxels;
    st.winding_block_evaluations = wb.block_evaluations;
    st.winding_block_voxels = wb.block_voxels;
    st.winding_blocks_accepted = wb.accepted;
  }
  return S;
}

}  // namespace voxlab::voxelise::voxelise_internal
