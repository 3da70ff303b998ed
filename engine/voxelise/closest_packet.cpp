// Packet closest-distance BVH: binned-SAH build, triangle precomputation, kernel dispatch.
// See closest_packet.h. Compiled with -ffp-contract=off (CMakeLists.txt), as is the AVX2 kernel.
#include "voxelise/closest_packet.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>

#include "core/cpu.h"
#include "core/error.h"

#define VOXLAB_PK_NS generic
#define VOXLAB_PK_ENTRY queryGeneric
#include "voxelise/closest_packet_kernel.inc"
#undef VOXLAB_PK_NS
#undef VOXLAB_PK_ENTRY

namespace voxlab::voxelise {

namespace packet_kernel {
double pairDistance2(const Tri& t, double x, double y, double z) {
  return generic::pairs4(t, generic::bc4(x), generic::bc4(y), generic::bc4(z))[0];
}
}  // namespace packet_kernel

namespace {

float floatDown(double v) {
  float f = float(v);
  if (double(f) > v) f = std::nextafter(f, -std::numeric_limits<float>::infinity());
  return f;
}
float floatUp(double v) {
  float f = float(v);
  if (double(f) < v) f = std::nextafter(f, std::numeric_limits<float>::infinity());
  return f;
}

struct Box {
  double lo[3] = {std::numeric_limits<double>::infinity(), std::numeric_limits<double>::infinity(),
                  std::numeric_limits<double>::infinity()};
  double hi[3] = {-std::numeric_limits<double>::infinity(), -std::numeric_limits<double>::infinity(),
                  -std::numeric_limits<double>::infinity()};
  void grow(const double* p) {
    for (int a = 0; a < 3; ++a) {
      lo[a] = std::min(lo[a], p[a]);
      hi[a] = std::max(hi[a], p[a]);
    }
  }
  void grow(const Box& b) {
    for (int a = 0; a < 3; ++a) {
      lo[a] = std::min(lo[a], b.lo[a]);
      hi[a] = std::max(hi[a], b.hi[a]);
    }
  }
  double area() const {
    const double x = hi[0] - lo[0], y = hi[1] - lo[1], z = hi[2] - lo[2];
    return x < 0 ? 0 : x * y + y * z + z * x;
  }
};

struct BuildItem {
  Box box;
  double c[3];
  uint32_t id;
};

struct Builder {
  std::vector<BuildItem>& items;
  std::vector<packet_kernel::Node>& nodes;
  std::vector<packet_kernel::Cylinder>& cyls;
  const std::vector<std::array<double, 9>>& verts;  ///< per mesh triangle, relative to the centre
  int leaf;
  double slack;  ///< absolute inflation of the cylinders (rounding)
  int max_depth = 0;
  size_t cylinders = 0;

  /// A cylinder around the triangles of [b, e) when they are flat enough for it to help.
  void cylinder(size_t b, size_t e, uint32_t me) {
    double n[3] = {0, 0, 0}, c[3] = {0, 0, 0};
    for (size_t i = b; i < e; ++i) {
      const auto& v = verts[items[i].id];
      const Vec3 p0(v[0], v[1], v[2]), p1(v[3], v[4], v[5]), p2(v[6], v[7], v[8]);
      const Vec3 cr = cross(p1 - p0, p2 - p0);
      n[0] += cr.x;
      n[1] += cr.y;
      n[2] += cr.z;
      for (int a = 0; a < 3; ++a) c[a] += (v[a] + v[3 + a] + v[6 + a]) / 3;
    }
    const double nl = std::sqrt(n[0] * n[0] + n[1] * n[1] + n[2] * n[2]);
    if (!(nl > 0)) return;
    const Vec3 nu(n[0] / nl, n[1] / nl, n[2] / nl);
    const Vec3 cc(c[0] / double(e - b), c[1] / double(e - b), c[2] / double(e - b));
    // Half height t and radius r of the cylinder about (centre, axis) holding every vertex.
    auto extent = [&](const Vec3& centre, const Vec3& axis, double& t, double& r) {
      t = r = 0;
      for (size_t i = b; i < e; ++i) {
        const auto& v = verts[items[i].id];
        for (int k = 0; k < 3; ++k) {
          const Vec3 d = Vec3(v[3 * k], v[3 * k + 1], v[3 * k + 2]) - centre;
          const double h = dot(d, axis);
          t = std::max(t, std::fabs(h));
          r = std::max(r, length(d - axis * h));
        }
      }
    };
    double t, r;
    extent(cc, nu, t, r);
    if (!(t < 0.5 * r)) return;  // not flat: the box is as good
    packet_kernel::Cylinder& cy = cyls[me];
    // float centre and normal: the cylinder about the rounded axis must still hold the triangles
    for (int a = 0; a < 3; ++a) { cy.c[a] = float(a == 0 ? cc.x : a == 1 ? cc.y : cc.z); }
    cy.n[0] = float(nu.x);
    cy.n[1] = float(nu.y);
    cy.n[2] = float(nu.z);
    const Vec3 fc(cy.c[0], cy.c[1], cy.c[2]), fn(cy.n[0], cy.n[1], cy.n[2]);
    double ft, fr;
    extent(fc, fn, ft, fr);
    cy.t = floatUp(ft * (1 + 1e-6) + slack);
    cy.r = floatUp(fr * (1 + 1e-6) + slack);
    nodes[me].count |= packet_kernel::kHasCylinder;
    ++cylinders;
  }

  uint32_t build(size_t b, size_t e, int depth) {
    max_depth = std::max(max_depth, depth);
    Box box, cb;
    for (size_t i = b; i < e; ++i) {
      box.grow(items[i].box);
      cb.grow(items[i].c);
    }
    const uint32_t me = uint32_t(nodes.size());
    nodes.push_back({});
    auto setBox = [&](packet_kernel::Node& nd) {
      for (int a = 0; a < 3; ++a) {
        nd.lo[a] = floatDown(box.lo[a]);
        nd.hi[a] = floatUp(box.hi[a]);
      }
    };
    const size_t n = e - b;
    cyls.push_back({});
    if (n <= size_t(leaf)) {
      setBox(nodes[me]);
      nodes[me].first_or_second = uint32_t(b);
      nodes[me].count = uint32_t(n);
      cylinder(b, e, me);
      return me;
    }
    size_t mid = b;
    // Binned SAH over the centroid box (16 bins per axis); object median beyond depth 40 or
    // when every centroid coincides.
    int best_axis = -1;
    int best_bin = 0;
    double best_cost = std::numeric_limits<double>::infinity();
    constexpr int kBins = 16;
    if (depth < 40) {
      for (int a = 0; a < 3; ++a) {
        const double ext = cb.hi[a] - cb.lo[a];
        if (!(ext > 0)) continue;
        Box bb[kBins];
        size_t cnt[kBins] = {};
        for (size_t i = b; i < e; ++i) {
          int k = int((items[i].c[a] - cb.lo[a]) / ext * kBins);
          k = std::clamp(k, 0, kBins - 1);
          bb[k].grow(items[i].box);
          ++cnt[k];
        }
        Box rb[kBins];
        size_t rc[kBins];
        Box acc;
        size_t ac = 0;
        for (int k = kBins - 1; k >= 0; --k) {
          acc.grow(bb[k]);
          ac += cnt[k];
          rb[k] = acc;
          rc[k] = ac;
        }
        Box lacc;
        size_t lc = 0;
        for (int k = 0; k + 1 < kBins; ++k) {
          lacc.grow(bb[k]);
          lc += cnt[k];
          if (lc == 0 || rc[k + 1] == 0) continue;
          const double cost = double(lc) * lacc.area() + double(rc[k + 1]) * rb[k + 1].area();
          if (cost < best_cost) {
            best_cost = cost;
            best_axis = a;
            best_bin = k;
          }
        }
      }
    }
    if (best_axis >= 0) {
      const int a = best_axis;
      const double ext = cb.hi[a] - cb.lo[a];
      auto it = std::partition(items.begin() + long(b), items.begin() + long(e), [&](const BuildItem& t) {
        int k = std::clamp(int((t.c[a] - cb.lo[a]) / ext * kBins), 0, kBins - 1);
        return k <= best_bin;
      });
      mid = size_t(it - items.begin());
    }
    if (best_axis < 0 || mid == b || mid == e) {
      int a = 0;
      for (int q = 1; q < 3; ++q)
        if (cb.hi[q] - cb.lo[q] > cb.hi[a] - cb.lo[a]) a = q;
      mid = b + n / 2;
      std::nth_element(
          items.begin() + long(b), items.begin() + long(mid), items.begin() + long(e),
          [&](const BuildItem& x, const BuildItem& y) { return x.c[a] < y.c[a] || (x.c[a] == y.c[a] && x.id < y.id); });
    }
    build(b, mid, depth + 1);
    const uint32_t second = build(mid, e, depth + 1);
    setBox(nodes[me]);
    nodes[me].first_or_second = second;
    nodes[me].count = 0;
    if (n <= 8 * size_t(leaf)) cylinder(b, e, me);
    return me;
  }
};

}  // namespace

const char* ClosestPacketBVH::kernelName() { return cpuHasAvx2() ? "avx2" : "generic"; }

bool ClosestPacketBVH::kernelAvailable(Kernel k) { return k == Kernel::Avx2 ? cpuHasAvx2() : true; }

ClosestPacketBVH::ClosestPacketBVH(const Mesh& mesh, int leaf_size) {
  if (mesh.empty()) throw InputError("ClosestPacketBVH: the mesh has no triangles");
  leaf_size = std::clamp(leaf_size, 1, 16);
  ntri_ = mesh.numTriangles();
  const auto [lo, hi] = mesh.bounds();
  const Vec3 c = (lo + hi) * 0.5;
  centre_[0] = c.x;
  centre_[1] = c.y;
  centre_[2] = c.z;
  radius_ = length(hi - lo) * 0.5;
  std::vector<BuildItem> items(ntri_);
  std::vector<std::array<double, 9>> verts(ntri_);
  auto rel = [&](uint32_t v, double* out) {
    for (int a = 0; a < 3; ++a) out[a] = double(mesh.positions[3 * size_t(v) + size_t(a)]) - centre_[a];
  };
  for (size_t t = 0; t < ntri_; ++t) {
    double p[3][3];
    for (int k = 0; k < 3; ++k) rel(mesh.triangles[3 * t + size_t(k)], p[k]);
    for (int k = 0; k < 3; ++k)
      for (int a = 0; a < 3; ++a) verts[t][size_t(3 * k + a)] = p[k][a];
    BuildItem& it = items[t];
    for (int k = 0; k < 3; ++k) it.box.grow(p[k]);
    for (int a = 0; a < 3; ++a) it.c[a] = (p[0][a] + p[1][a] + p[2][a]) / 3;
    it.id = uint32_t(t);
  }
  nodes_.reserve(2 * ntri_ / size_t(leaf_size) + 16);
  cyls_.reserve(nodes_.capacity());
  Builder bld{items, nodes_, cyls_, verts, leaf_size, 1e-6 * radius_};
  bld.build(0, ntri_, 1);
  depth_ = bld.max_depth;
  cylinders_ = bld.cylinders;
  tris_.resize(ntri_);
  trisf_.resize(ntri_);
  discs_.resize(ntri_);
  slot_.resize(ntri_);
  for (size_t k = 0; k < ntri_; ++k) {
    const uint32_t t = items[k].id;
    slot_[t] = uint32_t(k);
    Tri& T = tris_[k];
    rel(mesh.triangles[3 * size_t(t)], T.a);
    rel(mesh.triangles[3 * size_t(t) + 1], T.b);
    rel(mesh.triangles[3 * size_t(t) + 2], T.c);
    const Vec3 a(T.a[0], T.a[1], T.a[2]), b(T.b[0], T.b[1], T.b[2]), cc(T.c[0], T.c[1], T.c[2]);
    const Vec3 ab = b - a, bc = cc - b, ca = a - cc;
    auto put = [](double* d, const Vec3& v) {
      d[0] = v.x;
      d[1] = v.y;
      d[2] = v.z;
    };
    put(T.ab, ab);
    put(T.bc, bc);
    put(T.ca, ca);
    auto inv = [](const Vec3& v) {
      const double l2 = dot(v, v);
      return l2 > 0 ? 1.0 / l2 : 0.0;
    };
    T.inv_ab = inv(ab);
    T.inv_bc = inv(bc);
    T.inv_ca = inv(ca);
    const Vec3 n = cross(ab, cc - a);
    const double nl = length(n);
    const double scale = std::max({length(ab), length(bc), length(ca)});
    const bool degenerate = !(nl > 1e-14 * scale * scale) || scale == 0;  // as PreparedTriangle
    const Vec3 nu = degenerate ? Vec3(0, 0, 0) : n / nl;
    put(T.nu, nu);
    put(T.nab, cross(nu, ab));
    put(T.nbc, cross(nu, bc));
    put(T.nca, cross(nu, ca));
    T.face = degenerate ? 0.0 : 1.0;
    TriF& F = trisf_[k];
    for (int q = 0; q < 3; ++q) {
      F.a[q] = float(T.a[q]);
      F.b[q] = float(T.b[q]);
      F.c[q] = float(T.c[q]);
      F.ab[q] = float(T.ab[q]);
      F.bc[q] = float(T.bc[q]);
      F.ca[q] = float(T.ca[q]);
      F.nu[q] = float(T.nu[q]);
      F.nab[q] = float(T.nab[q]);
      F.nbc[q] = float(T.nbc[q]);
      F.nca[q] = float(T.nca[q]);
      F.pad[q] = 0;
    }
    auto finiteF = [](double v) {
      const float f = float(v);
      return std::isfinite(f) ? f : 0.f;
    };
    F.inv_ab = finiteF(T.inv_ab);
    F.inv_bc = finiteF(T.inv_bc);
    F.inv_ca = finiteF(T.inv_ca);
    F.face = float(T.face);
    {
      Disc& D = discs_[k];
      const Vec3 sc = (a + b + cc) / 3.0;
      const double r = std::max({length(a - sc), length(b - sc), length(cc - sc)});
      D.sc[0] = float(sc.x);
      D.sc[1] = float(sc.y);
      D.sc[2] = float(sc.z);
      const double off = length(sc - Vec3(D.sc[0], D.sc[1], D.sc[2]));
      D.sr = floatUp((r + off) * (1 + 1e-6) + 1e-7 * radius_);
      for (int q = 0; q < 3; ++q) D.nu[q] = F.nu[q];
      D.pad = 0;
    }
    T.id = t;
    T.pad = 0;
  }
}

void ClosestPacketBVH::query(int n, const double* x, const double* y, const double* z, const double* bound,
                             const uint32_t* seeds, int nseeds, double* dist, uint32_t* tri, Counters& c,
                             Kernel kernel) const {
  if (n <= 0) return;
  if (n > kMaxLanes) throw InputError("ClosestPacketBVH::query: at most 64 points per packet");
  for (int s = 0; seeds && s < nseeds; ++s)
    if (seeds[s] >= ntri_) throw InputError("ClosestPacketBVH::query: seed triangle index out of range");
  alignas(64) double rx[kMaxLanes], ry[kMaxLanes], rz[kMaxLanes], b2[kMaxLanes], d2[kMaxLanes];
  double far = 0;
  for (int l = 0; l < n; ++l) {
    rx[l] = x[l] - centre_[0];
    ry[l] = y[l] - centre_[1];
    rz[l] = z[l] - centre_[2];
    far = std::max({far, std::fabs(rx[l]), std::fabs(ry[l]), std::fabs(rz[l])});
    if (bound) b2[l] = bound[l] < std::numeric_limits<double>::infinity() ? bound[l] * bound[l] : bound[l];
  }
  packet_kernel::QueryArgs a{};
  a.nodes = nodes_.data();
  a.cyls = cyls_.data();
  a.tris = tris_.data();
  a.trisf = trisf_.data();
  a.discs = discs_.data();
  a.slot = slot_.data();
  a.n = n;
  a.x = rx;
  a.y = ry;
  a.z = rz;
  a.bound2 = bound ? b2 : nullptr;
  a.seeds = seeds;
  a.nseeds = seeds ? nseeds : 0;
  // float boxes and points: relative rounding ~6e-8 of the coordinates; 1e-5 of the scene scale
  // is a generous absolute slack on the bound of the box test (it only costs visits).
  a.margin = 1e-5 * (radius_ + 2 * far);
  a.d2 = d2;
  a.tri = tri;
  if (kernel == Kernel::Auto) kernel = cpuHasAvx2() ? Kernel::Avx2 : Kernel::Generic;
  if (!kernelAvailable(kernel)) throw InputError("ClosestPacketBVH::query: this CPU has no AVX2");
  if (kernel == Kernel::Avx2) packet_kernel::queryAvx2(a);
  else packet_kernel::queryGeneric(a);
  for (int l = 0; l < n; ++l) dist[l] = std::sqrt(d2[l]);
  c.nodes += a.nodes_visited;
  c.tests += a.tests;
  c.pairs += a.pairs;
  c.exact += a.exact;
}

double ClosestPacketBVH::distance(uint32_t t, const Vec3& p) const {
  return std::sqrt(
      packet_kernel::pairDistance2(tris_[slot_.at(t)], p.x - centre_[0], p.y - centre_[1], p.z - centre_[2]));
}

double ClosestPacketBVH::closestDistance(const Vec3& p, uint32_t* tri) const {
  double d = 0;
  uint32_t t = kNone;
  Counters c;
  query(1, &p.x, &p.y, &p.z, nullptr, nullptr, 0, &d, &t, c);
  if (tri) *tri = t;
  return d;
}

}  // namespace voxlab::voxelise
