// The cell tiler every isosurface traversal shares (thesis §2.2.3, §2.6): case lookup, ambiguous
// faces, one vertex per transverse grid edge, triangles. Only the order in which cells reach it
// differs: brute force slab by slab, or the cells set in a CellMask in z, y, x order. Internal
// header: include it only from engine/isosurface/*.cpp.
#pragma once

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <limits>
#include <type_traits>
#include <utility>
#include <vector>

#include "core/error.h"
#include "core/mesh.h"
#include "core/volume.h"
#include "isosurface/cell_grid.h"
#include "isosurface/marching_cubes.h"
#include "isosurface/mc33.h"
#include "isosurface/mc_subcases.h"
#include "isosurface/mc_tables.h"

namespace voxlab::isosurface::detail {

inline constexpr uint32_t kNoVertex = std::numeric_limits<uint32_t>::max();

/// Key of a vertex on an x or y grid edge of one plane: slot * 2 + axis.
using PlaneVertex = std::pair<uint64_t, uint32_t>;

/// @brief Where a tiler's volume sits in the volume whose mesh is built. A dense run tiles the
/// volume itself (offset 0). A brick of a sparse volume (isosurface/sparse_extract.cpp) is tiled as
/// a part of the dense volume over the grid's active box: positions, interior-vertex gradients
/// and edge keys are computed in that volume's index space, so a brick's vertices are the dense
/// run's vertices bit for bit and vertices on brick faces match by key.
struct TileFrame {
  Vec3 origin;                  ///< world position of the dense volume's voxel (0, 0, 0)
  int64_t off[3] = {0, 0, 0};   ///< dense voxel index of this volume's voxel (0, 0, 0)
  int64_t dims[3] = {0, 0, 0};  ///< voxels of the dense volume per axis
  template <class T>
  static TileFrame of(const Volume<T>& v) {
    TileFrame f;
    f.origin = v.origin();
    f.dims[0] = v.nx();
    f.dims[1] = v.ny();
    f.dims[2] = v.nz();
    return f;
  }
};

/// Cells [i0, i1) x [j0, j1) x [k0, k1) of a CellGrid (grid coordinates).
struct CellBox {
  int64_t i0 = 0, i1 = 0, j0 = 0, j1 = 0, k0 = 0, k1 = 0;
};

/// @brief The inside test v >= tau (eq. 2.5) in the voxel type, so that whole rows compare without
/// conversions: for integers v >= tau <=> v >= ceil(tau); for floats v >= tau (in double) <=> v >=
/// the smallest float >= tau. `all_in` / `none_in` when tau lies beyond the type's range.
template <class T>
struct InsideTest {
  bool all_in = false, none_in = false;
  T t{};  ///< v is inside iff v >= t (when neither flag is set)
  explicit InsideTest(double tau) {
    if constexpr (std::is_integral_v<T>) {
      const double c = std::ceil(tau);
      all_in = c <= double(std::numeric_limits<T>::lowest());
      none_in = c > double(std::numeric_limits<T>::max());
      if (!all_in && !none_in) t = T(c);
    } else {
      none_in = tau > double(std::numeric_limits<float>::max());
      if (!none_in) {
        float f =
            tau < -double(std::numeric_limits<float>::max()) ? -std::numeric_limits<float>::infinity() : float(tau);
        if (double(f) < tau) f = std::nextafter(f, std::numeric_limits<float>::infinity());
        t = f;
      }
    }
  }
};

/// Position and (if asked for) normal of an edge vertex, as the mesh stores them.
struct EdgePoint {
  float p[3];
  float n[3];
};

/// @brief Places the vertex on a crossed grid edge, for every traversal alike (so that their
/// vertices agree bit for bit): linear interpolation of tau between the two samples, the
/// interpolated central-difference gradient as outward normal (the edge direction where it
/// vanishes); a virtual-shell end (outside the volume) puts the vertex on the real end with the
/// outward border normal. Positions in `frame` (see TileFrame).
template <class T>
class EdgeSampler {
 public:
  EdgeSampler(const Volume<T>& vol, const TileFrame& frame, double tau, bool gradient_normals)
      : vol_(&vol), frame_(frame), tau_(tau), normals_(gradient_normals) {
    const Vec3& s = vol.spacing();
    for (int a = 0; a < 3; ++a) {
      sign_[a] = s[a] < 0 ? -1.0 : 1.0;
      inv2h_[a] = 1.0 / (2.0 * s[a]);
    }
  }
  void rebind(const Volume<T>& vol, const TileFrame& frame) { *this = EdgeSampler(vol, frame, tau_, normals_); }

  /// The vertex on the edge from voxel a = (i, j, k) to a + unit(axis) (either end may be shell).
  EdgePoint point(int64_t i, int64_t j, int64_t k, int axis) const {
    const Volume<T>& vol = *vol_;
    int64_t b[3] = {i, j, k};
    b[axis] += 1;
    const bool a_real = real(i, j, k), b_real = real(b[0], b[1], b[2]);
    double t;
    double n[3] = {0, 0, 0};
    const double dir = sign_[axis];  // outward world direction along the edge
    if (!a_real) {                   // a is shell (-inf, outside), b is inside: the vertex sits on b
      t = 1;
      n[axis] = -dir;
    } else if (!b_real) {  // b is shell
      t = 0;
      n[axis] = dir;
    } else {
      const double va = double(vol.at(i, j, k)), vb = double(vol.at(b[0], b[1], b[2]));
      // Exactly one end is inside (>= tau), so va != vb and t lies in [0, 1).
      t = std::clamp((tau_ - va) / (vb - va), 0.0, 1.0);
      // A NaN end (outside, like the shell) or an infinite pair gives no position along the edge:
      // the vertex sits on the inside end, never at NaN.
      if (!(t >= 0)) t = va >= tau_ ? 0 : 1;
      if (normals_) {
        const Vec3 ga = gradient(i, j, k), gb = gradient(b[0], b[1], b[2]);
        const double g[3] = {ga.x * (1 - t) + gb.x * t, ga.y * (1 - t) + gb.y * t, ga.z * (1 - t) + gb.z * t};
        const double l = std::sqrt(g[0] * g[0] + g[1] * g[1] + g[2] * g[2]);
        if (l > 0) {
          const double inv = -1.0 / l;
          n[0] = g[0] * inv;
          n[1] = g[1] * inv;
          n[2] = g[2] * inv;
        } else {
          n[axis] = va >= tau_ ? dir : -dir;
        }
      }
    }
    double p[3] = {double(i + frame_.off[0]), double(j + frame_.off[1]), double(k + frame_.off[2])};
    p[axis] += t;
    const Vec3& o = frame_.origin;
    const Vec3& s = vol.spacing();
    return {{float(o.x + p[0] * s.x), float(o.y + p[1] * s.y), float(o.z + p[2] * s.z)},
            {float(n[0]), float(n[1]), float(n[2])}};
  }

 private:
  bool real(int64_t i, int64_t j, int64_t k) const {
    return i >= 0 && j >= 0 && k >= 0 && i < vol_->nx() && j < vol_->ny() && k < vol_->nz();
  }

  /// Central differences times 1 / (2 h) inside the volume (exact where 2 h is a power of two,
  /// within one rounding of vol.gradient() elsewhere); vol.gradient() on the border.
  [[gnu::always_inline]] Vec3 gradient(int64_t i, int64_t j, int64_t k) const {
    const Volume<T>& vol = *vol_;
    if (i > 0 && j > 0 && k > 0 && i + 1 < vol.nx() && j + 1 < vol.ny() && k + 1 < vol.nz()) {
      const T* p = &vol.at(i, j, k);
      const int64_t sy = vol.nx(), sz = vol.nx() * vol.ny();
      return {(double(p[1]) - double(p[-1])) * inv2h_[0], (double(p[sy]) - double(p[-sy])) * inv2h_[1],
              (double(p[sz]) - double(p[-sz])) * inv2h_[2]};
    }
    return vol.gradient(i, j, k);
  }

  const Volume<T>* vol_;
  TileFrame frame_;
  double tau_;
  bool normals_;
  double sign_[3];
  double inv2h_[3];
};

/// @brief Volume::gradientAt() of the dense volume of `frame` at dense index position `ijk` (the same
/// clamping, corners and weights), reading the corner gradients from `vol` (a part of it).
template <class T>
Vec3 frameGradientAt(const Volume<T>& vol, const TileFrame& frame, const Vec3& ijk) {
  const int64_t* n = frame.dims;
  const double fx = std::clamp(ijk.x, 0.0, double(n[0] - 1));
  const double fy = std::clamp(ijk.y, 0.0, double(n[1] - 1));
  const double fz = std::clamp(ijk.z, 0.0, double(n[2] - 1));
  const int64_t i = std::min<int64_t>(int64_t(fx), std::max<int64_t>(n[0] - 2, 0));
  const int64_t j = std::min<int64_t>(int64_t(fy), std::max<int64_t>(n[1] - 2, 0));
  const int64_t k = std::min<int64_t>(int64_t(fz), std::max<int64_t>(n[2] - 2, 0));
  const double u = fx - double(i), v = fy - double(j), w = fz - double(k);
  Vec3 g;
  for (int c = 0; c < 8; ++c) {
    const int64_t a = std::min(i + (c & 1), n[0] - 1), b = std::min(j + ((c >> 1) & 1), n[1] - 1),
                  e = std::min(k + ((c >> 2) & 1), n[2] - 1);
    const double wt = ((c & 1) ? u : 1 - u) * (((c >> 1) & 1) ? v : 1 - v) * (((c >> 2) & 1) ? w : 1 - w);
    g += vol.gradient(a - frame.off[0], b - frame.off[1], e - frame.off[2]) * wt;
  }
  return g;
}

/// @brief The sub-case of case cs whose ambiguous faces `amb` are decided by the facial average
/// (§2.2.4) or the asymptotic decider (§2.3.2) of the cell's corner values: a face joins its
/// inside corners iff the decided value is inside (>= tau).
inline const McSubcase& decideSubcase(uint8_t cs, uint8_t amb, const double* vals, double tau,
                                      McOptions::Ambiguity mode) {
  const auto& faces = mcFaceVertices();
  uint8_t connect = 0;
  for (int f = 0; f < 6; ++f) {
    if (!((amb >> f) & 1)) continue;
    const auto& q = faces[size_t(f)];
    const double a = vals[q[0]], b = vals[q[1]], c = vals[q[2]], d = vals[q[3]];
    const double g =
        mode == McOptions::Ambiguity::facial ? mcFacialAverage(a, b, c, d) : mcAsymptoticDecider(a, b, c, d);
    if (g >= tau) connect |= uint8_t(1u << f);
  }
  return mcSubcase(cs, connect);
}

/// A loop centre of an ambiguity sub-case: the mean of the loop's edge points (and of their normals).
inline std::pair<Vec3, Vec3> loopCentre(const Mesh& mesh, const uint32_t* v, uint16_t loop, bool normals) {
  Vec3 p, n;
  int cnt = 0;
  for (int e = 0; e < 12; ++e) {
    if (!((loop >> e) & 1)) continue;
    p += mesh.vertex(v[e]);
    if (normals) n += mesh.normal(v[e]);
    ++cnt;
  }
  return {p / double(cnt), normals ? normalize(n) : Vec3{}};
}

/// @brief The normal of an MC33 interior vertex: the outward gradient at its dense index position
/// `ijk`, or, where the gradient vanishes, the mean of the cell's edge-vertex normals.
template <class T>
Vec3 interiorNormal(const Volume<T>& vol, const TileFrame& frame, const Vec3& ijk, const Mesh& mesh, const uint32_t* v,
                    uint16_t used) {
  Vec3 n = normalize(-frameGradientAt(vol, frame, ijk));
  if (n == Vec3{}) {
    Vec3 s;
    for (int e = 0; e < 12; ++e)
      if ((used >> e) & 1) s += mesh.normal(v[e]);
    n = normalize(s);
  }
  return n;
}

template <class T>
class CellTiler {
 public:
  CellTiler(const Volume<T>& vol, double tau, const McOptions& opt, Mesh& mesh)
      : vol_(&vol),
        tau_(tau),
        opt_(opt),
        grid_(CellGrid::of(vol, opt.shell)),
        frame_(TileFrame::of(vol)),
        mesh_(&mesh),
        table_(opt.table == McOptions::Table::thesis_printed ? printedTable() : mcCaseTable()),
        in_(tau),
        sampler_(vol, frame_, tau, opt.normals == McOptions::Normals::gradient) {
    if (std::isnan(tau)) throw InputError("isosurface: threshold is NaN");
    const Vec3& s = vol.spacing();
    // A world frame with an odd number of negative spacings is a reflection: keep the
    // triangles counter-clockwise seen from outside in world space.
    flip_ = (s.x < 0) != ((s.y < 0) != (s.z < 0));
    for (int c = 0; c < 256; ++c) {
      used_edges_[size_t(c)] = mcTransverseEdges(uint8_t(c));
      ambiguous_[size_t(c)] = opt.ambiguity == McOptions::Ambiguity::none ? 0 : mcAmbiguousFaces(uint8_t(c));
      use_mc33_ = opt.ambiguity == McOptions::Ambiguity::mc33;
    }
    const size_t plane = size_t(grid_.gx * grid_.gy);
    for (auto& c : xc_) c.assign(plane, 0);
    for (auto& c : yc_) c.assign(plane, 0);
    zc_.assign(plane, 0);
  }

  const CellGrid& grid() const { return grid_; }

  /// The MC33 counters accumulated by ambiguity: mc33 (face tests, interior tests, ring tubes).
  const Mc33Stats& mc33Counters() const { return mc33_; }

  /// Starts a new, independent tiling into `mesh` reusing this tiler's caches (no clearing:
  /// the stamps of the new run never equal those of earlier runs).
  void restart(Mesh& mesh) {
    mesh_ = &mesh;
    gen_base_ += uint64_t(grid_.gz) + 2;
    clearIfStampsRunOut();
    rec_lo_ = rec_hi_ = -1;
    lo_out_ = hi_out_ = nullptr;
    box_out_ = nullptr;
    cells_out_ = nullptr;
  }

  /// @brief restart() on another volume (a brick) placed in `frame`: the caches grow to its
  /// planes if needed and are reused without clearing (stamps stay above every earlier run's).
  void rebind(const Volume<T>& vol, const TileFrame& frame, Mesh& mesh) {
    restart(mesh);  // bumps the stamps past the previous grid's slabs
    vol_ = &vol;
    grid_ = CellGrid::of(vol, opt_.shell);
    frame_ = frame;
    sampler_.rebind(vol, frame);
    const size_t plane = size_t(grid_.gx * grid_.gy);
    if (zc_.size() < plane) {
      for (auto& c : xc_) c.resize(plane, 0);
      for (auto& c : yc_) c.resize(plane, 0);
      zc_.resize(plane, 0);
    }
    clearIfStampsRunOut();
  }

  /// @brief Records (dense edge key, vertex) for the vertices created on the faces of `box`
  /// other than along their own edge (the vertices a neighbouring box also creates); the key is
  /// denseEdgeKey() of the edge.
  void recordBoxFaces(const CellBox& box, std::vector<PlaneVertex>* out) {
    box_ = box;
    box_out_ = out;
  }

  /// Records, for every triangle added, the dense cell key ((k * cy + j) * cx + i in the dense
  /// cell grid): sorting by it gives the dense run's triangle order.
  void recordTriangleCells(std::vector<uint64_t>* out) { cells_out_ = out; }

  /// Key of the grid edge from grid point (gi, gj, gk) along `axis`, in the dense grid.
  uint64_t denseEdgeKey(int64_t gi, int64_t gj, int64_t gk, int axis) const {
    const int64_t p2 = 2 * grid_.pad;
    const uint64_t gx = uint64_t(frame_.dims[0] + p2), gy = uint64_t(frame_.dims[1] + p2);
    const uint64_t x = uint64_t(gi + frame_.off[0]), y = uint64_t(gj + frame_.off[1]), z = uint64_t(gk + frame_.off[2]);
    return ((z * gy + y) * gx + x) * 3 + uint64_t(axis);
  }

  /// The table derived from Table 2.3 exactly as printed (see mc_tables.h).
  static const std::array<McCase, 256>& printedTable() {
    static const std::array<McCase, 256> t = deriveMcTable(mcThesisBaseCases()).cases;
    return t;
  }

  /// Records the vertices created on x and y edges of grid planes `lo` and `hi` (for joining
  /// meshes tiled slab range by slab range).
  void recordPlanes(int64_t lo, int64_t hi, std::vector<PlaneVertex>* lo_out, std::vector<PlaneVertex>* hi_out) {
    rec_lo_ = lo;
    rec_hi_ = hi;
    lo_out_ = lo_out;
    hi_out_ = hi_out;
  }

  /// @brief Brute-force traversal of every cell of slabs [k0, k1) in z, y, x order (§2.2.3).
  /// With `trim`, cells in the parts of a row where all four sample rows around it are constant
  /// and equal are skipped without being examined (the row trimming of flying edges).
  void tileSlabs(int64_t k0, int64_t k1, McStats& st, bool trim) {
    tileBox({0, grid_.cx(), 0, grid_.cy(), k0, k1}, st, trim);
  }

  /// @brief tileSlabs() restricted to the cells of `box` (a sparse volume's brick within the
  /// halo its volume holds for the gradients): the same cells in the same order as the dense
  /// traversal restricted to the box.
  void tileBox(const CellBox& box, McStats& st, bool trim) {
    if (grid_.empty() || box.k0 >= box.k1 || box.j0 >= box.j1 || box.i0 >= box.i1) return;
    const size_t plane = size_t(grid_.gx * grid_.gy);
    std::vector<uint8_t> in_lo(plane), in_hi(plane);
    std::vector<RowInfo> ri_lo(size_t(grid_.gy)), ri_hi(size_t(grid_.gy));
    fillInside(box.k0, in_lo, trim ? &ri_lo : nullptr);
    const int64_t gx = grid_.gx;
    for (int64_t gk = box.k0; gk < box.k1; ++gk) {
      fillInside(gk + 1, in_hi, trim ? &ri_hi : nullptr);
      for (int64_t gj = box.j0; gj < box.j1; ++gj) {
        int64_t i_begin = box.i0, i_end = box.i1;
        if (trim) {
          const RowInfo* r[4] = {&ri_lo[size_t(gj)], &ri_lo[size_t(gj + 1)], &ri_hi[size_t(gj)],
                                 &ri_hi[size_t(gj + 1)]};
          bool first_eq = true, last_eq = true;
          int64_t lo = grid_.cx(), hi = 0;
          for (const RowInfo* q : r) {
            first_eq &= q->first == r[0]->first;
            last_eq &= q->last == r[0]->last;
            lo = std::min<int64_t>(lo, q->lo);
            hi = std::max<int64_t>(hi, q->hi);
          }
          if (first_eq) i_begin = std::max(i_begin, lo);
          if (last_eq) i_end = std::min(i_end, hi);
        }
        const uint8_t* a = in_lo.data() + gj * gx;
        const uint8_t* b = a + gx;
        const uint8_t* c = in_hi.data() + gj * gx;
        const uint8_t* d = c + gx;
        for (int64_t gi = i_begin; gi < i_end; ++gi) {
          const unsigned cs = unsigned(a[gi]) | unsigned(a[gi + 1]) << 1 | unsigned(b[gi]) << 2 |
                              unsigned(b[gi + 1]) << 3 | unsigned(c[gi]) << 4 | unsigned(c[gi + 1]) << 5 |
                              unsigned(d[gi]) << 6 | unsigned(d[gi + 1]) << 7;
          ++st.cells_visited;
          if (cs == 0 || cs == 255) continue;
          tileCell(gi, gj, gk, uint8_t(cs), nullptr, st);
        }
      }
      std::swap(in_lo, in_hi);
      std::swap(ri_lo, ri_hi);
    }
  }

  /// @brief Tiles the cells set in `mask` (a CellMask of this grid), in z, y, x order, so the
  /// output is the brute-force output restricted to those cells.
  void tileMask(const CellMask& mask, McStats& st) {
    for (int64_t gk = 0; gk < mask.cz(); ++gk) {
      if (mask.slabEmpty(gk)) continue;
      for (int64_t gj = 0; gj < mask.cy(); ++gj) {
        const uint64_t* row = mask.row(gj, gk);
        for (int64_t w = 0; w < mask.wordsPerRow(); ++w) {
          for (uint64_t bits = row[w]; bits; bits &= bits - 1) {
            const int64_t gi = w * 64 + __builtin_ctzll(bits);
            tileCellAt(gi, gj, gk, st);
          }
        }
      }
    }
  }

  /// Examines and tiles one cell (counted as visited).
  void tileCellAt(int64_t gi, int64_t gj, int64_t gk, McStats& st) {
    double v[8];
    unsigned cs = 0;
    for (int n = 0; n < 8; ++n) {
      const auto& o = kMcVertexOffset[size_t(n)];
      v[n] = value(gi + o[0], gj + o[1], gk + o[2]);
      cs |= unsigned(v[n] >= tau_) << n;
    }
    ++st.cells_visited;
    if (cs == 0 || cs == 255) return;
    tileCell(gi, gj, gk, uint8_t(cs), v, st);
  }

  uint8_t caseOf8(const double* vals) const {
    unsigned cs = 0;
    for (int n = 0; n < 8; ++n) cs |= unsigned(vals[n] >= tau_) << n;
    return uint8_t(cs);
  }

  /// The case of cell (gi, gj, gk) (0 ... 255) without tiling it.
  uint8_t caseOf(int64_t gi, int64_t gj, int64_t gk) const {
    unsigned cs = 0;
    for (int n = 0; n < 8; ++n) {
      const auto& o = kMcVertexOffset[size_t(n)];
      cs |= unsigned(value(gi + o[0], gj + o[1], gk + o[2]) >= tau_) << n;
    }
    return uint8_t(cs);
  }

  /// Sample at grid point g (voxel g - pad); -infinity on the virtual shell.
  double value(int64_t gi, int64_t gj, int64_t gk) const {
    const int64_t i = gi - grid_.pad, j = gj - grid_.pad, k = gk - grid_.pad;
    if (!real(i, j, k)) return -std::numeric_limits<double>::infinity();
    return double(vol_->at(i, j, k));
  }

  /// Sets counts in st; computes mesh normals if asked for.
  void finish(McStats& st, bool mesh_normals = true) {
    if (mesh_normals && opt_.normals == McOptions::Normals::mesh) mesh_->computeVertexNormals();
    st.triangles = mesh_->numTriangles();
    st.vertices = mesh_->numVertices();
    st.work_bytes = workBytes();
  }

  /// Edge caches (two planes of x and y edges, one slab of z edges) and the two planes of
  /// inside flags and row extents tileSlabs() uses.
  uint64_t workBytes() const {
    const uint64_t plane = uint64_t(grid_.gx * grid_.gy);
    return 5 * plane * sizeof(uint64_t) + 2 * plane + 2 * uint64_t(grid_.gy) * sizeof(RowInfo);
  }

 private:
  struct RowInfo {
    int32_t lo = 0, hi = 0;  ///< cells [lo, hi) hold every x crossing of the row
    uint8_t first = 0, last = 0;
  };

  bool real(int64_t i, int64_t j, int64_t k) const {
    return i >= 0 && j >= 0 && k >= 0 && i < vol_->nx() && j < vol_->ny() && k < vol_->nz();
  }

  void fillInside(int64_t gk, std::vector<uint8_t>& flags, std::vector<RowInfo>* rows) const {
    const int64_t k = gk - grid_.pad, pad = grid_.pad, gx = grid_.gx;
    const bool kreal = k >= 0 && k < vol_->nz();
    for (int64_t gj = 0; gj < grid_.gy; ++gj) {
      const int64_t j = gj - pad;
      uint8_t* f = flags.data() + gj * gx;
      if (!kreal || j < 0 || j >= vol_->ny()) {
        std::fill(f, f + gx, uint8_t(0));
      } else {
        const T* src = &vol_->at(0, j, k);
        if (pad) f[0] = f[gx - 1] = 0;
        uint8_t* dst = f + pad;
        const int64_t n = vol_->nx();
        if constexpr (std::is_integral_v<T>) {
          // v >= tau  <=>  v >= ceil(tau) for integers: an integer compare the compiler vectorises.
          if (in_.all_in) std::fill(dst, dst + n, uint8_t(1));
          else if (in_.none_in) std::fill(dst, dst + n, uint8_t(0));
          else {
            const T t = in_.t;
            for (int64_t i = 0; i < n; ++i) dst[i] = src[i] >= t ? 1 : 0;
          }
        } else {
          // float data: v >= tau (in double) <=> v >= ftau_, the smallest float >= tau; a float
          // compare against a local the compiler vectorises.
          const float ft = in_.t;
          if (in_.none_in) std::fill(dst, dst + n, uint8_t(0));
          else
            for (int64_t i = 0; i < n; ++i) dst[i] = src[i] >= ft ? 1 : 0;
        }
      }
      if (rows) {
        RowInfo& r = (*rows)[size_t(gj)];
        r.first = f[0];
        r.last = f[gx - 1];
        int64_t lo = gx - 1, hi = 0;
        for (int64_t i = 0; i + 1 < gx; ++i)
          if (f[i] != f[i + 1]) {
            lo = i;
            break;
          }
        for (int64_t i = gx - 2; i >= lo; --i)
          if (f[i] != f[i + 1]) {
            hi = i + 1;
            break;
          }
        r.lo = int32_t(lo);
        r.hi = int32_t(hi);
      }
    }
  }

  void tileCell(int64_t gi, int64_t gj, int64_t gk, uint8_t cs, const double* vals, McStats& st) {
    ++st.transverse_cells;
    uint32_t v[12 + kMc33MaxInterior];
    const uint16_t used = used_edges_[cs];
    for (int e = 0; e < 12; ++e)
      if ((used >> e) & 1) v[e] = edgeVertex(gi, gj, gk, e);
    if (use_mc33_) {
      tileMc33(gi, gj, gk, vals, v, st);
      return;
    }
    const int8_t* edges;
    int ntri;
    if (const uint8_t amb = ambiguous_[cs]) {
      ++st.ambiguous_cells;
      double local[8];
      vals = cornerValues(gi, gj, gk, vals, local);
      const McSubcase& sc = decideSubcase(cs, amb, vals, tau_, opt_.ambiguity);
      edges = sc.edges;
      ntri = sc.ntri;
      for (int c = 0; c < sc.ncentres; ++c) v[12 + c] = centreVertex(v, sc.centre_loop[c]);
      st.interior_vertices += sc.ncentres;
    } else {
      const McCase& mc = table_[cs];
      edges = mc.edges;
      ntri = mc.ntri;
    }
    for (int t = 0; t < ntri; ++t) addTriangle(v[edges[3 * t]], v[edges[3 * t + 1]], v[edges[3 * t + 2]], gi, gj, gk);
  }

  void addTriangle(uint32_t a, uint32_t b, uint32_t d, int64_t gi, int64_t gj, int64_t gk) {
    if (flip_) std::swap(b, d);
    mesh_->addTriangle(a, b, d);
    if (cells_out_) {
      const int64_t p2 = 2 * grid_.pad;
      const uint64_t cx = uint64_t(frame_.dims[0] + p2 - 1), cy = uint64_t(frame_.dims[1] + p2 - 1);
      const uint64_t x = uint64_t(gi + frame_.off[0]), y = uint64_t(gj + frame_.off[1]),
                     z = uint64_t(gk + frame_.off[2]);
      cells_out_->push_back((z * cy + y) * cx + x);
    }
  }

  /// Whether the edge from grid point a along `axis` lies on a face of box_ that a neighbouring
  /// box shares (a coordinate other than `axis` on the box's first or last grid plane).
  bool onBoxFace(int64_t ai, int64_t aj, int64_t ak, int axis) const {
    return (axis != 0 && (ai == box_.i0 || ai == box_.i1)) || (axis != 1 && (aj == box_.j0 || aj == box_.j1)) ||
           (axis != 2 && (ak == box_.k0 || ak == box_.k1));
  }

  void clearIfStampsRunOut() {
    if (gen_base_ + uint64_t(grid_.gz) + 2 < (uint64_t(1) << 32)) return;
    for (auto& c : xc_) std::fill(c.begin(), c.end(), 0);
    for (auto& c : yc_) std::fill(c.begin(), c.end(), 0);
    std::fill(zc_.begin(), zc_.end(), 0);
    gen_base_ = 0;
  }

  /// Index of the vertex on edge e of cell (gi, gj, gk), creating it on first use. The caches
  /// hold (stamp << 32 | index) with stamp = plane (x, y edges) or slab (z edges) + 1, so they
  /// never need clearing and cells may arrive in any z, y, x-ordered subset.
  uint32_t edgeVertex(int64_t gi, int64_t gj, int64_t gk, int e) {
    const auto& o = kMcVertexOffset[size_t(kMcEdgeVertices[size_t(e)][0])];
    const int64_t ai = gi + o[0], aj = gj + o[1], ak = gk + o[2];
    const int axis = kMcEdgeAxis[size_t(e)];
    const size_t slot = size_t(aj * grid_.gx + ai);
    uint64_t* entry;
    uint64_t stamp;
    if (axis == 2) {
      entry = &zc_[slot];
      stamp = gen_base_ + uint64_t(gk + 1);
    } else {
      entry = axis == 0 ? &xc_[size_t(ak & 1)][slot] : &yc_[size_t(ak & 1)][slot];
      stamp = gen_base_ + uint64_t(ak + 1);
    }
    if ((*entry >> 32) == stamp) return uint32_t(*entry);
    const uint32_t idx = makeVertex(ai - grid_.pad, aj - grid_.pad, ak - grid_.pad, axis);
    *entry = stamp << 32 | idx;
    if (box_out_ && onBoxFace(ai, aj, ak, axis)) box_out_->push_back({denseEdgeKey(ai, aj, ak, axis), idx});
    if (axis != 2) {
      if (lo_out_ && ak == rec_lo_) lo_out_->push_back({uint64_t(slot) * 2 + uint64_t(axis), idx});
      if (hi_out_ && ak == rec_hi_) hi_out_->push_back({uint64_t(slot) * 2 + uint64_t(axis), idx});
    }
    return idx;
  }

  /// `vals` if the caller has the cell's eight corner values, else they are read into `local`.
  const double* cornerValues(int64_t gi, int64_t gj, int64_t gk, const double* vals, double* local) const {
    if (vals) return vals;
    for (int n = 0; n < 8; ++n) {
      const auto& o = kMcVertexOffset[size_t(n)];
      local[n] = value(gi + o[0], gj + o[1], gk + o[2]);
    }
    return local;
  }

  /// MC33 tiling of a transverse cell whose edge vertices are in v[0..11].
  void tileMc33(int64_t gi, int64_t gj, int64_t gk, const double* vals, uint32_t* v, McStats& st) {
    double local[8];
    vals = cornerValues(gi, gj, gk, vals, local);
    Mc33CellTiling tl;
    const uint64_t tests = mc33_.ambiguous_face_tests + mc33_.interior_tests;
    mc33TileCell(vals, tau_, tl, &mc33_);
    if (mc33_.ambiguous_face_tests + mc33_.interior_tests != tests) ++st.ambiguous_cells;
    if (tl.ninterior) {
      Vec3 pts[kMc33MaxInterior];
      mc33InteriorPoints(vals, tau_, tl, pts);
      for (int c = 0; c < tl.ninterior; ++c)
        v[12 + c] = interiorVertex(gi, gj, gk, pts[c], v, used_edges_[caseOf8(vals)]);
      st.interior_vertices += tl.ninterior;
    }
    for (int t = 0; t < tl.ntri; ++t)
      addTriangle(v[tl.verts[3 * t]], v[tl.verts[3 * t + 1]], v[tl.verts[3 * t + 2]], gi, gj, gk);
  }

  /// A vertex inside cell (gi, gj, gk) at cell-local position `local` with the gradient normal
  /// there (as mc33() places it; never in a shell cell), or, where the gradient vanishes, the
  /// mean of the cell's edge-vertex normals.
  uint32_t interiorVertex(int64_t gi, int64_t gj, int64_t gk, const Vec3& local, const uint32_t* v, uint16_t used) {
    if (mesh_->numVertices() >= size_t(kNoVertex)) throw InputError("isosurface: the mesh exceeds 2^32 - 1 vertices");
    const Vec3 ijk{double(gi - grid_.pad + frame_.off[0]) + local.x, double(gj - grid_.pad + frame_.off[1]) + local.y,
                   double(gk - grid_.pad + frame_.off[2]) + local.z};
    mesh_->addVertex(frame_.origin + cmul(ijk, vol_->spacing()));  // Volume::indexToWorld in the frame
    if (opt_.normals == McOptions::Normals::gradient)
      mesh_->addNormal(interiorNormal(*vol_, frame_, ijk, *mesh_, v, used));
    return uint32_t(mesh_->numVertices() - 1);
  }

  /// A loop centre: the mean of the loop's edge points (and of their normals).
  uint32_t centreVertex(const uint32_t* v, uint16_t loop) {
    const bool normals = opt_.normals == McOptions::Normals::gradient;
    const auto [p, n] = loopCentre(*mesh_, v, loop, normals);
    if (mesh_->numVertices() >= size_t(kNoVertex)) throw InputError("isosurface: the mesh exceeds 2^32 - 1 vertices");
    mesh_->addVertex(p);
    if (normals) mesh_->addNormal(n);
    return uint32_t(mesh_->numVertices() - 1);
  }

  /// Creates the vertex on the grid edge from voxel a = (i, j, k) to a + unit(axis).
  uint32_t makeVertex(int64_t i, int64_t j, int64_t k, int axis) {
    const size_t nv = mesh_->numVertices();
    if (nv >= size_t(kNoVertex)) throw InputError("isosurface: the mesh exceeds 2^32 - 1 vertices");
    const bool gradient_normals = opt_.normals == McOptions::Normals::gradient;
    const EdgePoint e = sampler_.point(i, j, k, axis);
    mesh_->positions.insert(mesh_->positions.end(), e.p, e.p + 3);
    if (gradient_normals) mesh_->normals.insert(mesh_->normals.end(), e.n, e.n + 3);
    return uint32_t(nv);
  }

  const Volume<T>* vol_;
  const double tau_;
  const McOptions opt_;
  CellGrid grid_;
  TileFrame frame_;  ///< where vol's samples sit in the volume whose mesh is built (see TileFrame)
  Mesh* mesh_;
  uint64_t gen_base_ = 0;  ///< added to every cache stamp (see restart())
  const std::array<McCase, 256>& table_;
  bool flip_ = false;
  std::array<uint16_t, 256> used_edges_{};
  std::array<uint8_t, 256> ambiguous_{};
  bool use_mc33_ = false;
  Mc33Stats mc33_;  ///< face tests, interior tests, ring tubes of the mc33 tiling so far
  std::vector<uint64_t> xc_[2], yc_[2], zc_;
  InsideTest<T> in_;  ///< the inside test in the voxel type (fillInside)
  EdgeSampler<T> sampler_;
  int64_t rec_lo_ = -1, rec_hi_ = -1;
  std::vector<PlaneVertex>*lo_out_ = nullptr, *hi_out_ = nullptr;
  CellBox box_;                                  ///< see recordBoxFaces()
  std::vector<PlaneVertex>* box_out_ = nullptr;  ///< see recordBoxFaces()
  std::vector<uint64_t>* cells_out_ = nullptr;   ///< see recordTriangleCells()
};

/// @brief The cells set in `mask` (a CellMask of vol's grid) tiled on iso.fast's row passes
/// (isosurface/fast.cpp): the output of tileMask() with the same triangles in the same order,
/// vertices numbered by edge row. Counters as tileMask()'s (cells_visited = the masked cells).
/// `superset`: the mask holds every transverse cell of the rows it touches, which are then tiled
/// whole (faster); the result is the same.
template <class T>
Mesh tileMaskRows(const Volume<T>& vol, double tau, const McOptions& opt, const CellMask& mask, McStats& st,
                  bool superset = false);

/// @brief The extraction every candidate-set traversal shares: a tiler over `vol`, a CellMask
/// filled by `fill(tiler, mask)`, tiled in z, y, x order on iso.fast's row passes (`superset`:
/// the fill selects every transverse cell, see tileMaskRows()). `expect` (if given) is the grid and
/// voxel type the traversal's structure was built for. Throws InputError on NaN or mismatch.
template <class Fill>
Mesh extractMasked(const AnyVolume& vol, double tau, const McOptions& opt, McStats* stats, const char* what,
                   const CellGrid* expect, VoxelType expect_type, bool superset, Fill&& fill) {
  if (std::isnan(tau)) throw InputError(std::string(what) + ": threshold is NaN");
  Mesh mesh;
  McStats st;
  std::visit(
      [&](const auto& v) {
        using T = typename std::decay_t<decltype(v)>::value_type;
        if (v.empty()) return;
        CellTiler<T> tiler(v, tau, opt, mesh);
        const CellGrid& g = tiler.grid();
        if (expect &&
            (g.gx != expect->gx || g.gy != expect->gy || g.gz != expect->gz || Volume<T>::type() != expect_type))
          throw InputError(std::string(what) + ": built for another volume or shell setting");
        CellMask mask(g);
        fill(tiler, mask);
        mesh = tileMaskRows(v, tau, opt, mask, st, superset);
      },
      vol);
  if (stats) *stats = st;
  return mesh;
}

}  // namespace voxlab::isosurface::detail
