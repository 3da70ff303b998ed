// Convex polyhedra from exact vertex sets (see polyhedra.h).
#include "voxelise/polyhedra.h"

#include <algorithm>
#include <cmath>

#include "core/error.h"

namespace voxlab::voxelise {

const std::vector<std::string>& polyhedronNames() {
  static const std::vector<std::string> n = {"tetrahedron",  "cube",        "octahedron",
                                             "dodecahedron", "icosahedron", "truncated_icosahedron"};
  return n;
}

namespace {

const double kPhi = (1.0 + std::sqrt(5.0)) / 2.0;

/// All sign combinations of (a, b, c) (zeros not doubled).
void signs(std::vector<Vec3>& out, double a, double b, double c) {
  for (int sx : {1, -1})
    for (int sy : {1, -1})
      for (int sz : {1, -1}) {
        if ((a == 0 && sx < 0) || (b == 0 && sy < 0) || (c == 0 && sz < 0)) continue;
        out.push_back({sx * a, sy * b, sz * c});
      }
}
/// The three cyclic permutations of every sign combination.
void cyclic(std::vector<Vec3>& out, double a, double b, double c) {
  signs(out, a, b, c);
  signs(out, b, c, a);
  signs(out, c, a, b);
}

std::vector<Vec3> vertexSet(const std::string& name) {
  std::vector<Vec3> v;
  if (name == "tetrahedron") {
    v = {{1, 1, 1}, {1, -1, -1}, {-1, 1, -1}, {-1, -1, 1}};
  } else if (name == "cube") {
    signs(v, 1, 1, 1);
  } else if (name == "octahedron") {
    cyclic(v, 1, 0, 0);
    std::vector<Vec3> u;  // cyclic of (1,0,0) with signs: (±1,0,0), (0,±1,0), (0,0,±1)
    for (const auto& p : v)
      if (std::find(u.begin(), u.end(), p) == u.end()) u.push_back(p);
    v = u;
  } else if (name == "dodecahedron") {
    signs(v, 1, 1, 1);
    cyclic(v, 0, 1 / kPhi, kPhi);
  } else if (name == "icosahedron") {
    cyclic(v, 0, 1, kPhi);
  } else if (name == "truncated_icosahedron") {
    cyclic(v, 0, 1, 3 * kPhi);
    cyclic(v, 1, 2 + kPhi, 2 * kPhi);
    cyclic(v, kPhi, 2, 2 * kPhi + 1);
  } else {
    std::string all;
    for (const auto& n : polyhedronNames()) all += (all.empty() ? "" : ", ") + n;
    throw InputError("polyhedron: unknown shape '" + name + "' (known: " + all + ")");
  }
  return v;
}

}  // namespace

Mesh convexHullPolygons(const std::vector<Vec3>& p) {
  const size_t n = p.size();
  double scale = 0;
  for (const auto& q : p) scale = std::max(scale, length(q));
  const double eps = 1e-9 * std::max(scale, 1.0);
  struct Plane {
    Vec3 n;
    double d;
  };
  std::vector<Plane> planes;
  for (size_t a = 0; a < n; ++a)
    for (size_t b = a + 1; b < n; ++b)
      for (size_t c = b + 1; c < n; ++c) {
        Vec3 nn = cross(p[b] - p[a], p[c] - p[a]);
        const double l = length(nn);
        if (l < eps * scale) continue;
        nn = nn / l;
        double d = dot(nn, p[a]);
        int pos = 0, neg = 0;
        for (size_t q = 0; q < n; ++q) {
          const double s = dot(nn, p[q]) - d;
          pos += s > eps;
          neg += s < -eps;
        }
        if (pos && neg) continue;
        if (pos) {
          nn = -nn;
          d = -d;
        }  // outward: every point on the negative side
        bool dup = false;
        for (const auto& pl : planes)
          if (length(pl.n - nn) < 1e-7 && std::fabs(pl.d - d) < eps) dup = true;
        if (!dup) planes.push_back({nn, d});
      }
  Mesh m;
  for (const auto& q : p) m.addVertex(q);
  for (const auto& pl : planes) {
    std::vector<uint32_t> face;
    Vec3 c;
    for (size_t q = 0; q < n; ++q)
      if (std::fabs(dot(pl.n, p[q]) - pl.d) <= eps) {
        face.push_back(uint32_t(q));
        c += p[q];
      }
    c = c / double(face.size());
    // Sort anticlockwise seen from outside (around the outward normal).
    Vec3 u = normalize(p[face[0]] - c);
    Vec3 w = cross(pl.n, u);
    std::sort(face.begin(), face.end(), [&](uint32_t x, uint32_t y) {
      const Vec3 dx = p[x] - c, dy = p[y] - c;
      return std::atan2(dot(dx, w), dot(dx, u)) < std::atan2(dot(dy, w), dot(dy, u));
    });
    for (size_t k = 1; k + 1 < face.size(); ++k) m.addTriangle(face[0], face[k], face[k + 1]);
  }
  return m;
}

Mesh polyhedron(const std::string& name, double radius, Vec3 centre) {
  std::vector<Vec3> v = vertexSet(name);
  double r = 0;
  for (const auto& q : v) r = std::max(r, length(q));
  for (auto& q : v) q = centre + q * (radius / r);
  Mesh m = convexHullPolygons(v);
  m.computeVertexNormals();
  return m;
}

}  // namespace voxlab::voxelise
