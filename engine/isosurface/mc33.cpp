#include "isosurface/mc33.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <vector>

#include "core/error.h"
#include "isosurface/mc33_tables.h"
#include "isosurface/mc_tables.h"

namespace voxlab::isosurface {

namespace {

using namespace mc33detail;

constexpr uint32_t kNone = std::numeric_limits<uint32_t>::max();
constexpr double kNegInf = -std::numeric_limits<double>::infinity();

/// Parameter of the edge vertex from value va (at t = 0) to vb (t = 1), exactly one inside.
inline double edgeParam(double va, double vb, double tau) {
  if (!std::isfinite(va)) return 1;
  if (!std::isfinite(vb)) return 0;
  return std::clamp((tau - va) / (vb - va), 0.0, 1.0);
}

/// Cell-local position of the vertex on cube edge e.
inline Vec3 edgePoint(const double v[8], double tau, int e) {
  const int a = kMcEdgeVertices[size_t(e)][0], b = kMcEdgeVertices[size_t(e)][1];
  const double t = edgeParam(v[a], v[b], tau);
  const auto& oa = kMcVertexOffset[size_t(a)];
  const auto& ob = kMcVertexOffset[size_t(b)];
  return Vec3(oa[0] + t * (ob[0] - oa[0]), oa[1] + t * (ob[1] - oa[1]), oa[2] + t * (ob[2] - oa[2]));
}

/// Mean of the edge points of the edges in `mask` (the cell centre for an empty mask).
inline Vec3 meanEdgePoint(const Vec3 pts[12], uint16_t mask) {
  Vec3 sum;
  int n = 0;
  for (int e = 0; e < 12; ++e)
    if ((mask >> e) & 1) { sum += pts[e]; ++n; }
  return n ? sum / double(n) : Vec3(0.5, 0.5, 0.5);
}

}  // namespace

namespace mc33detail {

/// Ring vertex k = C + kRingSpread (A_k - C) (see mc33InteriorPoints()): close to the mean A_k
/// of its neighbours on the cube edges (fewer folded triangles on noise than a tighter ring)
/// but strictly inside the cell even where A_k lies on a cube face.
constexpr double kRingSpread = 0.8;

void interiorPoints(const double v[8], double tau, unsigned c, const uint8_t* verts, int ntri, int ninterior,
                    Vec3* out) {
  if (ninterior <= 0) return;
  Vec3 pts[12];
  if (ninterior == 1) {  // fan vertex: the mean of all the cell's edge points
    const uint16_t used = mcTransverseEdges(uint8_t(c));
    for (int e = 0; e < 12; ++e)
      if ((used >> e) & 1) pts[e] = edgePoint(v, tau, e);
    out[0] = meanEdgePoint(pts, used);
    return;
  }
  // Ring: edge vertices adjacent to each interior vertex.
  uint16_t adj[kMc33MaxInterior] = {};
  for (int t = 0; t < ntri; ++t)
    for (int k = 0; k < 3; ++k) {
      const int id = verts[3 * t + k];
      if (id < kInterior || id >= kInterior + ninterior) continue;
      for (int o = 1; o < 3; ++o) {
        const int other = verts[3 * t + (k + o) % 3];
        if (other < kInterior) adj[id - kInterior] |= uint16_t(1u << other);
      }
    }
  uint16_t all = 0;
  for (int k = 0; k < ninterior; ++k) all |= adj[k];
  for (int e = 0; e < 12; ++e)
    if ((all >> e) & 1) pts[e] = edgePoint(v, tau, e);
  const Vec3 centre = meanEdgePoint(pts, all);
  for (int k = 0; k < ninterior; ++k) out[k] = centre + (meanEdgePoint(pts, adj[k]) - centre) * kRingSpread;
}

}  // namespace mc33detail

namespace {

/// Walks the (optionally virtually padded) grid like marchingCubes()'s Marcher. Grid point g
/// maps to voxel g - pad; shell points hold -infinity.
template <class T>
class Marcher33 {
 public:
  Marcher33(const Volume<T>& vol, double tau, const Mc33Options& opt)
      : vol_(vol), tau_(tau), opt_(opt), pad_(opt.shell ? 1 : 0),
        gx_(vol.nx() + 2 * pad_), gy_(vol.ny() + 2 * pad_), gz_(vol.nz() + 2 * pad_) {
    const Vec3& s = vol.spacing();
    flip_ = (s.x < 0) != ((s.y < 0) != (s.z < 0));
    for (int a = 0; a < 3; ++a) axis_sign_[a] = s[a] < 0 ? -1.0 : 1.0;
    for (int c = 0; c < 256; ++c) used_edges_[size_t(c)] = mcTransverseEdges(uint8_t(c));
  }

  Mesh run(Mc33Stats& st) {
    Mesh mesh;
    mesh_ = &mesh;
    if (gx_ < 2 || gy_ < 2 || gz_ < 2) return mesh;
    const Tables& tabs = tables();
    const size_t plane = size_t(gx_ * gy_);
    std::vector<uint8_t> in_lo(plane), in_hi(plane);
    std::vector<double> val_lo(plane), val_hi(plane);
    x_lo_.assign(plane, kNone); x_hi_.assign(plane, kNone);
    y_lo_.assign(plane, kNone); y_hi_.assign(plane, kNone);
    z_.assign(plane, kNone);
    fillPlane(0, val_lo, in_lo);
    uint64_t face_tests = 0, interior_tests = 0;
    for (int64_t gk = 0; gk + 1 < gz_; ++gk) {
      fillPlane(gk + 1, val_hi, in_hi);
      for (int64_t gj = 0; gj + 1 < gy_; ++gj) {
        const size_t r0 = size_t(gj * gx_), r1 = size_t((gj + 1) * gx_);
        for (int64_t gi = 0; gi + 1 < gx_; ++gi) {
          const size_t i0 = size_t(gi), i1 = size_t(gi + 1);
          const unsigned c = unsigned(in_lo[r0 + i0]) | unsigned(in_lo[r0 + i1]) << 1 |
                             unsigned(in_lo[r1 + i0]) << 2 | unsigned(in_lo[r1 + i1]) << 3 |
                             unsigned(in_hi[r0 + i0]) << 4 | unsigned(in_hi[r0 + i1]) << 5 |
                             unsigned(in_hi[r1 + i0]) << 6 | unsigned(in_hi[r1 + i1]) << 7;
          ++st.cells_visited;
          if (c == 0 || c == 255) continue;
          ++st.transverse_cells;
          const CaseInfo& ci = tabs.cases[c];
          const Tiling* tl;
          double raw[8];
          if (ci.simple) {
            tl = &tabs.tilings[tabs.entries[ci.entry_base].tiling[0]];
          } else {
            raw[0] = val_lo[r0 + i0]; raw[1] = val_lo[r0 + i1]; raw[2] = val_lo[r1 + i0]; raw[3] = val_lo[r1 + i1];
            raw[4] = val_hi[r0 + i0]; raw[5] = val_hi[r0 + i1]; raw[6] = val_hi[r1 + i0]; raw[7] = val_hi[r1 + i1];
            double f[8];
            for (int i = 0; i < 8; ++i) f[i] = raw[i] - tau_;
            tl = &lookup(c, f, face_tests, interior_tests);
          }
          uint32_t v[kInterior + kMc33MaxInterior];
          const uint16_t used = used_edges_[c];
          for (int e = 0; e < 12; ++e)
            if ((used >> e) & 1) v[e] = edgeVertex(gi, gj, gk, e);
          if (tl->ninterior) {  // never in a simple cell, so raw[] is set
            interiorVertices(gi, gj, gk, raw, c, *tl, v);
            st.interior_vertices += tl->ninterior;
            st.ring_tubes += tl->ring;
          }
          for (int t = 0; t < tl->ntri; ++t) {
            uint32_t a = v[tl->verts[3 * t]], b = v[tl->verts[3 * t + 1]], d = v[tl->verts[3 * t + 2]];
            if (flip_) std::swap(b, d);
            mesh.addTriangle(a, b, d);
          }
        }
      }
      std::swap(in_lo, in_hi);
      std::swap(val_lo, val_hi);
      std::swap(x_lo_, x_hi_);
      std::swap(y_lo_, y_hi_);
      std::fill(x_hi_.begin(), x_hi_.end(), kNone);
      std::fill(y_hi_.begin(), y_hi_.end(), kNone);
      std::fill(z_.begin(), z_.end(), kNone);
    }
    if (opt_.normals == Mc33Options::Normals::mesh) mesh.computeVertexNormals();
    st.triangles = mesh.numTriangles();
    st.vertices = mesh.numVertices();
    st.ambiguous_face_tests = face_tests;
    st.interior_tests = interior_tests;
    return mesh;
  }

 private:
  bool real(int64_t i, int64_t j, int64_t k) const {
    return i >= 0 && j >= 0 && k >= 0 && i < vol_.nx() && j < vol_.ny() && k < vol_.nz();
  }

  void fillPlane(int64_t gk, std::vector<double>& vals, std::vector<uint8_t>& flags) const {
    const int64_t k = gk - pad_;
    const bool k_real = k >= 0 && k < vol_.nz();
    for (int64_t gj = 0; gj < gy_; ++gj) {
      const int64_t j = gj - pad_;
      const bool jk_real = k_real && j >= 0 && j < vol_.ny();
      const T* row = jk_real ? &vol_.at(0, j, k) : nullptr;
      for (int64_t gi = 0; gi < gx_; ++gi) {
        const int64_t i = gi - pad_;
        const size_t s = size_t(gj * gx_ + gi);
        const double x = (row && i >= 0 && i < vol_.nx()) ? double(row[i]) : kNegInf;
        vals[s] = x;
        flags[s] = x >= tau_ ? 1 : 0;
      }
    }
  }

  uint32_t edgeVertex(int64_t gi, int64_t gj, int64_t gk, int e) {
    const auto& o = kMcVertexOffset[size_t(kMcEdgeVertices[size_t(e)][0])];
    const int64_t ai = gi + o[0], aj = gj + o[1];
    const int axis = kMcEdgeAxis[size_t(e)];
    const size_t slot = size_t(aj * gx_ + ai);
    uint32_t* cache;
    if (axis == 2) cache = &z_[slot];
    else if (axis == 0) cache = o[2] ? &x_hi_[slot] : &x_lo_[slot];
    else cache = o[2] ? &y_hi_[slot] : &y_lo_[slot];
    if (*cache == kNone) *cache = makeVertex(ai - pad_, aj - pad_, gk + o[2] - pad_, axis);
    return *cache;
  }

  void checkCapacity() const {
    if (mesh_->numVertices() >= size_t(kNone)) throw InputError("mc33: the mesh exceeds 2^32 - 1 vertices");
  }

  /// Vertex on the grid edge from voxel a = (i, j, k) to a + unit(axis) (as marchingCubes()).
  uint32_t makeVertex(int64_t i, int64_t j, int64_t k, int axis) {
    checkCapacity();
    int64_t b[3] = {i, j, k};
    b[axis] += 1;
    const bool a_real = real(i, j, k), b_real = real(b[0], b[1], b[2]);
    double t;
    Vec3 n;
    Vec3 dir;
    dir[axis] = axis_sign_[axis];
    if (!a_real) {
      t = 1;
      n = -dir;
    } else if (!b_real) {
      t = 0;
      n = dir;
    } else {
      const double va = double(vol_.at(i, j, k)), vb = double(vol_.at(b[0], b[1], b[2]));
      t = edgeParam(va, vb, tau_);
      if (opt_.normals == Mc33Options::Normals::gradient) {
        const Vec3 g = vol_.gradient(i, j, k) * (1 - t) + vol_.gradient(b[0], b[1], b[2]) * t;
        n = normalize(-g);
        if (n == Vec3{}) n = va >= tau_ ? dir : -dir;
      }
    }
    Vec3 p{double(i), double(j), double(k)};
    p[axis] += t;
    mesh_->addVertex(vol_.indexToWorld(p));
    if (opt_.normals == Mc33Options::Normals::gradient) mesh_->addNormal(n);
    return uint32_t(mesh_->numVertices() - 1);
  }

  /// The cell's private interior vertices v[12 ..] (never in a shell cell: its inside corners
  /// lie on one face, so no polygon reaches 8 vertices and no interior test runs).
  void interiorVertices(int64_t gi, int64_t gj, int64_t gk, const double raw[8], unsigned c, const Tiling& tl,
                        uint32_t* v) {
    Vec3 local[kMc33MaxInterior];
    interiorPoints(raw, tau_, c, tl.verts, tl.ntri, tl.ninterior, local);
    const uint16_t used = used_edges_[c];
    for (int k = 0; k < tl.ninterior; ++k) {
      checkCapacity();
      const Vec3 p(double(gi - pad_) + local[k].x, double(gj - pad_) + local[k].y, double(gk - pad_) + local[k].z);
      mesh_->addVertex(vol_.indexToWorld(p));
      if (opt_.normals == Mc33Options::Normals::gradient) {
        Vec3 n = normalize(-vol_.gradientAt(p));
        if (n == Vec3{}) {  // flat gradient: the mean of the cell's edge-vertex normals
          Vec3 s;
          for (int e = 0; e < 12; ++e)
            if ((used >> e) & 1) s += mesh_->normal(v[e]);
          n = normalize(s);
        }
        mesh_->addNormal(n);
      }
      v[kInterior + k] = uint32_t(mesh_->numVertices() - 1);
    }
  }

  const Volume<T>& vol_;
  const double tau_;
  const Mc33Options opt_;
  const int64_t pad_, gx_, gy_, gz_;
  bool flip_ = false;
  double axis_sign_[3] = {1, 1, 1};
  std::array<uint16_t, 256> used_edges_{};
  Mesh* mesh_ = nullptr;
  std::vector<uint32_t> x_lo_, x_hi_, y_lo_, y_hi_, z_;
};

}  // namespace

void mc33TileCell(const double v[8], double threshold, Mc33CellTiling& out, Mc33Stats* stats) {
  const Tables& T = tables();
  unsigned c = 0;
  double f[8];
  for (int i = 0; i < 8; ++i) {
    f[i] = v[i] - threshold;
    if (v[i] >= threshold) c |= 1u << i;
  }
  out.ntri = 0;
  out.ninterior = 0;
  if (c == 0 || c == 255) return;
  uint64_t face_tests = 0, interior_tests = 0;
  const Tiling& tl = T.cases[c].simple ? T.tilings[T.entries[T.cases[c].entry_base].tiling[0]]
                                        : lookup(c, f, face_tests, interior_tests);
  out.ntri = tl.ntri;
  out.ninterior = tl.ninterior;
  std::copy(tl.verts, tl.verts + 3 * tl.ntri, out.verts);
  if (stats) {
    stats->ambiguous_face_tests += face_tests;
    stats->interior_tests += interior_tests;
    stats->ring_tubes += tl.ring;
  }
}

void mc33InteriorPoints(const double v[8], double threshold, const Mc33CellTiling& tiling, Vec3* out) {
  unsigned c = 0;
  for (int i = 0; i < 8; ++i)
    if (v[i] >= threshold) c |= 1u << i;
  interiorPoints(v, threshold, c, tiling.verts, tiling.ntri, tiling.ninterior, out);
}

template <class T>
Mesh mc33(const Volume<T>& vol, double threshold, const Mc33Options& opt, Mc33Stats* stats) {
  if (std::isnan(threshold)) throw InputError("mc33: threshold is NaN");
  Mc33Stats st;
  Mesh mesh;
  if (!vol.empty()) mesh = Marcher33<T>(vol, threshold, opt).run(st);
  if (stats) *stats = st;
  return mesh;
}

Mesh mc33(const AnyVolume& vol, double threshold, const Mc33Options& opt, Mc33Stats* stats) {
  return std::visit([&](const auto& v) { return mc33(v, threshold, opt, stats); }, vol);
}

template Mesh mc33<uint8_t>(const Volume<uint8_t>&, double, const Mc33Options&, Mc33Stats*);
template Mesh mc33<int16_t>(const Volume<int16_t>&, double, const Mc33Options&, Mc33Stats*);
template Mesh mc33<uint16_t>(const Volume<uint16_t>&, double, const Mc33Options&, Mc33Stats*);
template Mesh mc33<float>(const Volume<float>&, double, const Mc33Options&, Mc33Stats*);

}  // namespace voxlab::isosurface
