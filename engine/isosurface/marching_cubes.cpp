#include "isosurface/marching_cubes.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <string>
#include <vector>

#include "core/error.h"
#include "isosurface/mc_tables.h"

namespace voxlab::isosurface {

namespace {

constexpr uint32_t kNone = std::numeric_limits<uint32_t>::max();

/// Walks the (optionally virtually padded) grid. Grid point g maps to voxel g - pad; with the
/// shell, grid points outside the voxel range are outside and act as -infinity.
template <class T>
class Marcher {
 public:
  Marcher(const Volume<T>& vol, double tau, const McOptions& opt)
      : vol_(vol), tau_(tau), opt_(opt), pad_(opt.shell ? 1 : 0),
        gx_(vol.nx() + 2 * pad_), gy_(vol.ny() + 2 * pad_), gz_(vol.nz() + 2 * pad_) {
    const Vec3& s = vol.spacing();
    // A world frame with an odd number of negative spacings is a reflection: keep the
    // triangles counter-clockwise seen from outside in world space.
    flip_ = (s.x < 0) != ((s.y < 0) != (s.z < 0));
    for (int a = 0; a < 3; ++a) axis_sign_[a] = s[a] < 0 ? -1.0 : 1.0;
    for (int c = 0; c < 256; ++c) used_edges_[size_t(c)] = mcTransverseEdges(uint8_t(c));
  }

  Mesh run(McStats& st) {
    Mesh mesh;
    mesh_ = &mesh;
    if (gx_ < 2 || gy_ < 2 || gz_ < 2) return mesh;
    const auto& table = mcCaseTable();
    const size_t plane = size_t(gx_ * gy_);
    std::vector<uint8_t> in_lo(plane), in_hi(plane);
    // Edge cache: x and y edges of the slab's bottom and top planes, z edges inside the slab.
    x_lo_.assign(plane, kNone); x_hi_.assign(plane, kNone);
    y_lo_.assign(plane, kNone); y_hi_.assign(plane, kNone);
    z_.assign(plane, kNone);
    fillInside(0, in_lo);
    for (int64_t gk = 0; gk + 1 < gz_; ++gk) {
      fillInside(gk + 1, in_hi);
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
          const McCase& mc = table[c];
          uint32_t v[12];
          const uint16_t used = used_edges_[c];
          for (int e = 0; e < 12; ++e)
            if ((used >> e) & 1) v[e] = edgeVertex(gi, gj, gk, e);
          for (int t = 0; t < mc.ntri; ++t) {
            uint32_t a = v[mc.edges[3 * t]], b = v[mc.edges[3 * t + 1]], d = v[mc.edges[3 * t + 2]];
            if (flip_) std::swap(b, d);
            mesh.addTriangle(a, b, d);
          }
        }
      }
      // Next slab: this top plane becomes the bottom one.
      std::swap(in_lo, in_hi);
      std::swap(x_lo_, x_hi_);
      std::swap(y_lo_, y_hi_);
      std::fill(x_hi_.begin(), x_hi_.end(), kNone);
      std::fill(y_hi_.begin(), y_hi_.end(), kNone);
      std::fill(z_.begin(), z_.end(), kNone);
    }
    if (opt_.normals == McOptions::Normals::mesh) mesh.computeVertexNormals();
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

  /// Index of the vertex on edge e of cell (gi, gj, gk), creating it on first use.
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

  /// Creates the vertex on the grid edge from voxel a = (i, j, k) to a + unit(axis).
  uint32_t makeVertex(int64_t i, int64_t j, int64_t k, int axis) {
    if (mesh_->numVertices() >= size_t(kNone))
      throw InputError("marchingCubes: the mesh exceeds 2^32 - 1 vertices");
    int64_t b[3] = {i, j, k};
    b[axis] += 1;
    const bool a_real = real(i, j, k), b_real = real(b[0], b[1], b[2]);
    double t;
    Vec3 n;
    Vec3 dir;  // outward direction along the edge in world space, unit
    dir[axis] = axis_sign_[axis];
    if (!a_real) {  // a is shell (-inf, outside), b is inside: the vertex sits on b
      t = 1;
      n = -dir;
    } else if (!b_real) {  // b is shell
      t = 0;
      n = dir;
    } else {
      const double va = double(vol_.at(i, j, k)), vb = double(vol_.at(b[0], b[1], b[2]));
      // Exactly one end is inside (>= tau), so va != vb and t lies in [0, 1).
      t = std::clamp((tau_ - va) / (vb - va), 0.0, 1.0);
      if (opt_.normals == McOptions::Normals::gradient) {
        const Vec3 g = vol_.gradient(i, j, k) * (1 - t) + vol_.gradient(b[0], b[1], b[2]) * t;
        n = normalize(-g);
        if (n == Vec3{}) n = va >= tau_ ? dir : -dir;
      }
    }
    Vec3 p{double(i), double(j), double(k)};
    p[axis] += t;
    mesh_->addVertex(vol_.indexToWorld(p));
    if (opt_.normals == McOptions::Normals::gradient) mesh_->addNormal(n);
    return uint32_t(mesh_->numVertices() - 1);
  }

  const Volume<T>& vol_;
  const double tau_;
  const McOptions opt_;
  const int64_t pad_, gx_, gy_, gz_;
  bool flip_ = false;
  double axis_sign_[3] = {1, 1, 1};
  std::array<uint16_t, 256> used_edges_{};
  Mesh* mesh_ = nullptr;
  std::vector<uint32_t> x_lo_, x_hi_, y_lo_, y_hi_, z_;
};

}  // namespace

template <class T>
Mesh marchingCubes(const Volume<T>& vol, double threshold, const McOptions& opt, McStats* stats) {
  if (std::isnan(threshold)) throw InputError("marchingCubes: threshold is NaN");
  McStats st;
  Mesh mesh;
  if (!vol.empty()) mesh = Marcher<T>(vol, threshold, opt).run(st);
  if (stats) *stats = st;
  return mesh;
}

Mesh marchingCubes(const AnyVolume& vol, double threshold, const McOptions& opt, McStats* stats) {
  return std::visit([&](const auto& v) { return marchingCubes(v, threshold, opt, stats); }, vol);
}

template Mesh marchingCubes<uint8_t>(const Volume<uint8_t>&, double, const McOptions&, McStats*);
template Mesh marchingCubes<int16_t>(const Volume<int16_t>&, double, const McOptions&, McStats*);
template Mesh marchingCubes<uint16_t>(const Volume<uint16_t>&, double, const McOptions&, McStats*);
template Mesh marchingCubes<float>(const Volume<float>&, double, const McOptions&, McStats*);

}  // namespace voxlab::isosurface
