// Generalised winding numbers, chain boundaries and cone caps (see winding.h).
#include "voxelise/winding.h"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <map>
#include <numeric>
#include <unordered_map>

#include <tbb/parallel_sort.h>

namespace voxlab::voxelise {

double triangleSolidAngle(const Vec3& p, const Vec3& a_, const Vec3& b_, const Vec3& c_) {
  const Vec3 a = a_ - p, b = b_ - p, c = c_ - p;
  const double la = length(a), lb = length(b), lc = length(c);
  const double num = dot(a, cross(b, c));
  const double den = la * lb * lc + dot(a, b) * lc + dot(a, c) * lb + dot(b, c) * la;
  return 2.0 * std::atan2(num, den);
}

double windingNumberBrute(const Mesh& m, const Vec3& p) {
  double s = 0;
  for (size_t t = 0; t < m.numTriangles(); ++t)
    s += triangleSolidAngle(p, m.vertex(m.triangles[3 * t]), m.vertex(m.triangles[3 * t + 1]),
                            m.vertex(m.triangles[3 * t + 2]));
  return s / (4.0 * M_PI);
}

namespace {

/// Welds vertices with bit-identical positions: canonical index per vertex (the first one).
/// By a sort of the vertex indices on (position, index): equal positions form runs whose first
/// element is the lowest index.
std::vector<uint32_t> weld(const Mesh& m) {
  const size_t n = m.numVertices();
  std::vector<uint32_t> order(n);
  std::iota(order.begin(), order.end(), 0u);
  auto key = [&](uint32_t v, int c) { return m.positions[3 * size_t(v) + size_t(c)] + 0.0f; };  // -0 == +0
  tbb::parallel_sort(order.begin(), order.end(), [&](uint32_t a, uint32_t b) {
    for (int c = 0; c < 3; ++c) {
      const float ka = key(a, c), kb = key(b, c);
      if (ka != kb) return ka < kb;
    }
    return a < b;
  });
  std::vector<uint32_t> canon(n);
  for (size_t q = 0; q < n; ++q) {
    const uint32_t v = order[q];
    const bool same = q > 0 && key(v, 0) == key(order[q - 1], 0) && key(v, 1) == key(order[q - 1], 1) &&
                      key(v, 2) == key(order[q - 1], 2);
    canon[v] = same ? canon[order[q - 1]] : v;
  }
  return canon;
}

struct UnionFind {
  std::vector<uint32_t> parent;
  explicit UnionFind(size_t n) : parent(n) { std::iota(parent.begin(), parent.end(), 0u); }
  uint32_t find(uint32_t x) {
    while (parent[x] != x) x = parent[x] = parent[parent[x]];
    return x;
  }
  void unite(uint32_t a, uint32_t b) {
    a = find(a), b = find(b);
    if (a != b) parent[std::max(a, b)] = std::min(a, b);
  }
};

}  // namespace

BoundaryCaps makeBoundaryCaps(const Mesh& m) {
  BoundaryCaps caps;
  const std::vector<uint32_t> canon = weld(m);
  // Net use of each undirected edge (lo, hi): +1 per use lo -> hi, -1 per use hi -> lo; by a
  // sort of the edge uses on their key (ascending keys: a deterministic order).
  std::vector<std::pair<uint64_t, int>> uses;
  uses.reserve(m.numTriangles() * 3);
  for (size_t t = 0; t < m.numTriangles(); ++t)
    for (int e = 0; e < 3; ++e) {
      const uint32_t a = canon[m.triangles[3 * t + e]], b = canon[m.triangles[3 * t + (e + 1) % 3]];
      if (a == b) continue;
      const uint32_t lo = std::min(a, b), hi = std::max(a, b);
      uses.push_back({(uint64_t(lo) << 32) | hi, a < b ? 1 : -1});
    }
  tbb::parallel_sort(uses.begin(), uses.end());
  std::vector<std::pair<uint64_t, int>> edges;
  for (size_t q = 0; q < uses.size();) {
    size_t r = q;
    int n = 0;
    for (; r < uses.size() && uses[r].first == uses[q].first; ++r) n += uses[r].second;
    if (n != 0) edges.push_back({uses[q].first, n});
    q = r;
  }
  if (edges.empty()) return caps;
  UnionFind uf(m.numVertices());
  for (const auto& [k, n] : edges) uf.unite(uint32_t(k >> 32), uint32_t(k & 0xffffffffu));
  std::map<uint32_t, size_t> comp_of_root;
  std::vector<std::vector<size_t>> comp_edges;
  for (size_t e = 0; e < edges.size(); ++e) {
    const uint32_t r = uf.find(uint32_t(edges[e].first >> 32));
    auto it = comp_of_root.find(r);
    if (it == comp_of_root.end()) {
      it = comp_of_root.emplace(r, comp_edges.size()).first;
      comp_edges.emplace_back();
    }
    comp_edges[it->second].push_back(e);
  }
  for (const auto& ce : comp_edges) {
    CapComponent c;
    std::vector<uint32_t> verts;
    for (size_t e : ce) {
      verts.push_back(uint32_t(edges[e].first >> 32));
      verts.push_back(uint32_t(edges[e].first & 0xffffffffu));
    }
    std::sort(verts.begin(), verts.end());
    verts.erase(std::unique(verts.begin(), verts.end()), verts.end());
    Vec3 sum;
    for (uint32_t v : verts) sum += m.vertex(v);
    c.apex = sum / double(verts.size());
    c.apex = Vec3(float(c.apex.x), float(c.apex.y), float(c.apex.z));  // as stored in capMesh()
    for (uint32_t v : verts) c.radius = std::max(c.radius, length(m.vertex(v) - c.apex));
    auto compact = [&](uint32_t v) {  // index of a (canonical) rim vertex among verts
      const uint32_t q = uint32_t(std::lower_bound(verts.begin(), verts.end(), v) - verts.begin());
      return q;
    };
    for (uint32_t v : verts) c.rim_vertices.push_back(m.vertex(v));
    for (size_t e : ce) {
      const uint32_t lo = uint32_t(edges[e].first >> 32), hi = uint32_t(edges[e].first & 0xffffffffu);
      const int n = edges[e].second;
      // Boundary edge a -> b (net n uses); the cap closes it with (apex, b, a).
      const uint32_t ia = n > 0 ? lo : hi, ib = n > 0 ? hi : lo;
      const Vec3 a = m.vertex(ia), b = m.vertex(ib);
      for (int k = 0; k < std::abs(n); ++k) {
        c.triangles.push_back({c.apex, b, a});
        c.triangle_vertices.push_back({compact(ib), compact(ia)});
      }
      c.edges += size_t(std::abs(n));
      c.multiplicity = std::max(c.multiplicity, std::abs(n));
    }
    caps.boundary_edges += c.edges;
    caps.cap_triangles += c.triangles.size();
    caps.components.push_back(std::move(c));
  }
  return caps;
}

namespace {

/// Σ of the solid angles of a component's cone triangles (apex, b, a) seen from p. The half
/// angles atan2(num, den) of consecutive triangles are summed as the argument of a product of
/// complex numbers (den + i num) while that stays exact (both factors in the right half plane,
/// so the argument stays within (−π, π)); one atan2 per run instead of one per triangle.
double coneSolidAngles(const Vec3& p, const CapComponent& c) {
  const Vec3 A = c.apex - p;
  const double la = length(A);
  double acc = 0, zr = 1, zi = 0;
  // Each rim vertex relative to p and its length, once (the same values as per triangle).
  thread_local std::vector<Vec3> rel;
  thread_local std::vector<double> len;
  const bool cached = c.triangle_vertices.size() == c.triangles.size() && !c.rim_vertices.empty();
  if (cached) {
    rel.resize(c.rim_vertices.size());
    len.resize(c.rim_vertices.size());
    for (size_t v = 0; v < c.rim_vertices.size(); ++v) {
      rel[v] = c.rim_vertices[v] - p;
      len[v] = length(rel[v]);
    }
  }
  for (size_t q = 0; q < c.triangles.size(); ++q) {
    const auto& t = c.triangles[q];
    Vec3 B, C;
    double lb, lc;
    if (cached) {
      const auto& iv = c.triangle_vertices[q];
      B = rel[iv[0]];
      C = rel[iv[1]];
      lb = len[iv[0]];
      lc = len[iv[1]];
    } else {
      B = t[1] - p;
      C = t[2] - p;
      lb = length(B);
      lc = length(C);
    }
    const double num = dot(A, cross(B, C));
    const double den = la * lb * lc + dot(A, B) * lc + dot(A, C) * lb + dot(B, C) * la;
    if (zr > 0 && den > 0) {
      const double r = zr * den - zi * num, i = zr * num + zi * den;
      zr = r;
      zi = i;
      const double m = std::max(std::fabs(zr), std::fabs(zi));
      if (m > 1e150 || m < 1e-150) {  // rescale (argument unchanged)
        zr /= m;
        zi /= m;
      }
    } else {
      acc += std::atan2(zi, zr);
      zr = den;
      zi = num;
      if (zr == 0 && zi == 0) zr = 1;  // p on the triangle: contributes 0 (as atan2(0, 0))
    }
  }
  acc += std::atan2(zi, zr);
  return 2.0 * acc;
}

}  // namespace

double BoundaryCaps::winding(const Vec3& p) const {
  double s = 0;
  for (const auto& c : components) s += coneSolidAngles(p, c);
  return s / (4.0 * M_PI);
}

double BoundaryCaps::windingPartial(const Vec3& p, double eps, double& rest) const {
  double s = 0;
  rest = 0;
  for (const auto& c : components) {
    const Vec3 d = p - c.apex;
    const double b = c.multiplicity * capBoundTerm(c.radius, dot(d, d));
    if (b < eps) {
      rest += b;
      continue;
    }
    s += coneSolidAngles(p, c);
  }
  return s / (4.0 * M_PI);
}

double BoundaryCaps::bound(const Vec3& p) const {
  double b = 0;
  for (const auto& c : components) {
    const Vec3 d = p - c.apex;
    b += c.multiplicity * capBoundTerm(c.radius, dot(d, d));
  }
  return b;
}

Mesh BoundaryCaps::capMesh() const {
  Mesh out;
  for (const auto& c : components)
    for (const auto& t : c.triangles) {
      const uint32_t v = uint32_t(out.numVertices());
      out.addVertex(t[0]);
      out.addVertex(t[1]);
      out.addVertex(t[2]);
      out.addTriangle(v, v + 1, v + 2);
    }
  return out;
}

Mesh closeWithCaps(const Mesh& mesh, const BoundaryCaps& caps) {
  Mesh out;
  out.positions = mesh.positions;
  out.triangles = mesh.triangles;
  const Mesh cm = caps.capMesh();
  const uint32_t base = uint32_t(out.numVertices());
  out.positions.insert(out.positions.end(), cm.positions.begin(), cm.positions.end());
  for (uint32_t i : cm.triangles) out.triangles.push_back(base + i);
  return out;
}

}  // namespace voxlab::voxelise
