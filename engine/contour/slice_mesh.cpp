#include "contour/slice_mesh.h"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <unordered_map>

#include "core/error.h"

namespace voxlab::contour {

std::vector<Polyline> slicePlane(const Mesh& mesh, double z, bool* nonmanifold) {
  if (nonmanifold) *nonmanifold = false;
  const size_t nt = mesh.numTriangles();
  auto above = [&](uint32_t v) { return double(mesh.positions[3 * v + 2]) >= z; };
  auto key = [](uint32_t a, uint32_t b) { return a < b ? (uint64_t(a) << 32 | b) : (uint64_t(b) << 32 | a); };
  auto point = [&](uint64_t k) {
    uint32_t a = uint32_t(k >> 32), b = uint32_t(k & 0xffffffffu);
    double za = mesh.positions[3 * a + 2], zb = mesh.positions[3 * b + 2];
    double t = (z - za) / (zb - za);
    return Vec2d{mesh.positions[3 * a] + t * (double(mesh.positions[3 * b]) - mesh.positions[3 * a]),
                 mesh.positions[3 * a + 1] + t * (double(mesh.positions[3 * b + 1]) - mesh.positions[3 * a + 1])};
  };
  struct Seg {
    uint64_t from, to;  // crossing edges: above -> below, then below -> above in the triangle's order
  };
  std::vector<Seg> segs;
  for (size_t t = 0; t < nt; ++t) {
    const uint32_t* v = &mesh.triangles[3 * t];
    bool u[3] = {above(v[0]), above(v[1]), above(v[2])};
    if (u[0] == u[1] && u[1] == u[2]) continue;
    Seg s{0, 0};
    for (int e = 0; e < 3; ++e) {
      uint32_t a = v[e], b = v[(e + 1) % 3];
      if (u[e] && !u[(e + 1) % 3]) s.from = key(a, b);
      if (!u[e] && u[(e + 1) % 3]) s.to = key(a, b);
    }
    segs.push_back(s);
  }
  std::unordered_map<uint64_t, uint32_t> byFrom, byTo;
  byFrom.reserve(segs.size() * 2);
  byTo.reserve(segs.size() * 2);
  for (uint32_t i = 0; i < segs.size(); ++i) {
    if (!byFrom.emplace(segs[i].from, i).second && nonmanifold) *nonmanifold = true;
    if (!byTo.emplace(segs[i].to, i).second && nonmanifold) *nonmanifold = true;
  }
  std::vector<char> used(segs.size(), 0);
  std::vector<Polyline> out;
  auto walk = [&](uint32_t start) {
    Polyline pl;
    uint32_t cur = start;
    for (;;) {
      used[cur] = 1;
      pl.points.push_back(point(segs[cur].from));
      auto it = byFrom.find(segs[cur].to);
      if (it == byFrom.end()) {
        pl.points.push_back(point(segs[cur].to));
        break;
      }
      if (it->second == start) {
        pl.closed = true;
        break;
      }
      if (used[it->second]) {
        pl.points.push_back(point(segs[cur].to));
        break;
      }
      cur = it->second;
    }
    // Vertices on the plane give repeated points: drop consecutive duplicates.
    std::vector<Vec2d> q;
    for (const auto& p : pl.points)
      if (q.empty() || q.back().x != p.x || q.back().y != p.y) q.push_back(p);
    if (pl.closed && q.size() > 1 && q.front().x == q.back().x && q.front().y == q.back().y) q.pop_back();
    pl.points = std::move(q);
    out.push_back(std::move(pl));
  };
  for (uint32_t i = 0; i < segs.size(); ++i)  // open chains first, from their heads
    if (!used[i] && !byTo.count(segs[i].from)) walk(i);
  for (uint32_t i = 0; i < segs.size(); ++i)
    if (!used[i]) walk(i);
  return out;
}

std::vector<double> planePositions(double zmin, double zmax, double spacing, bool has_first, double first) {
  if (!(spacing > 0) || !std::isfinite(spacing)) throw InputError("slice spacing must be positive and finite");
  if (!std::isfinite(zmin) || !std::isfinite(zmax))
    throw InputError("cannot place slice planes: the mesh's z extent [" + std::to_string(zmin) + ", " +
                     std::to_string(zmax) + "] is not finite");
  if (has_first && !std::isfinite(first)) throw InputError("slice plane 'first' must be finite");
  const double z0 = has_first ? first : 0.5 * (zmin + zmax) + 0.5 * spacing;
  // Plane k sits at z0 + k * spacing; the planes strictly inside (zmin, zmax) have k in
  // [k0, k1]. The count is bounded before the loop, which runs over integers so it always ends
  // (a double counter stops advancing past 2^53).
  constexpr double kMaxPlanes = 1000000;
  const double k0 = std::floor((zmin - z0) / spacing) - 1, k1 = std::ceil((zmax - z0) / spacing) + 1;
  if (!(k1 - k0 <= kMaxPlanes + 4)) throw InputError("more than a million slice planes: spacing too small");
  std::vector<double> z;
  const int64_t n = int64_t(k1 - k0);
  for (int64_t i = 0; i <= n; ++i) {
    const double p = z0 + (k0 + double(i)) * spacing;
    if (p >= zmax) break;
    if (p > zmin) z.push_back(p);
  }
  if (z.size() > size_t(kMaxPlanes)) throw InputError("more than a million slice planes: spacing too small");
  return z;
}

ContourStack sliceMesh(const Mesh& mesh, double spacing, bool has_first, double first, size_t* dropped) {
  if (mesh.empty()) throw InputError("contour.slice_mesh: the mesh is empty");
  auto [lo, hi] = mesh.bounds();
  ContourStack st;
  size_t drop = 0;
  for (double z : planePositions(lo.z, hi.z, spacing, has_first, first)) {
    bool nm = false;
    auto lines = slicePlane(mesh, z, &nm);
    std::ostringstream where;
    where << "plane z = " << z;
    if (nm) throw InputError("contour.slice_mesh: the mesh is non-manifold at " + where.str());
    ContourSlice s;
    s.z = z;
    for (auto& l : lines) {
      if (!l.closed)
        throw InputError("contour.slice_mesh: the cut at " + where.str() + " is open (the mesh has holes)");
      if (l.points.size() < 3) {
        ++drop;
        continue;
      }
      Contour c;
      c.points = std::move(l.points);
      c.name = where.str() + " loop " + std::to_string(s.contours.size());
      s.contours.push_back(std::move(c));
    }
    if (!s.contours.empty()) st.slices.push_back(std::move(s));
  }
  if (dropped) *dropped = drop;
  if (st.slices.empty()) throw InputError("contour.slice_mesh: no plane cuts the mesh (spacing too large?)");
  return st;
}

}  // namespace voxlab::contour
