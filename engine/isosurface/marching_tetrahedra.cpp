#include "isosurface/marching_tetrahedra.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <vector>

#include "core/error.h"

namespace voxlab::isosurface {

namespace {

constexpr uint32_t kNone = std::numeric_limits<uint32_t>::max();

// Cube corner c = dx | dy << 1 | dz << 2 sits at (i + dx, j + dy, k + dz).
constexpr int cornerBit(int c, int axis) { return (c >> axis) & 1; }

// Vertex caches of one slab (between grid planes gk and gk + 1), indexed by the grid point
// (gi, gj) of the segment's bounding-box minimum. Segments lying in a grid plane: x edges,
// y edges and the diagonals of xy faces, for the bottom (lo) and top (hi) plane; segments
// crossing the slab: z edges, diagonals of yz faces (normal x) and xz faces (normal y), body
// diagonals. Every face carries exactly one diagonal in either split, so one slot per face.
enum Cache : uint8_t { kXLo, kYLo, kFzLo, kXHi, kYHi, kFzHi, kZ, kFx, kFy, kBody, kNumCaches };

/// One of the six edges of a tetrahedron, as a segment between two cube corners.
struct TetEdge {
  uint8_t a = 0, b = 0;    ///< cube corners, a < b
  uint8_t cache = 0;       ///< Cache id
  uint8_t dx = 0, dy = 0;  ///< offset of the segment's bounding-box minimum in the cell (x, y)
};

struct Tet {
  std::array<uint8_t, 4> corner{};  ///< cube corners, positively oriented in index space
  std::array<TetEdge, 6> edge{};    ///< tet vertex pairs (0,1) (0,2) (0,3) (1,2) (1,3) (2,3)
};

/// Tiling of one of the 16 tetrahedron cases: nothing, a triangle or a quad (cycle of edges),
/// counter-clockwise seen from outside in index space.
struct TetCase {
  uint8_t n = 0;  ///< 0, 3 or 4 edges
  std::array<uint8_t, 4> e{};
};

struct Layout {
  int count = 0;
  std::array<Tet, 6> tets{};
};

constexpr int kTetEdgePairs[6][2] = {{0, 1}, {0, 2}, {0, 3}, {1, 2}, {1, 3}, {2, 3}};

int tetEdgeIndex(int p, int q) {
  if (p > q) std::swap(p, q);
  for (int e = 0; e < 6; ++e)
    if (kTetEdgePairs[e][0] == p && kTetEdgePairs[e][1] == q) return e;
  return -1;
}

bool evenPermutation(const std::array<int, 4>& p) {
  int inv = 0;
  for (int a = 0; a < 4; ++a)
    for (int b = a + 1; b < 4; ++b) inv += p[size_t(a)] > p[size_t(b)];
  return inv % 2 == 0;
}

TetEdge makeTetEdge(int a, int b) {
  if (a > b) std::swap(a, b);
  TetEdge e;
  e.a = uint8_t(a);
  e.b = uint8_t(b);
  const int span = a ^ b, lo = a & b;
  e.dx = uint8_t(cornerBit(lo, 0));
  e.dy = uint8_t(cornerBit(lo, 1));
  const int dz = cornerBit(lo, 2);
  switch (span) {
    case 1: e.cache = dz ? kXHi : kXLo; break;
    case 2: e.cache = dz ? kYHi : kYLo; break;
    case 3: e.cache = dz ? kFzHi : kFzLo; break;  // spans x and y: xy face
    case 4: e.cache = kZ; break;
    case 5: e.cache = kFy; break;  // spans x and z: face of normal y
    case 6: e.cache = kFx; break;  // spans y and z: face of normal x
    default: e.cache = kBody; break;
  }
  return e;
}

Tet makeTet(int c0, int c1, int c2, int c3) {
  std::array<int, 4> c = {c0, c1, c2, c3};
  auto pos = [](int corner) { return Vec3(cornerBit(corner, 0), cornerBit(corner, 1), cornerBit(corner, 2)); };
  const double det = dot(pos(c[1]) - pos(c[0]), cross(pos(c[2]) - pos(c[0]), pos(c[3]) - pos(c[0])));
  if (det < 0) std::swap(c[2], c[3]);
  Tet t;
  for (int v = 0; v < 4; ++v) t.corner[size_t(v)] = uint8_t(c[size_t(v)]);
  for (int e = 0; e < 6; ++e)
    t.edge[size_t(e)] = makeTetEdge(c[size_t(kTetEdgePairs[e][0])], c[size_t(kTetEdgePairs[e][1])]);
  return t;
}

struct Tables {
  std::array<TetCase, 16> cases{};
  Layout five_even, five_odd, six;

  Tables() {
    // Five tetrahedra: central one on the corners of one parity class, plus the four corner
    // tetrahedra of the other class. Even cells use the even corners {0, 3, 5, 6} as the
    // centre, odd cells {1, 2, 4, 7}: in both cases the centre lies on grid points with
    // i + j + k even, so shared faces are split identically.
    auto five = [](Layout& l, int parity) {
      l.count = 5;
      int n = 0, centre[4], k = 0;
      for (int c = 0; c < 8; ++c)
        if (((cornerBit(c, 0) + cornerBit(c, 1) + cornerBit(c, 2)) & 1) == parity) centre[k++] = c;
      l.tets[size_t(n++)] = makeTet(centre[0], centre[1], centre[2], centre[3]);
      for (int c = 0; c < 8; ++c) {
        if (((cornerBit(c, 0) + cornerBit(c, 1) + cornerBit(c, 2)) & 1) == parity) continue;
        l.tets[size_t(n++)] = makeTet(c, c ^ 1, c ^ 2, c ^ 4);
      }
    };
    five(five_even, 0);
    five(five_odd, 1);
    // Six tetrahedra around the main diagonal 0-7: one per axis order (a, b, c), the path
    // 0 -> e_a -> e_a + e_b -> 7.
    six.count = 6;
    const int orders[6][3] = {{0, 1, 2}, {0, 2, 1}, {1, 0, 2}, {1, 2, 0}, {2, 0, 1}, {2, 1, 0}};
    for (int o = 0; o < 6; ++o) {
      const int p1 = 1 << orders[o][0], p2 = p1 | (1 << orders[o][1]);
      six.tets[size_t(o)] = makeTet(0, p1, p2, 7);
    }
    // The 16 cases of a positively oriented tetrahedron (v0, v1, v2, v3).
    for (int m = 0; m < 16; ++m) {
      std::vector<int> in, out;
      for (int v = 0; v < 4; ++v) ((m >> v) & 1 ? in : out).push_back(v);
      TetCase& tc = cases[size_t(m)];
      if (in.size() == 1 || out.size() == 1) {
        // Lone vertex v with (v, o1, o2, o3) an even permutation: the triangle on the edges
        // v-o1, v-o2, v-o3 has v on its negative side, i.e. it faces away from v.
        const bool lone_inside = in.size() == 1;
        const int v = lone_inside ? in[0] : out[0];
        std::vector<int> o = lone_inside ? out : in;
        if (!evenPermutation({v, o[0], o[1], o[2]})) std::swap(o[1], o[2]);
        if (!lone_inside) std::swap(o[1], o[2]);  // face away from the outside vertex: reverse
        tc.n = 3;
        for (int q = 0; q < 3; ++q) tc.e[size_t(q)] = uint8_t(tetEdgeIndex(v, o[size_t(q)]));
      } else if (in.size() == 2) {
        // Inside a, b, outside c, d with (a, b, c, d) even: the cycle a-c, a-d, b-d, b-c
        // faces c and d (checked on the unit tetrahedron).
        const int a = in[0], b = in[1];
        int c = out[0], d = out[1];
        if (!evenPermutation({a, b, c, d})) std::swap(c, d);
        tc.n = 4;
        tc.e = {uint8_t(tetEdgeIndex(a, c)), uint8_t(tetEdgeIndex(a, d)), uint8_t(tetEdgeIndex(b, d)),
                uint8_t(tetEdgeIndex(b, c))};
      }
    }
  }
};

const Tables& tables() {
  static const Tables t;
  return t;
}

template <class T>
class TetMarcher {
 public:
  TetMarcher(const Volume<T>& vol, double tau, const MtOptions& opt)
      : vol_(vol),
        tau_(tau),
        opt_(opt),
        pad_(opt.shell ? 1 : 0),
        gx_(vol.nx() + 2 * pad_),
        gy_(vol.ny() + 2 * pad_),
        gz_(vol.nz() + 2 * pad_) {
    const Vec3& s = vol.spacing();
    // An odd number of negative spacings makes index -> world a reflection.
    flip_ = (s.x < 0) != ((s.y < 0) != (s.z < 0));
    for (int a = 0; a < 3; ++a) axis_sign_[a] = s[a] < 0 ? -1.0 : 1.0;
  }

  Mesh run(MtStats& st) {
    Mesh mesh;
    mesh_ = &mesh;
    if (gx_ < 2 || gy_ < 2 || gz_ < 2) return mesh;
    const Tables& tab = tables();
    const size_t plane = size_t(gx_ * gy_);
    std::vector<uint8_t> in_lo(plane), in_hi(plane);
    for (auto& c : cache_) c.assign(plane, kNone);
    fillInside(0, in_lo);
    for (int64_t gk = 0; gk + 1 < gz_; ++gk) {
      fillInside(gk + 1, in_hi);
      for (int64_t gj = 0; gj + 1 < gy_; ++gj) {
        const size_t r0 = size_t(gj * gx_), r1 = size_t((gj + 1) * gx_);
        for (int64_t gi = 0; gi + 1 < gx_; ++gi) {
          const size_t i0 = size_t(gi), i1 = size_t(gi + 1);
          const unsigned c = unsigned(in_lo[r0 + i0]) | unsigned(in_lo[r0 + i1]) << 1 | unsigned(in_lo[r1 + i0]) << 2 |
                             unsigned(in_lo[r1 + i1]) << 3 | unsigned(in_hi[r0 + i0]) << 4 |
                             unsigned(in_hi[r0 + i1]) << 5 | unsigned(in_hi[r1 + i0]) << 6 |
                             unsigned(in_hi[r1 + i1]) << 7;
          ++st.cells_visited;
          if (c == 0 || c == 255) continue;
          const Layout* layout = &tab.six;
          if (opt_.split == MtOptions::Split::five)
            layout = (((gi + gj + gk - 3 * pad_) & 1) == 0) ? &tab.five_even : &tab.five_odd;
          for (int t = 0; t < layout->count; ++t) {
            const Tet& tet = layout->tets[size_t(t)];
            const unsigned m = ((c >> tet.corner[0]) & 1) | ((c >> tet.corner[1]) & 1) << 1 |
                               ((c >> tet.corner[2]) & 1) << 2 | ((c >> tet.corner[3]) & 1) << 3;
            if (m == 0 || m == 15) continue;
            ++st.transverse_tetrahedra;
            const TetCase& tc = tab.cases[m];
            uint32_t v[4];
            for (int q = 0; q < tc.n; ++q) v[q] = segmentVertex(gi, gj, gk, tet.edge[tc.e[size_t(q)]]);
            if (tc.n == 3) {
              emit(v[0], v[1], v[2]);
            } else if (diag2(v[0], v[2]) <= diag2(v[1], v[3])) {
              emit(v[0], v[1], v[2]);
              emit(v[0], v[2], v[3]);
            } else {
              emit(v[0], v[1], v[3]);
              emit(v[1], v[2], v[3]);
            }
          }
        }
      }
      // Next slab: the top plane becomes the bottom one.
      std::swap(in_lo, in_hi);
      std::swap(cache_[kXLo], cache_[kXHi]);
      std::swap(cache_[kYLo], cache_[kYHi]);
      std::swap(cache_[kFzLo], cache_[kFzHi]);
      for (int id : {int(kXHi), int(kYHi), int(kFzHi), int(kZ), int(kFx), int(kFy), int(kBody)})
        std::fill(cache_[size_t(id)].begin(), cache_[size_t(id)].end(), kNone);
    }
    st.tetrahedra_visited = st.cells_visited * uint64_t(opt_.split == MtOptions::Split::five ? 5 : 6);
    st.triangles = mesh.numTriangles();
    st.vertices = mesh.numVertices();
    return mesh;
  }

 private:
  bool real(int64_t i, int64_t j, int64_t k) const {
    return i >= 0 && j >= 0 && k >= 0 && i < vol_.nx() && j < vol_.ny() && k < vol_.nz();
  }

  void fillInside(int64_t gk, std::vector<uint8_t>& flags) const {
    const int64_t k = gk - pad_;
    for (int64_t gj = 0; gj < gy_; ++gj) {
      const int64_t j = gj - pad_;
      for (int64_t gi = 0; gi < gx_; ++gi) {
        const int64_t i = gi - pad_;
        flags[size_t(gj * gx_ + gi)] = real(i, j, k) && double(vol_.at(i, j, k)) >= tau_ ? 1 : 0;
      }
    }
  }

  void emit(uint32_t a, uint32_t b, uint32_t c) {
    if (flip_) std::swap(b, c);
    mesh_->addTriangle(a, b, c);
  }

  float diag2(uint32_t a, uint32_t b) const {
    const float* p = mesh_->positions.data();
    const float dx = p[3 * a] - p[3 * b], dy = p[3 * a + 1] - p[3 * b + 1], dz = p[3 * a + 2] - p[3 * b + 2];
    return dx * dx + dy * dy + dz * dz;
  }

  /// Index of the vertex on segment e of cell (gi, gj, gk), creating it on first use.
  uint32_t segmentVertex(int64_t gi, int64_t gj, int64_t gk, const TetEdge& e) {
    uint32_t& slot = cache_[e.cache][size_t((gj + e.dy) * gx_ + gi + e.dx)];
    if (slot == kNone) {
      const int64_t a[3] = {gi + cornerBit(e.a, 0) - pad_, gj + cornerBit(e.a, 1) - pad_,
                            gk + cornerBit(e.a, 2) - pad_};
      const int64_t b[3] = {gi + cornerBit(e.b, 0) - pad_, gj + cornerBit(e.b, 1) - pad_,
                            gk + cornerBit(e.b, 2) - pad_};
      slot = makeVertex(a, b);
    }
    return slot;
  }

  /// Outward unit normal of the border for a shell point p (outside the voxel range).
  Vec3 borderNormal(const int64_t p[3]) const {
    const int64_t n[3] = {vol_.nx(), vol_.ny(), vol_.nz()};
    Vec3 d;
    for (int a = 0; a < 3; ++a) d[a] = p[a] < 0 ? -axis_sign_[a] : (p[a] >= n[a] ? axis_sign_[a] : 0.0);
    return normalize(d);
  }

  /// Creates the vertex on the transverse segment from voxel a to voxel b (either may be shell).
  uint32_t makeVertex(const int64_t a[3], const int64_t b[3]) {
    if (mesh_->numVertices() >= size_t(kNone))
      throw InputError("marchingTetrahedra: the mesh exceeds 2^32 - 1 vertices");
    const bool a_real = real(a[0], a[1], a[2]), b_real = real(b[0], b[1], b[2]);
    double t;
    Vec3 n;
    if (!a_real) {  // a is shell (-inf, outside), b is inside: the vertex sits on b
      t = 1;
      n = borderNormal(a);
    } else if (!b_real) {
      t = 0;
      n = borderNormal(b);
    } else {
      const double va = double(vol_.at(a[0], a[1], a[2])), vb = double(vol_.at(b[0], b[1], b[2]));
      // Exactly one end is inside (>= tau), so va != vb.
      t = std::clamp((tau_ - va) / (vb - va), 0.0, 1.0);
      const Vec3 g = vol_.gradient(a[0], a[1], a[2]) * (1 - t) + vol_.gradient(b[0], b[1], b[2]) * t;
      n = normalize(-g);
      if (n == Vec3{}) {  // inside -> outside along the segment, in world space
        const Vec3 ab = cmul(Vec3{double(b[0] - a[0]), double(b[1] - a[1]), double(b[2] - a[2])}, vol_.spacing());
        n = normalize(va >= tau_ ? ab : -ab);
      }
    }
    const Vec3 pa{double(a[0]), double(a[1]), double(a[2])}, pb{double(b[0]), double(b[1]), double(b[2])};
    mesh_->addVertex(vol_.indexToWorld(pa + (pb - pa) * t));
    mesh_->addNormal(n);
    return uint32_t(mesh_->numVertices() - 1);
  }

  const Volume<T>& vol_;
  const double tau_;
  const MtOptions opt_;
  const int64_t pad_, gx_, gy_, gz_;
  bool flip_ = false;
  double axis_sign_[3] = {1, 1, 1};
  Mesh* mesh_ = nullptr;
  std::array<std::vector<uint32_t>, kNumCaches> cache_;
};

}  // namespace

template <class T>
Mesh marchingTetrahedra(const Volume<T>& vol, double threshold, const MtOptions& opt, MtStats* stats) {
  if (std::isnan(threshold)) throw InputError("marchingTetrahedra: threshold is NaN");
  MtStats st;
  Mesh mesh;
  if (!vol.empty()) mesh = TetMarcher<T>(vol, threshold, opt).run(st);
  if (stats) *stats = st;
  return mesh;
}

Mesh marchingTetrahedra(const AnyVolume& vol, double threshold, const MtOptions& opt, MtStats* stats) {
  return std::visit([&](const auto& v) { return marchingTetrahedra(v, threshold, opt, stats); }, vol);
}

template Mesh marchingTetrahedra<uint8_t>(const Volume<uint8_t>&, double, const MtOptions&, MtStats*);
template Mesh marchingTetrahedra<int16_t>(const Volume<int16_t>&, double, const MtOptions&, MtStats*);
template Mesh marchingTetrahedra<uint16_t>(const Volume<uint16_t>&, double, const MtOptions&, MtStats*);
template Mesh marchingTetrahedra<float>(const Volume<float>&, double, const MtOptions&, MtStats*);

}  // namespace voxlab::isosurface
