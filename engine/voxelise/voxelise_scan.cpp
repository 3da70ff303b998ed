// The row scan conversion's triangles, per-slice lists and near caps (voxelise_scan.h).
#include "voxelise/voxelise_scan.h"

#include <algorithm>
#include <cmath>

namespace voxlab::voxelise::voxelise_internal {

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

ScanLists scanLists(const Mesh& mesh, const BoundaryCaps& caps, const VoxeliseOptions& o, int64_t nz) {
  ScanLists s;
  s.tris.reserve(mesh.numTriangles() + caps.cap_triangles);
  ScanTri t;
  for (size_t f = 0; f < mesh.numTriangles(); ++f)
    if (makeScanTri(mesh.vertex(mesh.triangles[3 * f]), mesh.vertex(mesh.triangles[3 * f + 1]),
                    mesh.vertex(mesh.triangles[3 * f + 2]), false, o, t))
      s.tris.push_back(t);
  for (const auto& c : caps.components)
    for (const auto& tri : c.triangles)
      if (makeScanTri(tri[0], tri[1], tri[2], true, o, t)) s.tris.push_back(t);
  s.kstart.assign(size_t(nz) + 1, 0);
  for (const auto& st : s.tris)
    for (int64_t k = st.k0; k <= st.k1; ++k) ++s.kstart[size_t(k) + 1];
  for (int64_t k = 0; k < nz; ++k) s.kstart[size_t(k) + 1] += s.kstart[size_t(k)];
  s.klist.resize(s.kstart.back());
  std::vector<uint32_t> fill(s.kstart.begin(), s.kstart.end() - 1);
  for (uint32_t ti = 0; ti < s.tris.size(); ++ti)
    for (int64_t k = s.tris[ti].k0; k <= s.tris[ti].k1; ++k) s.klist[fill[size_t(k)]++] = ti;
  return s;
}

double nearCaps(const BoundaryCaps& caps, double y, double zk, std::vector<NearCap>& near) {
  near.clear();
  double tail = 0;
  for (const auto& cc : caps.components) {
    const double dy = y - cc.apex.y, dz = zk - cc.apex.z;
    const double dyz2 = dy * dy + dz * dz;
    if (dyz2 < 64 * cc.radius * cc.radius) near.push_back({cc.apex.x, dyz2, cc.radius, cc.multiplicity});
    else tail += cc.multiplicity * capBoundTerm(cc.radius, dyz2);
  }
  return tail;
}

void capRanges(const std::vector<NearCap>& near, double tail, int64_t nx, double x0, double hx,
               std::vector<std::pair<int64_t, int64_t>>& ranges) {
  ranges.clear();
  if (tail >= 0.25) {
    ranges.push_back({0, nx - 1});
    return;
  }
  if (near.empty()) return;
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
    else ranges[m++] = ranges[q];
  }
  ranges.resize(m);
}

}  // namespace voxlab::voxelise::voxelise_internal
