#include "metrics/mesh_topology.h"

#include <algorithm>
#include <array>
#include <numeric>
#include <string>
#include <tuple>
#include <vector>

#include "core/error.h"

namespace voxlab::metrics {

namespace {

struct UnionFind {
  std::vector<uint32_t> parent;
  explicit UnionFind(size_t n) : parent(n) { std::iota(parent.begin(), parent.end(), 0u); }
  uint32_t find(uint32_t x) {
    while (parent[x] != x) {
      parent[x] = parent[parent[x]];
      x = parent[x];
    }
    return x;
  }
  /// True if a and b were in different sets.
  bool unite(uint32_t a, uint32_t b) {
    a = find(a);
    b = find(b);
    if (a == b) return false;
    if (a > b) std::swap(a, b);
    parent[b] = a;
    return true;
  }
};

struct HalfEdge {
  uint32_t lo, hi;
  bool forward;  // traversed lo -> hi
  bool operator<(const HalfEdge& o) const { return std::tie(lo, hi, forward) < std::tie(o.lo, o.hi, o.forward); }
};

/// (vertex, link edge y-z): triangle (v, y, z) seen from v.
struct Corner {
  uint32_t v, y, z;
  bool operator<(const Corner& o) const { return std::tie(v, y, z) < std::tie(o.v, o.y, o.z); }
};

}  // namespace

namespace {

/// Marks the faces to count: non-degenerate, and the first of each set of faces with the
/// same three vertices (a repeated face is a duplicate, not another sheet on its edges).
std::vector<uint8_t> distinctFaces(const Mesh& m, TopologyReport& r) {
  const size_t nt = m.numTriangles(), nv = m.numVertices();
  const auto& tri = m.triangles;
  std::vector<std::pair<std::array<uint32_t, 3>, uint32_t>> keys;
  keys.reserve(nt);
  for (size_t t = 0; t < nt; ++t) {
    std::array<uint32_t, 3> k = {tri[3 * t], tri[3 * t + 1], tri[3 * t + 2]};
    for (uint32_t x : k)
      if (x >= nv)
        throw InputError("meshTopology: triangle " + std::to_string(t) + " references vertex " + std::to_string(x) +
                         " of " + std::to_string(nv));
    if (k[0] == k[1] || k[1] == k[2] || k[0] == k[2]) {
      ++r.degenerate_triangles;
      continue;
    }
    std::sort(k.begin(), k.end());
    keys.push_back({k, uint32_t(t)});
  }
  std::sort(keys.begin(), keys.end());
  std::vector<uint8_t> keep(nt, 0);
  for (size_t i = 0; i < keys.size(); ++i) {
    if (i > 0 && keys[i].first == keys[i - 1].first) ++r.duplicate_triangles;
    else keep[keys[i].second] = 1;
  }
  return keep;
}

}  // namespace

TopologyReport meshTopology(const Mesh& m) {
  TopologyReport r;
  const size_t nt = m.numTriangles(), nv = m.numVertices();
  r.triangles = nt;
  const auto& tri = m.triangles;
  const std::vector<uint8_t> keep = distinctFaces(m, r);

  std::vector<HalfEdge> half;
  std::vector<Corner> corners;
  half.reserve(3 * nt);
  corners.reserve(3 * nt);
  std::vector<uint8_t> referenced(nv, 0), on_nonmanifold_edge(nv, 0);
  UnionFind comp(nv);
  uint64_t faces = 0;
  for (size_t t = 0; t < nt; ++t) {
    if (!keep[t]) continue;
    const uint32_t v[3] = {tri[3 * t], tri[3 * t + 1], tri[3 * t + 2]};
    ++faces;
    for (int i = 0; i < 3; ++i) {
      const uint32_t a = v[i], b = v[(i + 1) % 3];
      half.push_back({std::min(a, b), std::max(a, b), a < b});
      corners.push_back({a, b, v[(i + 2) % 3]});
      referenced[a] = 1;
    }
    comp.unite(v[0], v[1]);
    comp.unite(v[0], v[2]);
    const Vec3 p0 = m.vertex(v[0]);
    if (cross(m.vertex(v[1]) - p0, m.vertex(v[2]) - p0) == Vec3{}) ++r.zero_area_triangles;
  }

  // Edges: groups of equal (lo, hi).
  std::sort(half.begin(), half.end());
  for (size_t i = 0; i < half.size();) {
    size_t j = i, fwd = 0;
    while (j < half.size() && half[j].lo == half[i].lo && half[j].hi == half[i].hi) fwd += half[j++].forward;
    const size_t n = j - i;
    ++r.edges;
    if (n == 1) ++r.boundary_edges;
    else if (n >= 3) {
      ++r.nonmanifold_edges;
      on_nonmanifold_edge[half[i].lo] = on_nonmanifold_edge[half[i].hi] = 1;
    } else if (fwd != 1) ++r.inconsistent_edges;
    i = j;
  }

  // Vertices and components (triangles connected through shared vertices).
  for (size_t x = 0; x < nv; ++x) {
    if (!referenced[x]) continue;
    ++r.vertices;
    if (comp.find(uint32_t(x)) == x) ++r.components;
  }

  // Vertex manifoldness: the neighbourhood of v is a disc (or half-disc) iff its link graph
  // (neighbours of v joined by the opposite edges y-z) is one cycle or one path, i.e. it is
  // connected and no incident edge carries three or more triangles.
  std::sort(corners.begin(), corners.end());
  std::vector<uint32_t> nodes;
  for (size_t i = 0; i < corners.size();) {
    size_t j = i;
    while (j < corners.size() && corners[j].v == corners[i].v) ++j;
    nodes.clear();
    for (size_t c = i; c < j; ++c) {
      nodes.push_back(corners[c].y);
      nodes.push_back(corners[c].z);
    }
    std::sort(nodes.begin(), nodes.end());
    nodes.erase(std::unique(nodes.begin(), nodes.end()), nodes.end());
    auto local = [&](uint32_t x) { return uint32_t(std::lower_bound(nodes.begin(), nodes.end(), x) - nodes.begin()); };
    UnionFind link(nodes.size());
    size_t parts = nodes.size();
    for (size_t c = i; c < j; ++c) parts -= link.unite(local(corners[c].y), local(corners[c].z));
    if (parts > 1 || on_nonmanifold_edge[corners[i].v]) ++r.nonmanifold_vertices;
    i = j;
  }

  r.euler = int64_t(r.vertices) - int64_t(r.edges) + int64_t(faces);
  r.watertight = faces > 0 && r.boundary_edges == 0 && r.nonmanifold_edges == 0 && r.duplicate_triangles == 0;
  r.manifold = r.nonmanifold_edges == 0 && r.nonmanifold_vertices == 0 && r.duplicate_triangles == 0;
  r.oriented = r.inconsistent_edges == 0;
  return r;
}

}  // namespace voxlab::metrics
