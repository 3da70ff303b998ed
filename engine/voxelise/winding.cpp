// Generalised winding numbers, chain boundaries and cone caps (see winding.h).
#include "voxelise/winding.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <cstring>
#include <map>
#include <numeric>
#include <unordered_map>

#include <tbb/combinable.h>
#include <tbb/parallel_for.h>
#include <tbb/parallel_sort.h>

#include "voxelise/triangle_distance.h"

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

double capDecisiveWinding(const BoundaryCaps& caps, const Vec3& p, int wind, double& slack) {
  double rest = 0;
  const double ws = double(wind) - caps.windingPartial(p, 0.02, rest);
  if (std::fabs(std::fabs(ws) - 0.5) > 2 * rest) {
    slack = 2 * rest + 1e-9;
    return ws;
  }
  slack = 1e-9;
  return double(wind) - caps.winding(p);
}

RimBound::RimBound(const BoundaryCaps& caps) {
  for (const auto& comp : caps.components) {
    Component rc;
    rc.apex = comp.apex;
    rc.radius = comp.radius;
    std::vector<std::pair<uint64_t, Edge>> keyed;
    for (const auto& tri : comp.triangles) {
      const double len = length(tri[2] - tri[1]);
      const Vec3 m = (tri[1] + tri[2]) * 0.5 - comp.apex;
      const double sc = comp.radius > 0 ? 1023.0 / (2 * comp.radius) : 0.0;
      auto q = [&](double w) { return uint64_t(std::clamp((w + comp.radius) * sc, 0.0, 1023.0)); };
      const uint64_t qx = q(m.x), qy = q(m.y), qz = q(m.z);
      uint64_t key = 0;
      for (int bit = 0; bit < 10; ++bit)
        key |= (((qx >> bit) & 1) << (3 * bit)) | (((qy >> bit) & 1) << (3 * bit + 1)) |
               (((qz >> bit) & 1) << (3 * bit + 2));
      keyed.push_back({key, {tri[1], tri[2], len}});
      rc.length += len;
    }
    std::stable_sort(keyed.begin(), keyed.end(), [](const auto& x, const auto& y) { return x.first < y.first; });
    for (const auto& kv : keyed) rc.edges.push_back(kv.second);
    for (uint32_t e0 = 0; e0 < rc.edges.size(); e0 += 8) {
      Group g;
      g.e0 = e0;
      g.e1 = std::min<uint32_t>(uint32_t(rc.edges.size()), e0 + 8);
      Vec3 lo = rc.edges[e0].a, hi = lo;
      for (uint32_t e = g.e0; e < g.e1; ++e) {
        lo = vmin(lo, vmin(rc.edges[e].a, rc.edges[e].b));
        hi = vmax(hi, vmax(rc.edges[e].a, rc.edges[e].b));
        g.len += rc.edges[e].len;
      }
      g.c = (lo + hi) * 0.5;
      for (uint32_t e = g.e0; e < g.e1; ++e)
        g.r = std::max({g.r, length(rc.edges[e].a - g.c), length(rc.edges[e].b - g.c)});
      g.r *= 1 + 1e-12;
      rc.groups.push_back(g);
    }
    comps_.push_back(std::move(rc));
  }
}

double RimBound::componentGradient(size_t c, const Vec3& mid, double half) const {
  const Component& comp = comps_[c];
  // Far: the whole rim lies in the ball (apex, radius), and as a closed loop (∮ dl = 0) its
  // Biot–Savart integral is that of K(x) − K(apex), K(x) = (x − p)/|x − p|³, whose Jacobian has
  // norm 2/|x − p|³: |∇w| <= len · 2 radius / dball³ / 4π (a dipole's decay).
  const double dball = length(mid - comp.apex) - comp.radius - half;
  if (dball > 2 * comp.radius) return comp.length * 2 * comp.radius / (dball * dball * dball) / (4 * M_PI);
  double sum = 0;
  for (const Group& grp : comp.groups) {
    const double dg = length(mid - grp.c) - grp.r - half;
    if (dg > 2 * grp.r) {
      sum += grp.len / (dg * dg);
      continue;
    }
    for (uint32_t e = grp.e0; e < grp.e1; ++e) {
      const Edge& re = comp.edges[e];
      const double d = segmentDistance(mid, re.a, re.b) - half;
      if (!(d > 0)) return std::numeric_limits<double>::infinity();
      sum += re.len / (d * d);
    }
  }
  return sum / (4 * M_PI);
}

double RimBound::gradient(const Vec3& mid, double half) const {
  double g = 0;
  for (size_t c = 0; c < comps_.size() && std::isfinite(g); ++c) g += componentGradient(c, mid, half);
  return g;
}

namespace {

/// Separating-axis test of a triangle (relative to the box centre) against the box [−h, h]:
/// false only when an axis separates them by more than a rounding margin.
bool triangleMayMeetBox(const Vec3& v0, const Vec3& v1, const Vec3& v2, const Vec3& h) {
  const Vec3 e[3] = {v1 - v0, v2 - v1, v0 - v2};
  const Vec3 unit[3] = {Vec3(1, 0, 0), Vec3(0, 1, 0), Vec3(0, 0, 1)};
  auto separates = [&](const Vec3& L) {
    const double p0 = dot(v0, L), p1 = dot(v1, L), p2 = dot(v2, L);
    const double r = h.x * std::fabs(L.x) + h.y * std::fabs(L.y) + h.z * std::fabs(L.z);
    const double tol = 1e-9 * (r + std::fabs(p0) + std::fabs(p1) + std::fabs(p2));
    return std::min({p0, p1, p2}) > r + tol || std::max({p0, p1, p2}) < -r - tol;
  };
  for (const Vec3& u : unit)
    if (separates(u)) return false;
  if (separates(cross(e[0], e[1]))) return false;
  for (const Vec3& u : unit)
    for (const Vec3& ed : e)
      if (separates(cross(u, ed))) return false;
  return true;
}

}  // namespace

bool boxMayMeetCap(const CapComponent& comp, const Vec3& c, const Vec3& h) {
  if (length(c - comp.apex) > (comp.radius + length(h)) * (1 + 1e-9)) return false;  // the cone lies in its ball
  for (const auto& t : comp.triangles)
    if (triangleMayMeetBox(t[0] - c, t[1] - c, t[2] - c, h)) return true;
  return false;
}

double componentWinding(const CapComponent& comp, const Vec3& p) { return coneSolidAngles(p, comp) / (4.0 * M_PI); }

namespace {

struct BlockBox {
  int64_t i0, i1, j0, j1, k0, k1;
};

/// What a block passes to its sub-blocks: the components still near, and the sum of the far
/// ones, each evaluated once at the centre of the block where it became far; anywhere inside
/// that block (so in every sub-block) the far sum lies within far_slack of far_w.
struct FarSplit {
  std::vector<uint32_t> near;
  double far_w = 0, far_slack = 0;
};

/// The decisions of one 8^3 tile, a tree code over its blocks. At each block the components
/// still near split again: those whose ball misses the block's ball become far, smallest
/// gradient bound first, while the sum of those bounds times the block's radius stays within the
/// level's budget (0.02 at the tile, 0.01 below); their cap triangles cannot meet the block.
class TileDecider {
 public:
  TileDecider(const BoundaryCaps& caps, const RimBound& rim, const WindingGrid& g, WindingBlockCounters& n)
      : caps_(caps), rim_(rim), g_(g), n_(n) {}

  void decide(const BlockBox& b, int level, const FarSplit& parent) {
    const size_t pending = countPending(b);
    if (pending == 0) return;
    if (pending <= 2) {
      evaluateEach(b, parent);
      return;
    }
    const Vec3 lo = pos(b.i0, b.j0, b.k0), hi = pos(b.i1, b.j1, b.k1);
    const Vec3 c = (lo + hi) * 0.5, h = (hi - lo) * 0.5;
    const double r = length(h);
    FarSplit child;
    child.far_w = parent.far_w;
    child.far_slack = parent.far_slack;
    std::vector<std::pair<double, uint32_t>> cand;  // ball-disjoint: (gradient bound × r, component)
    double gr = 0;                                  // near components' gradient bound × r
    bool meets = false;
    for (uint32_t q : parent.near) {
      const auto& comp = caps_.components[q];
      const double g = rim_.componentGradient(q, c, r) * r;
      if (length(c - comp.apex) > (comp.radius + r) * (1 + 1e-9)) cand.push_back({g, q});
      else {
        child.near.push_back(q);
        gr += g;
        meets = meets || boxMayMeetCap(comp, c, h);
      }
    }
    std::sort(cand.begin(), cand.end());
    const double budget = level == 0 ? 0.02 : 0.01;
    double level_slack = 0, far_sum = 0;
    for (const auto& [g, q] : cand) {
      if (level_slack + g <= budget) {
        level_slack += g;
        far_sum += coneSolidAngles(c, caps_.components[q]);
      } else {
        child.near.push_back(q);
        gr += g;
      }
    }
    std::sort(child.near.begin(), child.near.end());
    child.far_w += far_sum / (4.0 * M_PI);
    child.far_slack += level_slack;
    const double half = gr + child.far_slack + 1e-9;
    if (!meets && half < 0.5) {
      ++n_.block_evaluations;
      const double w = nearWinding(c, child.near) + child.far_w;
      const double m = std::nearbyint(w);
      if (w - half > m - 0.5 && w + half < m + 0.5) {
        assign(b, int(m));
        n_.block_voxels += pending;
        ++n_.accepted[size_t(std::min(level, 2))];
        return;
      }
    }
    split(b, level, child);
  }

 private:
  Vec3 pos(int64_t i, int64_t j, int64_t k) const {
    return Vec3(g_.origin.x + double(g_.first[0] + i) * g_.spacing.x,
                g_.origin.y + double(g_.first[1] + j) * g_.spacing.y,
                g_.origin.z + double(g_.first[2] + k) * g_.spacing.z);
  }
  size_t lin(int64_t i, int64_t j, int64_t k) const { return size_t((k * g_.ny + j) * g_.nx + i); }
  double nearWinding(const Vec3& p, const std::vector<uint32_t>& near) const {
    double s = 0;
    for (uint32_t q : near) s += coneSolidAngles(p, caps_.components[q]);
    return s / (4.0 * M_PI);
  }
  template <class F>
  void forPending(const BlockBox& b, F&& f) const {
    for (int64_t k = b.k0; k <= b.k1; ++k)
      for (int64_t j = b.j0; j <= b.j1; ++j)
        for (int64_t i = b.i0; i <= b.i1; ++i)
          if (g_.state[lin(i, j, k)] == kWindingPending) f(i, j, k, lin(i, j, k));
  }
  size_t countPending(const BlockBox& b) const {
    size_t n = 0;
    forPending(b, [&](int64_t, int64_t, int64_t, size_t) { ++n; });
    return n;
  }
  /// Per voxel: the near components exactly and the far interval; where that cannot decide,
  /// the exact path's own evaluation (capDecisiveWinding).
  void evaluateEach(const BlockBox& b, const FarSplit& f) {
    forPending(b, [&](int64_t i, int64_t j, int64_t k, size_t v) {
      const Vec3 p = pos(i, j, k);
      const double a = std::fabs(double(g_.wind[v]) - nearWinding(p, f.near) - f.far_w);
      bool inside = a >= 0.5;
      if (!(std::fabs(a - 0.5) > f.far_slack + 1e-9)) {
        double s = 0;
        inside = std::fabs(capDecisiveWinding(caps_, p, g_.wind[v], s)) >= 0.5;
        ++n_.fallback_voxels;
      }
      g_.state[v] = inside ? 1 : -1;
      ++n_.exact_voxels;
    });
  }
  void assign(const BlockBox& b, int m) {
    forPending(b, [&](int64_t, int64_t, int64_t, size_t v) { g_.state[v] = g_.wind[v] != m ? 1 : -1; });
  }
  void split(const BlockBox& b, int level, const FarSplit& f) {
    const int64_t im = (b.i0 + b.i1) / 2, jm = (b.j0 + b.j1) / 2, km = (b.k0 + b.k1) / 2;
    for (int q = 0; q < 8; ++q) {
      BlockBox s;
      s.i0 = q & 1 ? im + 1 : b.i0, s.i1 = q & 1 ? b.i1 : im;
      s.j0 = q & 2 ? jm + 1 : b.j0, s.j1 = q & 2 ? b.j1 : jm;
      s.k0 = q & 4 ? km + 1 : b.k0, s.k1 = q & 4 ? b.k1 : km;
      if (s.i0 > s.i1 || s.j0 > s.j1 || s.k0 > s.k1) continue;  // an axis of one voxel is not halved
      decide(s, level + 1, f);
    }
  }

  const BoundaryCaps& caps_;
  const RimBound& rim_;
  const WindingGrid& g_;
  WindingBlockCounters& n_;
};

bool tileHasPending(const WindingGrid& g, const BlockBox& b) {
  for (int64_t k = b.k0; k <= b.k1; ++k)
    for (int64_t j = b.j0; j <= b.j1; ++j) {
      const int8_t* row = g.state + size_t((k * g.ny + j) * g.nx);
      for (int64_t i = b.i0; i <= b.i1; ++i)
        if (row[i] == kWindingPending) return true;
    }
  return false;
}

}  // namespace

WindingBlockCounters decideWindingBlocks(const BoundaryCaps& caps, const RimBound& rim, const WindingGrid& g) {
  constexpr int64_t kTile = 8;
  const int64_t tx = (g.nx + kTile - 1) / kTile, ty = (g.ny + kTile - 1) / kTile, tz = (g.nz + kTile - 1) / kTile;
  tbb::combinable<WindingBlockCounters> counters;
  FarSplit all;
  for (uint32_t q = 0; q < caps.components.size(); ++q) all.near.push_back(q);
  tbb::parallel_for(int64_t(0), tx * ty * tz, [&](int64_t t) {
    const int64_t ti = t % tx, tj = (t / tx) % ty, tk = t / (tx * ty);
    const BlockBox b{ti * kTile, std::min(g.nx, ti * kTile + kTile) - 1,
                     tj * kTile, std::min(g.ny, tj * kTile + kTile) - 1,
                     tk * kTile, std::min(g.nz, tk * kTile + kTile) - 1};
    if (tileHasPending(g, b)) TileDecider(caps, rim, g, counters.local()).decide(b, 0, all);
  });
  WindingBlockCounters total;
  counters.combine_each([&](const WindingBlockCounters& c) {
    total.exact_voxels += c.exact_voxels;
    total.fallback_voxels += c.fallback_voxels;
    total.block_evaluations += c.block_evaluations;
    total.block_voxels += c.block_voxels;
    for (size_t l = 0; l < total.accepted.size(); ++l) total.accepted[l] += c.accepted[l];
  });
  return total;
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
