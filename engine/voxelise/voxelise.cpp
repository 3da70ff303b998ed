// Mesh voxelisation (thesis §5.4–5.6): scan-converted state field, eq. 5.4 narrow band,
// point–triangle distances with plane culling, naive and dense modes. See voxelise.h.
#include "voxelise/voxelise.h"

#include <tbb/blocked_range.h>
#include <tbb/combinable.h>
#include <tbb/enumerable_thread_specific.h>
#include <tbb/parallel_for.h>

#include "core/cancel.h"
#include "core/progress.h"
#include <tbb/parallel_invoke.h>

#include <algorithm>
#include <atomic>
#include <cmath>
#include <cstring>
#include <limits>
#include <memory>
#include <string>

#include "core/error.h"
#include "core/stage.h"  // Timer
#include "voxelise/closest_packet.h"
#include "voxelise/winding.h"

namespace voxlab::voxelise {

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

struct P2 {
  double y, z;
};
inline double orient(P2 a, P2 b, P2 p) { return (b.y - a.y) * (p.z - a.z) - (b.z - a.z) * (p.y - a.y); }
inline bool lexLess(P2 a, P2 b) { return a.y < b.y || (a.y == b.y && a.z < b.z); }
/// Edge function evaluated in a canonical vertex order, so that it is exactly antisymmetric
/// (E(a, b, p) == −E(b, a, p) bit for bit): a shared edge is judged identically by both triangles.
inline double edgeFn(P2 a, P2 b, P2 p) { return lexLess(a, b) ? orient(a, b, p) : -orient(b, a, p); }
/// Tie rule for a point exactly on an edge: the triangle whose oriented edge u -> v points up
/// (or left when horizontal) owns it, so of two triangles across an edge exactly one counts it.
inline bool owns(P2 u, P2 v) {
  const double dz = v.z - u.z, dy = v.y - u.y;
  return dz > 0 || (dz == 0 && dy < 0);
}

/// A triangle projected on the yz plane for the row scan conversion.
struct ScanTri {
  P2 v[3];
  bool own[3];      // owns its edge i -> i+1 when the point is exactly on it
  double sigma[3];  // +-1: interior side of edge i
  Vec3 a, n;        // plane (ccw normal)
  int step;         // winding change when the row passes it going +x
  bool cap;
  int64_t j0, j1, k0, k1;
};

struct Crossing {
  double x;
  uint32_t tri;
  int step;
  bool cap;
  bool operator<(const Crossing& o) const { return x < o.x || (x == o.x && tri < o.tri); }
};

bool makeScanTri(const Vec3& a, const Vec3& b, const Vec3& c, bool cap, const VoxeliseOptions& o, ScanTri& t) {
  const Vec3 p[3] = {a, b, c};
  for (int i = 0; i < 3; ++i) t.v[i] = {p[i].y, p[i].z};
  for (int i = 0; i < 3; ++i) {
    const double e = edgeFn(t.v[i], t.v[(i + 1) % 3], t.v[(i + 2) % 3]);
    if (e == 0) return false;  // edge-on in projection: no row crosses it transversally
    t.sigma[i] = e > 0 ? 1.0 : -1.0;
  }
  if (t.sigma[0] != t.sigma[1] || t.sigma[1] != t.sigma[2]) return false;  // numerically degenerate
  for (int i = 0; i < 3; ++i) {
    P2 u = t.v[i], w = t.v[(i + 1) % 3];
    if (t.sigma[i] < 0) std::swap(u, w);
    t.own[i] = owns(u, w);
  }
  t.a = a;
  t.n = cross(b - a, c - a);
  if (t.n.x == 0) return false;
  // Moving +x through a face whose ccw (outward) normal has n.x < 0 enters the solid.
  t.step = t.n.x < 0 ? 1 : -1;
  t.cap = cap;
  const double ymin = std::min({a.y, b.y, c.y}), ymax = std::max({a.y, b.y, c.y});
  const double zmin = std::min({a.z, b.z, c.z}), zmax = std::max({a.z, b.z, c.z});
  t.j0 = std::max<int64_t>(0, int64_t(std::ceil((ymin - o.origin.y) / o.spacing.y)) - 1);
  t.j1 = std::min<int64_t>(o.dims[1] - 1, int64_t(std::floor((ymax - o.origin.y) / o.spacing.y)) + 1);
  t.k0 = std::max<int64_t>(0, int64_t(std::ceil((zmin - o.origin.z) / o.spacing.z)) - 1);
  t.k1 = std::min<int64_t>(o.dims[2] - 1, int64_t(std::floor((zmax - o.origin.z) / o.spacing.z)) + 1);
  return t.j0 <= t.j1 && t.k0 <= t.k1;
}

inline bool covers(const ScanTri& t, P2 p) {
  for (int i = 0; i < 3; ++i) {
    const double e = t.sigma[i] * edgeFn(t.v[i], t.v[(i + 1) % 3], p);
    if (e < 0 || (e == 0 && !t.own[i])) return false;
  }
  return true;
}

}  // namespace

void cubicGridForMesh(const Mesh& mesh, int64_t n, double padding, VoxeliseOptions& opt) {
  if (mesh.empty()) throw InputError("voxelise: the mesh has no triangles");
  if (n < 4) throw InputError("voxelise: resolution must be at least 4");
  const auto [lo, hi] = mesh.bounds();
  const Vec3 ext = hi - lo;
  const double longest = std::max({ext.x, ext.y, ext.z});
  const double span = double(n - 1) - 2 * padding;
  if (!(span > 0)) throw InputError("voxelise: padding leaves no voxels for the mesh");
  const double h = longest > 0 ? longest / span : 1.0;
  const Vec3 centre = (lo + hi) * 0.5;
  opt.dims = {n, n, n};
  opt.spacing = {h, h, h};
  opt.origin = centre - Vec3(h, h, h) * (double(n - 1) / 2);
}

VoxeliseResult voxeliseMesh(const Mesh& mesh, const VoxeliseOptions& o) {
  if (mesh.empty()) throw InputError("voxelise: the mesh has no triangles (empty mesh)");
  const int64_t nx = o.dims[0], ny = o.dims[1], nz = o.dims[2];
  if (nx < 1 || ny < 1 || nz < 1) throw InputError("voxelise: grid dimensions must be positive");
  if (!(o.spacing.x > 0 && o.spacing.y > 0 && o.spacing.z > 0)) throw InputError("voxelise: spacing must be positive");
  for (float v : mesh.positions)
    if (!std::isfinite(v)) throw InputError("voxelise: the mesh has non-finite vertex coordinates");
  const size_t nvox = size_t(checkedVolumeBytes(nx, ny, nz, sizeof(float), "voxelise") / int64_t(sizeof(float)));
  VoxeliseResult res;
  VoxeliseStats& st = res.stats;
  st.triangles = mesh.numTriangles();
  st.voxels = nvox;
  auto lin = [&](int64_t i, int64_t j, int64_t k) { return size_t((k * ny + j) * nx + i); };
  auto pos = [&](int64_t i, int64_t j, int64_t k) {
    return Vec3(o.origin.x + double(i) * o.spacing.x, o.origin.y + double(j) * o.spacing.y,
                o.origin.z + double(k) * o.spacing.z);
  };

  // ---- 1. State field by scan conversion along x rows (eq. 5.2) ----
  Timer timer;
  BoundaryCaps caps;
  if (o.sign == SignRule::Winding) {
    caps = makeBoundaryCaps(mesh);
    st.boundary_edges = caps.boundary_edges;
    st.cap_triangles = caps.cap_triangles;
  }
  std::vector<ScanTri> scan;
  scan.reserve(mesh.numTriangles() + caps.cap_triangles);
  {
    ScanTri t;
    for (size_t f = 0; f < mesh.numTriangles(); ++f)
      if (makeScanTri(mesh.vertex(mesh.triangles[3 * f]), mesh.vertex(mesh.triangles[3 * f + 1]),
                      mesh.vertex(mesh.triangles[3 * f + 2]), false, o, t))
        scan.push_back(t);
    for (const auto& c : caps.components)
      for (const auto& tri : c.triangles)
        if (makeScanTri(tri[0], tri[1], tri[2], true, o, t)) scan.push_back(t);
  }
  // Triangles per z row (CSR), in triangle order: deterministic.
  std::vector<uint32_t> kstart(size_t(nz) + 1, 0);
  for (const auto& t : scan)
    for (int64_t k = t.k0; k <= t.k1; ++k) ++kstart[size_t(k) + 1];
  for (int64_t k = 0; k < nz; ++k) kstart[size_t(k) + 1] += kstart[size_t(k)];
  std::vector<uint32_t> klist(kstart.back());
  {
    std::vector<uint32_t> fill(kstart.begin(), kstart.end() - 1);
    for (uint32_t ti = 0; ti < scan.size(); ++ti)
      for (int64_t k = scan[ti].k0; k <= scan[ti].k1; ++k) klist[fill[size_t(k)]++] = ti;
  }
  // The rim for the gradient bound of the walk below (RimBound, winding.h).
  const RimBound rim(caps);
  // The state field: every voxel is written by the row scan below (no serial initialisation; the
  // pages are first touched by the threads that fill them).
  std::unique_ptr<int8_t[]> S_buf(new int8_t[nvox]);
  int8_t* const S = S_buf.get();
  // Blocks: the voxels near a cap wait for decideWindingBlocks with their closed-chain winding.
  const bool blocks = o.sign == SignRule::Winding && o.winding_blocks && !caps.components.empty();
  std::unique_ptr<int8_t[]> W_buf(blocks ? new int8_t[nvox] : nullptr);
  int8_t* const W = W_buf.get();
  tbb::combinable<uint64_t> c_cross, c_exactw;
  tbb::enumerable_thread_specific<std::vector<std::vector<Crossing>>> rows_tls;
  tbb::enumerable_thread_specific<std::vector<double>> chunk_tls;
  tbb::enumerable_thread_specific<std::vector<std::pair<int64_t, int64_t>>> ranges_tls;
  constexpr int64_t kChunk = 8;  // voxels per x chunk of the gradient bound
  const int64_t nchunks = (nx + kChunk - 1) / kChunk;
  const double eps_on = 1e-9 * o.spacing.x;
  ProgressTask state_progress("state", uint64_t(nz));
  tbb::parallel_for(tbb::blocked_range<int64_t>(0, nz, 1), [&](const tbb::blocked_range<int64_t>& kr) {
    auto& rows = rows_tls.local();
    rows.resize(size_t(ny));
    for (int64_t k = kr.begin(); k != kr.end(); ++k) {
      checkCancelled();
      state_progress.tick();
      for (auto& r : rows) r.clear();
      const double zk = o.origin.z + double(k) * o.spacing.z;
      for (uint32_t q = kstart[size_t(k)]; q < kstart[size_t(k) + 1]; ++q) {
        const ScanTri& t = scan[klist[q]];
        for (int64_t j = t.j0; j <= t.j1; ++j) {
          const P2 p{o.origin.y + double(j) * o.spacing.y, zk};
          if (!covers(t, p)) continue;
          const double x = t.a.x - (t.n.y * (p.y - t.a.y) + t.n.z * (p.z - t.a.z)) / t.n.x;
          rows[size_t(j)].push_back({x, klist[q], t.step, t.cap});
        }
      }
      uint64_t ncross = 0, nexact = 0;
      for (int64_t j = 0; j < ny; ++j) {
        auto& cr = rows[size_t(j)];
        ncross += cr.size();
        std::sort(cr.begin(), cr.end());
        // Caps near this row: their bound on |w_C| is summed per voxel; the others add at
        // most capBoundTerm(r, (8r)^2) each (a constant tail).
        struct NearCap { double ax, dyz2, r; int m; };
        std::vector<NearCap> near;
        double tail = 0;
        if (o.sign == SignRule::Winding)
          for (const auto& cc : caps.components) {
            const double dy = o.origin.y + double(j) * o.spacing.y - cc.apex.y, dz = zk - cc.apex.z;
            const double dyz2 = dy * dy + dz * dz;
            if (dyz2 < 64 * cc.radius * cc.radius) near.push_back({cc.apex.x, dyz2, cc.radius, cc.multiplicity});
            else tail += cc.multiplicity * capBoundTerm(cc.radius, dyz2);
          }
        size_t c = 0;
        int parity = 0, wind = 0, wind_mesh = 0;
        int8_t* srow = &S[lin(0, j, k)];
        // The walk near the caps. Off the mesh, w_M − (crossings of M so far) is smooth except at
        // the rim ∂M, and by Biot–Savart |∇w_M(p)| <= Σ_e len_e / (4π dist(p, e)²) over the rim
        // edges. So after one exact evaluation w0 at voxel i0, w_M(i) lies within `slack` (the
        // summed bound over the steps since i0) of est = w0 + (mesh crossings since i0), and the
        // decision |w_M| >= 1/2 needs no new evaluation while that interval excludes ±1/2. The
        // bound per step comes from chunks of kChunk voxels: Σ_e len_e / (dist(chunk centre, e) −
        // half chunk)², far components by their ball.
        bool walking = false;
        double est = 0, slack = 0;
        int wind_mesh0 = 0;
        std::vector<double>& chunkG = chunk_tls.local();
        const bool any_near = o.sign == SignRule::Winding && !near.empty();
        if (any_near) chunkG.assign(size_t(nchunks + (nx + 1) / 2), -1.0);
        const double yj = o.origin.y + double(j) * o.spacing.y;
        // Bound on |∇w_M| over voxels i0..i1 of this row (cached per span).
        auto spanBound = [&](double& g, int64_t i0, int64_t i1) {
          if (g >= 0) return g;
          const double half = 0.5 * double(i1 - i0) * o.spacing.x;
          const Vec3 mid(o.origin.x + 0.5 * double(i0 + i1) * o.spacing.x, yj, zk);
          g = rim.gradient(mid, half);
          return g;
        };
        // The bound for the step from voxel s - 1 to s: the chunks of kChunk voxels holding both,
        // refined to pairs of voxels where that is large (near a rim).
        auto stepBound = [&](int64_t s) {
          auto chunk = [&](int64_t ch) {
            return spanBound(chunkG[size_t(ch)], ch * kChunk, std::min(nx - 1, ch * kChunk + kChunk - 1));
          };
          const double coarse = std::max(chunk((s - 1) / kChunk), chunk(s / kChunk));
          if (coarse * o.spacing.x < 0.01) return coarse;
          auto pair = [&](int64_t q) {
            return spanBound(chunkG[size_t(nchunks + q)], 2 * q, std::min(nx - 1, 2 * q + 1));
          };
          return std::min(coarse, std::max(pair((s - 1) / 2), pair(s / 2)));
        };
        // Where along the row a cap can matter (its bound term may reach its share of 1/4 − tail):
        // voxel ranges, widened by a voxel. Elsewhere |w_C| < 1/4, the sign is wind != 0 and the
        // state is constant between crossings, so the row is filled span by span there (the
        // same predicates as the voxel loop, evaluated at the span ends only).
        const double x0 = o.origin.x, hx = o.spacing.x;
        auto xAt = [&](int64_t i) { return x0 + double(i) * hx; };
        std::vector<std::pair<int64_t, int64_t>>& ranges = ranges_tls.local();
        ranges.clear();
        if (o.sign == SignRule::Winding && tail >= 0.25) {
          ranges.push_back({0, nx - 1});
        } else if (o.sign == SignRule::Winding && !near.empty()) {
          const double share = (0.25 - tail) / double(near.size());
          for (const auto& nc : near) {
            const double e = share / nc.m;
            const double D2 = e >= 0.5 ? nc.r * nc.r : nc.r * nc.r / (1 - (1 - 2 * e) * (1 - 2 * e));
            if (D2 <= nc.dyz2) continue;
            const double w = std::sqrt(D2 - nc.dyz2);
            const int64_t lo = std::max<int64_t>(0, int64_t(std::floor((nc.ax - w - x0) / hx)) - 1);
            const int64_t hi = std::min<int64_t>(nx - 1, int64_t(std::ceil((nc.ax + w - x0) / hx)) + 1);
            if (lo <= hi) ranges.push_back({lo, hi});
          }
          std::sort(ranges.begin(), ranges.end());
          size_t m = 0;
          for (size_t q = 0; q < ranges.size(); ++q) {
            if (m > 0 && ranges[q].first <= ranges[m - 1].second + 1)
              ranges[m - 1].second = std::max(ranges[m - 1].second, ranges[q].second);
            else
              ranges[m++] = ranges[q];
          }
          ranges.resize(m);
        }
        size_t ri = 0;
        int64_t i = 0;
        while (i < nx) {
          while (ri < ranges.size() && ranges[ri].second < i) ++ri;
          const bool in_range = ri < ranges.size() && ranges[ri].first <= i;
          const double xi = xAt(i);
          while (c < cr.size() && cr[c].x < xi - eps_on) {
            if (!cr[c].cap) {
              parity ^= 1;
              wind_mesh += cr[c].step;
            }
            wind += cr[c].step;
            ++c;
          }
          bool on = false;
          for (size_t d = c; d < cr.size() && cr[d].x <= xi + eps_on; ++d)
            if (!cr[d].cap) on = true;
          if (on) {
            srow[i++] = 0;
            walking = false;
            continue;
          }
          if (!in_range) {
            // Voxels i .. iend-1 lie before the next crossing's window and the next range: same state.
            int64_t iend = ri < ranges.size() ? ranges[ri].first : nx;
            if (c < cr.size()) {
              const double thr = cr[c].x - eps_on;
              int64_t ic = std::clamp<int64_t>(int64_t(std::ceil((thr - x0) / hx)), i + 1, nx);
              while (ic > i + 1 && !(xAt(ic - 1) < thr)) --ic;
              while (ic < nx && xAt(ic) < thr) ++ic;
              iend = std::min(iend, ic);
            }
            const bool inside = o.sign == SignRule::Parity ? parity != 0 : wind != 0;
            std::memset(srow + i, inside ? 1 : -1, size_t(iend - i));
            walking = false;
            i = iend;
            continue;
          }
          bool inside;
          double bnd = tail;
          for (const auto& nc : near) {
            const double dx = xi - nc.ax;
            bnd += nc.m * capBoundTerm(nc.r, dx * dx + nc.dyz2);
          }
          // |w_M| = |w_M' - w_C| >= 1/2 (either orientation of the mesh counts as inside).
          if (bnd >= 0.25 && blocks && std::abs(wind) < 100) {
            srow[i] = kWindingPending;
            W[lin(i, j, k)] = int8_t(wind);
            walking = false;
            ++i;
            continue;
          }
          if (bnd >= 0.25) {
            bool decided = false;
            if (walking && o.winding_walk) {
              slack += stepBound(i) * o.spacing.x;
              const double w = std::fabs(est + double(wind_mesh - wind_mesh0));
              if (w - slack > 0.5 + 1e-9) { inside = true; decided = true; }
              else if (w + slack < 0.5 - 1e-9) { inside = false; decided = true; }
            }
            if (!decided) {
              // Exact over the components that matter here; the others only if the decision is close.
              est = capDecisiveWinding(caps, pos(i, j, k), wind, slack);
              inside = std::fabs(est) >= 0.5;
              walking = true;
              wind_mesh0 = wind_mesh;
              ++nexact;
            }
          } else {
            inside = wind != 0;
            walking = false;
          }
          srow[i++] = inside ? 1 : -1;
        }
      }
      c_cross.local() += ncross;
      c_exactw.local() += nexact;
    }
  });
  st.crossings = c_cross.combine(std::plus<uint64_t>());
  st.exact_winding_voxels = c_exactw.combine(std::plus<uint64_t>());
  if (blocks) {
    const WindingBlockCounters wb = decideWindingBlocks(caps, {nx, ny, nz, o.origin, o.spacing, S, W});
    st.exact_winding_voxels += wb.exact_voxels;
    st.winding_block_evaluations = wb.block_evaluations;
    st.winding_block_voxels = wb.block_voxels;
    st.winding_blocks_accepted = wb.accepted;
  }
  st.state_ms = timer.ms();

  // ---- 2. The voxels that need a distance (eq. 5.4) ----
  // A voxel is "full" when its 27 neighbours (itself included; voxels outside the grid count as
  // exterior, -1) all have the same non-zero state; it needs its distance unless it is on the
  // surface or it and its 6 neighbours are all full (neighbours outside the grid count as full).
  // The 27-neighbour sums are separable (x, then y, then z); they are streamed slab by slab over
  // chunks of z with halos, so nothing but the state field is ever held as a whole volume.
  timer.reset();
  std::vector<uint32_t> band;
  if (o.band == BandMode::All) {
    band.resize(nvox);
    for (size_t v = 0; v < nvox; ++v) band[v] = uint32_t(v);
  } else {
    const size_t NX0 = size_t(nx), SL0 = size_t(nx * ny);
    const std::vector<int8_t> m3(NX0, -3);
    const std::vector<uint8_t> ones(SL0, 1);
    const std::vector<int8_t> m9(SL0, -9);
    constexpr int64_t kZ = 8;  // slabs per task
    const int64_t ntask = (nz + kZ - 1) / kZ;
    std::vector<std::vector<uint32_t>> per_task(static_cast<size_t>(ntask));
    struct Slabs { std::vector<int8_t> A, B; std::vector<uint8_t> F, N; };
    tbb::enumerable_thread_specific<Slabs> slabs_tls;
    tbb::parallel_for(int64_t(0), ntask, [&](int64_t task) {
      // Local copies: byte stores may alias anything the lambda reaches by reference.
      const size_t NX = NX0, SL = SL0;
      const int64_t k0 = task * kZ, k1 = std::min(nz, k0 + kZ);
      const int64_t kb0 = std::max<int64_t>(0, k0 - 2), kb1 = std::min(nz, k1 + 2);  // B slabs
      const int64_t kf0 = std::max<int64_t>(0, k0 - 1), kf1 = std::min(nz, k1 + 1);  // full slabs
      Slabs& sl = slabs_tls.local();
      sl.A.resize(SL);
      sl.B.resize(SL * size_t(kb1 - kb0));
      sl.F.resize(SL * size_t(kf1 - kf0));
      sl.N.resize(NX);
      for (int64_t k = kb0; k < kb1; ++k) {
        int8_t* const a = sl.A.data();
        for (int64_t j = 0; j < ny; ++j) {  // x sums, exterior beyond the ends
          const int8_t* __restrict s = &S[lin(0, j, k)];
          int8_t* __restrict ar = a + size_t(j) * NX;
          if (NX == 1) { ar[0] = int8_t(s[0] - 2); continue; }
          ar[0] = int8_t(s[0] + s[1] - 1);
          for (size_t i = 1; i + 1 < NX; ++i) ar[i] = int8_t(s[i - 1] + s[i] + s[i + 1]);
          ar[NX - 1] = int8_t(s[NX - 2] + s[NX - 1] - 1);
        }
        int8_t* bs = sl.B.data() + SL * size_t(k - kb0);
        for (int64_t j = 0; j < ny; ++j) {  // y sums
          const int8_t* __restrict r0 = j > 0 ? a + size_t(j - 1) * NX : m3.data();
          const int8_t* __restrict r1 = a + size_t(j) * NX;
          const int8_t* __restrict r2 = j + 1 < ny ? a + size_t(j + 1) * NX : m3.data();
          int8_t* __restrict br = bs + size_t(j) * NX;
          for (size_t i = 0; i < NX; ++i) br[i] = int8_t(r0[i] + r1[i] + r2[i]);
        }
      }
      for (int64_t k = kf0; k < kf1; ++k) {  // z sums -> full
        const int8_t* __restrict b1 = sl.B.data() + SL * size_t(k - kb0);
        const int8_t* __restrict b0 = k > 0 ? b1 - SL : m9.data();
        const int8_t* __restrict b2 = k + 1 < nz ? b1 + SL : m9.data();
        uint8_t* __restrict f = sl.F.data() + SL * size_t(k - kf0);
        for (size_t v = 0; v < SL; ++v) {
          const int8_t t = int8_t(b0[v] + b1[v] + b2[v]);
          f[v] = uint8_t((t == 27) | (t == -27));
        }
      }
      auto& out = per_task[size_t(task)];
      for (int64_t k = k0; k < k1; ++k) {
        const uint8_t* f = sl.F.data() + SL * size_t(k - kf0);
        const uint8_t* fzm = k > 0 ? f - SL : ones.data();
        const uint8_t* fzp = k + 1 < nz ? f + SL : ones.data();
        for (int64_t j = 0; j < ny; ++j) {
          const size_t r = size_t(j) * NX;
          const uint8_t* __restrict fr = f + r;
          const uint8_t* __restrict fym = j > 0 ? fr - NX : ones.data();
          const uint8_t* __restrict fyp = j + 1 < ny ? fr + NX : ones.data();
          const int8_t* __restrict s = &S[lin(0, j, k)];
          const uint32_t v0 = uint32_t(lin(0, j, k));
          // need = on-surface-free and not (full here and at the 6 neighbours); branch-free over
          // the row so it vectorises, then the row is skipped when nothing is needed.
          uint8_t* __restrict nd = sl.N.data();
          const uint8_t* __restrict fz0 = fzm + r;
          const uint8_t* __restrict fz1 = fzp + r;
          auto needAt = [&](size_t i, uint8_t fxm, uint8_t fxp) {
            const uint8_t all = fr[i] & fxm & fxp & fym[i] & fyp[i] & fz0[i] & fz1[i];
            return uint8_t((s[i] != 0) & (all ^ 1));
          };
          uint8_t anyn = 0;
          if (NX == 1) {
            nd[0] = needAt(0, 1, 1);
            anyn = nd[0];
          } else {
            nd[0] = needAt(0, 1, fr[1]);
            nd[NX - 1] = needAt(NX - 1, fr[NX - 2], 1);
            anyn = nd[0] | nd[NX - 1];
            for (size_t i = 1; i + 1 < NX; ++i) {
              const uint8_t all = fr[i] & fr[i - 1] & fr[i + 1] & fym[i] & fyp[i] & fz0[i] & fz1[i];
              const uint8_t n = uint8_t((s[i] != 0) & (all ^ 1));
              nd[i] = n;
              anyn |= n;
            }
          }
          if (!anyn) continue;
          for (size_t i = 0; i < NX; ++i)
            if (nd[i]) out.push_back(v0 + uint32_t(i));
        }
      }
    });
    size_t total = 0;
    for (auto& p : per_task) total += p.size();
    band.reserve(total);
    for (auto& p : per_task) band.insert(band.end(), p.begin(), p.end());
  }
  st.band_voxels = band.size();
  st.band_ms = timer.ms();

  // ---- 3. Distances of the band voxels ----
  timer.reset();
  std::vector<PreparedTriangle> tris(mesh.numTriangles());
  tbb::parallel_for(size_t(0), tris.size(), [&](size_t f) {
    tris[f] = PreparedTriangle::make(mesh.vertex(mesh.triangles[3 * f]), mesh.vertex(mesh.triangles[3 * f + 1]),
                                     mesh.vertex(mesh.triangles[3 * f + 2]));
  });
  for (const auto& t : tris) st.degenerate_triangles += t.degenerate;
  const double hmax = std::max({o.spacing.x, o.spacing.y, o.spacing.z});
  const double hmin = std::min({o.spacing.x, o.spacing.y, o.spacing.z});
  const double R = o.cull_voxels * hmax;
  // Bricks of 4^3 voxels listing the triangles whose box grown by R meets them.
  constexpr int64_t kB = 4;
  const int64_t bx = (nx + kB - 1) / kB, by = (ny + kB - 1) / kB, bz = (nz + kB - 1) / kB;
  std::vector<uint32_t> bstart, blist;
  if (o.candidates == Candidates::Binned) {
    std::vector<std::array<int64_t, 6>> rng(tris.size());
    auto brick = [&](double w, double org, double h, int64_t nb) {
      return std::clamp<int64_t>(int64_t(std::floor((w - org) / h)) / kB, 0, nb - 1);
    };
    std::vector<uint8_t> valid(tris.size(), 1);
    for (size_t f = 0; f < tris.size(); ++f) {
      const auto& t = tris[f];
      const Vec3 lo = vmin(vmin(t.p1, t.p2), t.p3) - Vec3(R, R, R), hi = vmax(vmax(t.p1, t.p2), t.p3) + Vec3(R, R, R);
      const Vec3 gmax = pos(nx - 1, ny - 1, nz - 1);
      if (hi.x < o.origin.x || hi.y < o.origin.y || hi.z < o.origin.z || lo.x > gmax.x || lo.y > gmax.y ||
          lo.z > gmax.z) {
        valid[f] = 0;
        continue;
      }
      // Voxel i lies in brick i / kB; the box covers voxels ceil((lo-org)/h) .. floor((hi-org)/h).
      rng[f] = {brick(lo.x, o.origin.x, o.spacing.x, bx), brick(hi.x, o.origin.x, o.spacing.x, bx),
                brick(lo.y, o.origin.y, o.spacing.y, by), brick(hi.y, o.origin.y, o.spacing.y, by),
                brick(lo.z, o.origin.z, o.spacing.z, bz), brick(hi.z, o.origin.z, o.spacing.z, bz)};
    }
    bstart.assign(size_t(bx * by * bz) + 1, 0);
    for (size_t f = 0; f < tris.size(); ++f)
      if (valid[f])
        for (int64_t c = rng[f][4]; c <= rng[f][5]; ++c)
          for (int64_t b = rng[f][2]; b <= rng[f][3]; ++b)
            for (int64_t a = rng[f][0]; a <= rng[f][1]; ++a) ++bstart[size_t((c * by + b) * bx + a) + 1];
    for (size_t q = 1; q < bstart.size(); ++q) bstart[q] += bstart[q - 1];
    blist.resize(bstart.back());
    std::vector<uint32_t> fill(bstart.begin(), bstart.end() - 1);
    for (size_t f = 0; f < tris.size(); ++f)
      if (valid[f])
        for (int64_t c = rng[f][4]; c <= rng[f][5]; ++c)
          for (int64_t b = rng[f][2]; b <= rng[f][3]; ++b)
            for (int64_t a = rng[f][0]; a <= rng[f][1]; ++a) blist[fill[size_t((c * by + b) * bx + a)]++] = uint32_t(f);
  }
  std::vector<float> dist(band.size());
  tbb::combinable<uint64_t> c_dc, c_cp, c_fb;
  tbb::combinable<std::vector<uint32_t>> deferred;
  const DistanceMethod method = o.method;
  const bool cull = o.cull;
  // Binned: the bounding spheres in brick-list order, so the lower-bound test streams through
  // 32 bytes per candidate instead of gathering whole prepared triangles.
  struct Sphere { double x, y, z, r; };
  std::vector<Sphere> bsph(blist.size());
  tbb::parallel_for(size_t(0), blist.size(), [&](size_t q) {
    const PreparedTriangle& T = tris[blist[q]];
    bsph[q] = {T.centre.x, T.centre.y, T.centre.z, T.radius};
  });
  // Fixed blocks of band voxels (not the scheduler's chunks): the seed below carries from voxel to
  // voxel within a block, so the counters are the same for any thread count.
  constexpr size_t kBlock = 256;
  const size_t nblocks = (band.size() + kBlock - 1) / kBlock;
  ProgressTask distance_progress("distance", nblocks);
  tbb::parallel_for(size_t(0), nblocks, [&](size_t blk) {
    checkCancelled();
    distance_progress.tick();
    uint64_t dc = 0, cp = 0, fb = 0;
    uint32_t seed = 0xffffffffu;  // binned: the nearest triangle of the previous voxel, tried first
    for (size_t q = blk * kBlock, qe = std::min(band.size(), q + kBlock); q != qe; ++q) {
      const size_t v = band[q];
      const int64_t i = int64_t(v % size_t(nx)), j = int64_t((v / size_t(nx)) % size_t(ny)),
                    k = int64_t(v / size_t(nx * ny));
      const Vec3 p = pos(i, j, k);
      double best = kInf;
      uint32_t best_tri = 0xffffffffu;
      const bool lower_bound = o.candidates == Candidates::Binned;
      // The exact part of one (voxel, triangle) pair; the lower-bound test is done by the caller.
      auto evaluate = [&](const PreparedTriangle& T, uint32_t f, bool use_cull) {
        double d;
        if (T.degenerate) {
          d = T.degenerateDistance(p);
        } else if (method == DistanceMethod::TwoD) {
          const Vec3 dl = p - T.p1;
          const double x = dot(T.ex, dl);  // the rotated x: distance to the plane (§5.5.5)
          if (use_cull && std::fabs(x) > R) return;
          if (lower_bound && std::fabs(x) >= best) return;  // binned: the plane is no nearer than the best
          d = distance2DFromLocal(T, x, dot(T.ey, dl), dot(T.ez, dl));
        } else {
          const double pd = std::fabs(T.planeDistance(p));
          if (use_cull && pd > R) return;
          if (lower_bound && pd >= best) return;  // binned: the plane is no nearer than the best
          d = method == DistanceMethod::ThreeD ? distance3D(T, p) : distanceExact(T, p);
        }
        ++cp;
        if (d < best) {
          best = d;
          best_tri = f;
        }
      };
      auto consider = [&](const PreparedTriangle& T, bool use_cull) {
        ++dc;
        if (lower_bound) {  // binned search: skip triangles whose bounding sphere is no nearer than the best
          const Vec3 dcv = p - T.centre;
          const double lim = best + T.radius;
          if (dot(dcv, dcv) >= lim * lim) return;
        }
        evaluate(T, 0xffffffffu, use_cull);
      };
      if (o.candidates == Candidates::Binned) {
        if (seed != 0xffffffffu) {
          ++dc;
          evaluate(tris[seed], seed, cull);
        }
        const size_t b = size_t(((k / kB) * by + (j / kB)) * bx + (i / kB));
        for (uint32_t q2 = bstart[b]; q2 < bstart[b + 1]; ++q2) {
          ++dc;
          const Sphere& sp = bsph[q2];
          const double dx = p.x - sp.x, dy = p.y - sp.y, dz = p.z - sp.z, lim = best + sp.r;
          if (dx * dx + dy * dy + dz * dz >= lim * lim) continue;
          const uint32_t f = blist[q2];
          if (f != seed) evaluate(tris[f], f, cull);
        }
        seed = best_tri;
      } else {
        for (const auto& T : tris) consider(T, cull);
      }
      // Nothing within the cull radius (a voxel far from the surface, e.g. where the winding
      // number changes across a hole): search every triangle without culling. Exact either way.
      if (best > R && (cull || o.candidates == Candidates::Binned)) {
        ++fb;
        if (o.candidates == Candidates::Binned) {
          deferred.local().push_back(uint32_t(q));  // exact BVH query below
        } else {
          best = kInf;
          for (const auto& T : tris) consider(T, false);
        }
      }
      dist[q] = float(best);
    }
    c_dc.local() += dc;
    c_cp.local() += cp;
    c_fb.local() += fb;
  });
  st.distance_computations = c_dc.combine(std::plus<uint64_t>());
  st.closest_part_computations = c_cp.combine(std::plus<uint64_t>());
  st.fallback_voxels = c_fb.combine(std::plus<uint64_t>());
  {
    // Binned candidates: voxels with nothing within the cull radius get the method's own exact
    // query (the packet BVH of the dense far field), 64 voxels at a time in index order, instead
    // of a scan of every triangle. Not Embree: that is the independent ground truth the metrics
    // measure this voxeliser against.
    std::vector<uint32_t> fb;
    deferred.combine_each([&](const std::vector<uint32_t>& v) { fb.insert(fb.end(), v.begin(), v.end()); });
    if (!fb.empty()) {
      std::sort(fb.begin(), fb.end());
      const ClosestPacketBVH bvh(mesh, 8);
      const size_t packets = (fb.size() + 63) / 64;
      tbb::parallel_for(size_t(0), packets, [&](size_t pk) {
        alignas(64) double X[64], Y[64], Z[64], D[64];
        uint32_t T[64];
        const size_t b = pk * 64, n = std::min<size_t>(64, fb.size() - b);
        for (size_t m = 0; m < n; ++m) {
          const size_t v = band[fb[b + m]];
          const Vec3 p = pos(int64_t(v % size_t(nx)), int64_t((v / size_t(nx)) % size_t(ny)), int64_t(v / size_t(nx * ny)));
          X[m] = p.x;
          Y[m] = p.y;
          Z[m] = p.z;
        }
        ClosestPacketBVH::Counters pc;  // work of a fallback: not a counter of its own
        bvh.query(int(n), X, Y, Z, nullptr, nullptr, 0, D, T, pc);
        for (size_t m = 0; m < n; ++m) dist[fb[b + m]] = float(D[m]);
      });
    }
  }
  st.distance_ms = timer.ms();

  // ---- 4. Assemble the signed volume ----
  // The three outputs are allocated (and zero-filled by std::vector) concurrently.
  tbb::parallel_invoke([&] { res.sdf = Volume<float>(nx, ny, nz, o.spacing, o.origin); },
                       [&] { res.band = Volume<uint8_t>(nx, ny, nz, o.spacing, o.origin); },
                       [&] { res.state = Volume<uint8_t>(nx, ny, nz, o.spacing, o.origin); });
  const float far = float(o.far_voxels * hmin);
  const float sgn_in = o.inside_positive ? 1.f : -1.f;
  float* out = res.sdf.data();
  uint8_t* bandv = res.band.data();
  uint8_t* statev = res.state.data();
  tbb::combinable<uint64_t> c_in, c_on;
  tbb::parallel_for(tbb::blocked_range<size_t>(0, nvox, 1 << 14), [&](const tbb::blocked_range<size_t>& r) {
    uint64_t n_in = 0, n_on = 0;
    const float vin = sgn_in * far, vout = -sgn_in * far;
    // Local restrict pointers: byte stores may otherwise alias the captured pointers.
    const int8_t* __restrict sv = S;
    uint8_t* __restrict stv = statev;
    uint8_t* __restrict bv = bandv;
    float* __restrict ov = out;
    const size_t e = r.end();
    for (size_t v = r.begin(); v != e; ++v) {
      const int s = sv[v];
      stv[v] = uint8_t(s + 1);
      bv[v] = uint8_t(s == 0);
      ov[v] = s > 0 ? vin : (s < 0 ? vout : 0.f);
      n_in += s > 0;
      n_on += s == 0;
    }
    c_in.local() += n_in;
    c_on.local() += n_on;
  });
  st.inside_voxels = c_in.combine(std::plus<uint64_t>());
  st.on_voxels = c_on.combine(std::plus<uint64_t>());
  tbb::parallel_for(size_t(0), band.size(), [&](size_t q) {
    const size_t v = band[q];
    const int s = S[v];
    bandv[v] = 1;
    out[v] = s == 0 ? 0.f : (s > 0 ? sgn_in : -sgn_in) * dist[q];
  });

  // ---- 5. Dense: the exact distance of every other voxel (packet BVH queries) ----
  // Bricks of 4^3 voxels: the far voxels of a brick traverse our own BVH together
  // (closest_packet.h), seeded with the previous brick's nearest triangles. Each voxel gets the
  // exact minimum of one point–triangle function over all triangles, whatever the seeds or the
  // brick's other voxels, so the result does not depend on the thread count. Bricks of one
  // brick row are visited in order by one task: the counters do not depend on it either.
  if (o.band == BandMode::Dense) {
    timer.reset();
    const ClosestPacketBVH bvh(mesh, 8);
    constexpr int64_t kFB = 4;  // far-field bricks: 4^3 = 64 voxels, the packet width
    const int64_t fbx = (nx + kFB - 1) / kFB, fby = (ny + kFB - 1) / kFB, fbz = (nz + kFB - 1) / kFB;
    struct FarCounts { uint64_t voxels = 0, nodes = 0, tests = 0, exact = 0; };
    tbb::combinable<FarCounts> c_far;
    ProgressTask far_progress("far field", uint64_t(fby * fbz));
    tbb::parallel_for(tbb::blocked_range<int64_t>(0, fby * fbz), [&](const tbb::blocked_range<int64_t>& r) {
      checkCancelled();
      far_progress.tick(uint64_t(r.size()));
      FarCounts fc;
      ClosestPacketBVH::Counters pc;
      alignas(64) double X[64], Y[64], Z[64], D[64];
      uint32_t T[64], seeds[8];
      size_t V[64];
      for (int64_t row = r.begin(); row != r.end(); ++row) {
        const int64_t jb = row % fby, kb = row / fby;
        int ns = 0;
        for (int64_t ib = 0; ib < fbx; ++ib) {
          int n = 0;
          for (int64_t k = kb * kFB; k < std::min(nz, (kb + 1) * kFB); ++k)
            for (int64_t j = jb * kFB; j < std::min(ny, (jb + 1) * kFB); ++j)
              for (int64_t i = ib * kFB; i < std::min(nx, (ib + 1) * kFB); ++i) {
                const size_t v = lin(i, j, k);
                if (bandv[v]) continue;
                const Vec3 p = pos(i, j, k);
                X[n] = p.x; Y[n] = p.y; Z[n] = p.z; V[n] = v;
                ++n;
              }
          if (n == 0) continue;
          bvh.query(n, X, Y, Z, nullptr, seeds, ns, D, T, pc);
          ns = 0;
          for (int l = 0; l < n; ++l) {
            out[V[l]] = (S[V[l]] > 0 ? sgn_in : -sgn_in) * float(D[l]);
            if (ns < 8 && std::find(seeds, seeds + ns, T[l]) == seeds + ns) seeds[ns++] = T[l];
          }
          fc.voxels += uint64_t(n);
        }
      }
      FarCounts& all = c_far.local();
      all.voxels += fc.voxels;
      all.nodes += pc.nodes;
      all.tests += pc.tests;
      all.exact += pc.exact;
    });
    c_far.combine_each([&](const FarCounts& fc) {
      st.far_queries += fc.voxels;
      st.far_nodes += fc.nodes;
      st.far_pair_tests += fc.tests;
      st.far_distances += fc.exact;
    });
    st.far_ms = timer.ms();
  }
  return res;
}

}  // namespace voxlab::voxelise
