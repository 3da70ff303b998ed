// Generalised winding numbers, chain boundaries and cone caps (see winding.h).
#include "voxelise/winding.h"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <limits>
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

/// The chain boundary: each undirected edge (lo, hi) of canonical vertices with its net use n != 0
/// (+1 per use lo -> hi, −1 per use hi -> lo), by a sort of the edge uses on their key (ascending
/// keys: a deterministic order).
std::vector<std::pair<uint64_t, int>> chainBoundary(const Mesh& m, const std::vector<uint32_t>& canon) {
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
  return edges;
}

}  // namespace

BoundaryCaps makeBoundaryCaps(const Mesh& m) {
  BoundaryCaps caps;
  const std::vector<uint32_t> canon = weld(m);
  const std::vector<std::pair<uint64_t, int>> edges = chainBoundary(m, canon);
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

std::vector<std::array<Vec3, 3>> halvingCapTriangles(const Mesh& m, size_t* boundary_edges) {
  const std::vector<uint32_t> canon = weld(m);
  const std::vector<std::pair<uint64_t, int>> edges = chainBoundary(m, canon);
  // Directed edges with multiplicity, sorted by tail: out-edges of each vertex are a run.
  std::vector<std::pair<uint32_t, uint32_t>> dir;
  for (const auto& [k, n] : edges) {
    const uint32_t lo = uint32_t(k >> 32), hi = uint32_t(k & 0xffffffffu);
    for (int q = 0; q < std::abs(n); ++q) dir.push_back(n > 0 ? std::make_pair(lo, hi) : std::make_pair(hi, lo));
  }
  if (boundary_edges) *boundary_edges = dir.size();
  std::sort(dir.begin(), dir.end());
  std::vector<bool> used(dir.size(), false);
  std::unordered_map<uint32_t, size_t> next_out;  // first possibly unused out-edge of a vertex
  auto firstOut = [&](uint32_t v) {
    auto it = next_out.find(v);
    size_t q = it != next_out.end() ? it->second
                                    : size_t(std::lower_bound(dir.begin(), dir.end(), std::make_pair(v, 0u)) - dir.begin());
    while (q < dir.size() && dir[q].first == v && used[q]) ++q;
    next_out[v] = q;
    return q < dir.size() && dir[q].first == v ? q : dir.size();
  };
  std::vector<std::array<Vec3, 3>> tris;
  std::vector<uint32_t> loop;
  for (size_t e0 = 0; e0 < dir.size(); ++e0) {
    if (used[e0]) continue;
    // A closed walk: every vertex of a chain boundary has as many in- as out-edges, so leaving
    // each vertex by an unused out-edge returns to the start.
    loop.clear();
    size_t e = e0;
    while (e < dir.size()) {
      used[e] = true;
      loop.push_back(dir[e].first);
      if (dir[e].second == dir[e0].first) break;
      e = firstOut(dir[e].second);
    }
    // Halving: the run v_a .. v_b closed by the chord v_b -> v_a is the triangle (v_a, v_b, v_m)
    // plus the runs a..m and m..b; the whole loop is the runs 0..n/2 and n/2..n (v_n = v_0).
    const size_t n = loop.size();
    std::vector<std::pair<size_t, size_t>> todo{{0, n / 2}, {n / 2, n}};
    while (!todo.empty()) {
      const auto [a, b] = todo.back();
      todo.pop_back();
      if (b - a < 2) continue;
      const size_t mid = (a + b) / 2;
      tris.push_back({m.vertex(loop[a % n]), m.vertex(loop[b % n]), m.vertex(loop[mid])});
      todo.push_back({mid, b});
      todo.push_back({a, mid});
    }
  }
  return tris;
}

// ---- Hierarchical fast winding number ----

namespace {

constexpr uint32_t kLeafSize = 8;
constexpr double kInv4Pi = 1.0 / (4.0 * M_PI);

Vec3 areaVector(const std::array<Vec3, 3>& t) { return cross(t[1] - t[0], t[2] - t[0]) * 0.5; }
Vec3 centroid(const std::array<Vec3, 3>& t) { return (t[0] + t[1] + t[2]) / 3.0; }

}  // namespace

FastWinding::FastWinding(std::vector<std::array<Vec3, 3>> triangles) : tris_(std::move(triangles)) {
  if (tris_.empty()) return;
  nodes_.reserve(2 * (tris_.size() / kLeafSize + 1));
  build(0, uint32_t(tris_.size()));
}

uint32_t FastWinding::build(uint32_t first, uint32_t count) {
  const uint32_t id = uint32_t(nodes_.size());
  nodes_.emplace_back();
  // Moments: area-weighted centroid, Σ area vectors, then the ball and the first-order moment.
  Node nd;
  Vec3 wsum, lo = centroid(tris_[first]), hi = lo;
  double area = 0;
  for (uint32_t t = first; t < first + count; ++t) {
    const Vec3 av = areaVector(tris_[t]);
    const double a = length(av);
    const Vec3 ct = centroid(tris_[t]);
    nd.n += av;
    wsum += ct * a;
    area += a;
    lo = vmin(lo, ct);
    hi = vmax(hi, ct);
  }
  nd.area = area;
  nd.c = area > 0 ? wsum / area : (lo + hi) * 0.5;
  for (uint32_t t = first; t < first + count; ++t) {
    double far = 0;
    for (const Vec3& v : tris_[t]) far = std::max(far, length(v - nd.c));
    nd.r = std::max(nd.r, far);
    nd.m += length(areaVector(tris_[t])) * far;
  }
  nd.r *= 1 + 1e-12;  // the ball holds every vertex despite rounding
  nd.m *= 1 + 1e-12;
  if (count <= kLeafSize) {
    nd.first = first;
    nd.count = count;
  } else {
    // Median split along the longest axis of the centroids' box (ties by position in the list:
    // deterministic).
    const Vec3 ext = hi - lo;
    const int axis = ext.x >= ext.y && ext.x >= ext.z ? 0 : ext.y >= ext.z ? 1 : 2;
    auto key = [axis](const std::array<Vec3, 3>& t) {
      const Vec3 c = centroid(t);
      return axis == 0 ? c.x : axis == 1 ? c.y : c.z;
    };
    const uint32_t half = count / 2;
    std::stable_sort(tris_.begin() + first, tris_.begin() + first + count,
                     [&](const auto& a, const auto& b) { return key(a) < key(b); });
    nd.left = build(first, half);
    nd.right = build(first + half, count - half);
  }
  nodes_[id] = nd;
  return id;
}

double FastWinding::evaluate(const Vec3& p, double beta, double& err) const {
  err = 0;
  if (nodes_.empty()) return 0;
  double w = 0, omega = 0;
  uint32_t stack[128];
  int top = 0;
  stack[top++] = 0;
  while (top > 0) {
    const Node& nd = nodes_[stack[--top]];
    const Vec3 d = nd.c - p;
    const double dist = length(d);
    if (dist > beta * nd.r && dist > nd.r) {
      w += dot(nd.n, d) / (dist * dist * dist);
      const double g = dist - nd.r;
      err += 2 * nd.m / (g * g * g);
    } else if (nd.count > 0) {
      for (uint32_t t = nd.first; t < nd.first + nd.count; ++t)
        omega += triangleSolidAngle(p, tris_[t][0], tris_[t][1], tris_[t][2]);
    } else {
      stack[top++] = nd.left;
      stack[top++] = nd.right;
    }
  }
  err *= kInv4Pi;
  return w * kInv4Pi + omega * kInv4Pi;
}

double FastWinding::boundInBall(const Vec3& c, double h, double beta, double limit) const {
  constexpr double inf = std::numeric_limits<double>::infinity();
  if (nodes_.empty()) return 0;
  double b = 0;
  uint32_t stack[128];
  int top = 0;
  stack[top++] = 0;
  while (top > 0) {
    const Node& nd = nodes_[stack[--top]];
    const double dist = length(nd.c - c) - h;  // from the nearest point of the ball
    if (dist > beta * nd.r && dist > nd.r) {
      const double g = dist - nd.r;
      b += (length(nd.n) / (dist * dist) + 2 * nd.m / (g * g * g)) * kInv4Pi;
    } else if (nd.count > 0) {
      // A flat triangle subtends at most area / (nearest distance)², and never more than 2π.
      for (uint32_t t = nd.first; t < nd.first + nd.count; ++t) {
        const auto& tr = tris_[t];
        const Vec3 ct = centroid(tr);
        double rt = 0;
        for (const Vec3& v : tr) rt = std::max(rt, length(v - ct));
        const double g = length(ct - c) - h - rt * (1 + 1e-12);
        if (!(g > 0)) return inf;
        b += std::min(length(areaVector(tr)) / (g * g), 2 * M_PI) * kInv4Pi;
      }
    } else {
      stack[top++] = nd.left;
      stack[top++] = nd.right;
    }
    if (b >= limit) return inf;
  }
  return b;
}

double FastWinding::exact(const Vec3& p) const {
  double s = 0;
  for (const auto& t : tris_) s += triangleSolidAngle(p, t[0], t[1], t[2]);
  return s * kInv4Pi;
}

FastWinding capWindingTree(const BoundaryCaps& caps) {
  std::vector<std::array<Vec3, 3>> tris;
  tris.reserve(caps.cap_triangles);
  for (const auto& c : caps.components) tris.insert(tris.end(), c.triangles.begin(), c.triangles.end());
  return FastWinding(std::move(tris));
}

}  // namespace voxlab::voxelise
