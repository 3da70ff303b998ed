// Derivation of the Marching Cubes 33 tables (see isosurface/mc33.h for the rules). For each
// case, each combination of ambiguous-face results and each combination of interior-test
// outcomes, the tiling is constructed from the topology it implies:
//   1. face segments: one per non-ambiguous transverse face, two per ambiguous face, paired
//      by the face result; oriented so that the inside corners lie to the right seen from
//      outside the cube, which makes the chained boundary cycles counter-clockwise seen from
//      the outside (low-value) side of the surface;
//   2. boundary regions: corners joined along cube edges and across joined face diagonals;
//   3. interior joins (z-sweep cross-section tests) that merge two boundary regions of the
//      same sign turn the two boundary cycles next to the region lying between them into one
//      tube (MC33 4.1.2, 6.1.2, 7.4.2, 10.1.2, 12.1.2, 13.5.2): a minimum-area closed strip
//      between the two cycles, or, where every strip needs a rung between two points of one
//      cube face (7.4.2, 10.1.2, 12.1.2, 13.5.2), two strips through a ring of three interior
//      vertices (ids 12..14);
//   4. every other cycle is a disk: a single triangle, a minimum-area triangulation for 4..7
//      vertices, a fan around the interior vertex (id 12) for >= 8 vertices (7.3, 10.2,
//      12.2, 13.3, 13.4). Diagonals and rungs never join two points on a common cube face,
//      so the only mesh edges shared between cells are the face segments (no non-manifold
//      edges).
// Cases without ambiguous faces and without a possible interior join use the plain
// marching-cubes tiling (mcCaseTable()), so MC33 and marchingCubes agree exactly there.
#include "isosurface/mc33_tables.h"

#include <algorithm>
#include <cmath>
#include <functional>
#include <limits>
#include <map>
#include <stdexcept>
#include <string>

#include "core/vec.h"
#include "isosurface/mc_tables.h"

namespace voxlab::isosurface::mc33detail {

namespace {

// Faces, corners counter-clockwise seen from outside the cube:
// 0: x=0, 1: x=1, 2: y=0, 3: y=1, 4: z=0, 5: z=1.
constexpr int kFace[6][4] = {{0, 4, 6, 2}, {1, 3, 7, 5}, {0, 1, 5, 4}, {2, 6, 7, 3}, {0, 2, 3, 1}, {4, 5, 7, 6}};

int edgeOf(int a, int b) {
  for (int e = 0; e < 12; ++e) {
    const auto& ev = kMcEdgeVertices[size_t(e)];
    if ((ev[0] == a && ev[1] == b) || (ev[0] == b && ev[1] == a)) return e;
  }
  throw std::logic_error("mc33: no cube edge between vertices " + std::to_string(a) + " and " + std::to_string(b));
}

struct Geometry {
  std::array<uint8_t, 12> edge_faces{};  // bit f: edge lies on face f
  std::array<Vec3, 12> mid{};            // edge midpoints (canonical positions for tiling choices)
  Geometry() {
    for (int f = 0; f < 6; ++f)
      for (int k = 0; k < 4; ++k) edge_faces[size_t(edgeOf(kFace[f][k], kFace[f][(k + 1) % 4]))] |= uint8_t(1u << f);
    for (int e = 0; e < 12; ++e) {
      const auto& a = kMcVertexOffset[size_t(kMcEdgeVertices[size_t(e)][0])];
      const auto& b = kMcVertexOffset[size_t(kMcEdgeVertices[size_t(e)][1])];
      mid[size_t(e)] = Vec3((a[0] + b[0]) * 0.5, (a[1] + b[1]) * 0.5, (a[2] + b[2]) * 0.5);
    }
  }
  /// May points on edges a and b be joined by an edge inside the cell? Not if they share a
  /// cube face: the neighbour across that face could use the same edge.
  bool allowed(int a, int b) const { return (edge_faces[size_t(a)] & edge_faces[size_t(b)]) == 0; }
  double area(int a, int b, int c) const {
    return 0.5 * length(cross(mid[size_t(b)] - mid[size_t(a)], mid[size_t(c)] - mid[size_t(a)]));
  }
};

const Geometry& geo() {
  static const Geometry g;
  return g;
}

struct UnionFind {
  int p[8];
  UnionFind() {
    for (int i = 0; i < 8; ++i) p[i] = i;
  }
  int find(int i) {
    while (p[i] != i) i = p[i] = p[p[i]];
    return i;
  }
  void unite(int a, int b) {
    a = find(a);
    b = find(b);
    if (a != b) p[std::max(a, b)] = std::min(a, b);
  }
};

using Tri = std::array<uint8_t, 3>;

/// Face segments and boundary regions of case c under the given ambiguous-face results.
struct Topology {
  bool inside[8];
  int next[12];  // next[e]: the edge the boundary cycle visits after e (-1 if not transverse)
  UnionFind uf;
};

Topology faceTopology(unsigned c, const CaseInfo& ci, unsigned facebits) {
  Topology t;
  for (int i = 0; i < 8; ++i) t.inside[i] = (c >> i) & 1;
  std::fill(std::begin(t.next), std::end(t.next), -1);
  for (int f = 0; f < 6; ++f) {
    const int* q = kFace[f];
    bool ins[4];
    for (int k = 0; k < 4; ++k) ins[k] = t.inside[q[k]];
    for (int k = 0; k < 4; ++k)
      if (ins[k] == ins[(k + 1) % 4]) t.uf.unite(q[k], q[(k + 1) % 4]);
    const bool ambiguous = ins[0] == ins[2] && ins[1] == ins[3] && ins[0] != ins[1];
    if (ambiguous) {
      int idx = -1;
      for (int k = 0; k < ci.namb; ++k)
        if (ci.amb[k].face == f) idx = k;
      const bool joined_inside = (facebits >> idx) & 1;
      // Joined diagonal: its corners are one region; the other two corners are cut off.
      for (int k = 0; k < 4; ++k)
        if (ins[k] == joined_inside) t.uf.unite(q[k], q[(k + 2) % 4]);
      for (int k = 0; k < 4; ++k) {
        if (ins[k] == joined_inside) continue;  // not cut off
        const int prev = q[(k + 3) % 4], cur = q[k], nxt = q[(k + 1) % 4];
        int enter, exit;
        if (ins[k]) {
          enter = edgeOf(prev, cur);
          exit = edgeOf(cur, nxt);
        } else {
          enter = edgeOf(cur, nxt);
          exit = edgeOf(prev, cur);
        }
        t.next[enter] = exit;
      }
    } else {
      int enter = -1, exit = -1;
      for (int k = 0; k < 4; ++k) {
        const bool a = ins[k], b = ins[(k + 1) % 4];
        if (!a && b) enter = edgeOf(q[k], q[(k + 1) % 4]);
        if (a && !b) exit = edgeOf(q[k], q[(k + 1) % 4]);
      }
      if (enter >= 0) t.next[enter] = exit;
    }
  }
  return t;
}

/// A corner of `line` (l or l + 4) with the given sign, or -1.
int cornerOnLine(const Topology& t, int line, bool inside) {
  if (t.inside[line] == inside) return line;
  if (t.inside[line + 4] == inside) return line + 4;
  return -1;
}

/// Interior tests that could merge two different boundary regions.
uint8_t relevantSweeps(Topology& t) {
  uint8_t mask = 0;
  for (int bit = 0; bit < 4; ++bit) {
    const int* l = kSweepLines[bit];
    const bool s = kSweepInside[bit];
    const int a = cornerOnLine(t, l[0], s), b = cornerOnLine(t, l[1], s);
    if (a < 0 || b < 0 || cornerOnLine(t, l[2], !s) < 0 || cornerOnLine(t, l[3], !s) < 0) continue;
    if (t.uf.find(a) != t.uf.find(b)) mask |= uint8_t(1u << bit);
  }
  return mask;
}

struct Cycle {
  std::vector<int> e;
  int region[2];  // [0]: outside region next to the cycle, [1]: inside region
};

/// Minimum-area triangulation of a polygon whose diagonals must be allowed; false if none.
bool triangulateDisk(const std::vector<int>& p, std::vector<Tri>& out) {
  const Geometry& g = geo();
  const int n = int(p.size());
  const double inf = std::numeric_limits<double>::infinity();
  std::vector<double> cost(size_t(n * n), inf);
  std::vector<int> split(size_t(n * n), -1);
  auto valid = [&](int i, int j) {
    return j == i + 1 || (i == 0 && j == n - 1) || g.allowed(p[size_t(i)], p[size_t(j)]);
  };
  for (int i = 0; i + 1 < n; ++i) cost[size_t(i * n + i + 1)] = 0;
  for (int len = 2; len < n; ++len)
    for (int i = 0; i + len < n; ++i) {
      const int j = i + len;
      if (!valid(i, j)) continue;
      for (int k = i + 1; k < j; ++k) {
        const double c =
            cost[size_t(i * n + k)] + cost[size_t(k * n + j)] + g.area(p[size_t(i)], p[size_t(k)], p[size_t(j)]);
        if (c < cost[size_t(i * n + j)] - 1e-12) {
          cost[size_t(i * n + j)] = c;
          split[size_t(i * n + j)] = k;
        }
      }
    }
  if (cost[size_t(n - 1)] == inf) return false;
  std::vector<std::pair<int, int>> stack{{0, n - 1}};
  while (!stack.empty()) {
    auto [i, j] = stack.back();
    stack.pop_back();
    if (j - i < 2) continue;
    const int k = split[size_t(i * n + j)];
    out.push_back({uint8_t(p[size_t(i)]), uint8_t(p[size_t(k)]), uint8_t(p[size_t(j)])});
    stack.push_back({i, k});
    stack.push_back({k, j});
  }
  return true;
}

void fanAroundInterior(const std::vector<int>& p, std::vector<Tri>& out) {
  for (size_t i = 0; i < p.size(); ++i) out.push_back({kInterior, uint8_t(p[i]), uint8_t(p[(i + 1) % p.size()])});
}

/// @brief Tube between boundary cycles P and Q (m + n triangles): a closed strip whose rungs
/// are distinct and never join two points of one cube face, of minimum total area (positions
/// `pos` by vertex id). P is walked forward and Q backward, so both keep their orientation
/// (the triangles traverse every cycle edge in the cycle's direction). False if no strip.
bool triangulateTube(const std::vector<int>& P, const std::vector<int>& Q, const Vec3* pos, std::vector<Tri>& out) {
  const Geometry& g = geo();
  const int m = int(P.size()), n = int(Q.size());
  auto rungOk = [&](int a, int b) { return a >= kInterior || b >= kInterior || g.allowed(a, b); };
  auto area = [&](const Tri& t) { return 0.5 * length(cross(pos[t[1]] - pos[t[0]], pos[t[2]] - pos[t[0]])); };
  double best = std::numeric_limits<double>::infinity();
  std::vector<Tri> cur, best_tris;
  std::vector<char> used(size_t(m * n), 0);
  int s = 0, t = 0;
  auto pi = [&](int i) { return (s + i) % m; };
  auto qj = [&](int j) { return ((t - j) % n + n) % n; };
  std::function<void(int, int, double)> dfs = [&](int i, int j, double cost) {
    if (cost >= best) return;
    if (i == m && j == n) {
      best = cost;
      best_tris = cur;
      return;
    }
    for (int move = 0; move < 2; ++move) {
      const int ni = i + (move == 0), nj = j + (move == 1);
      if (ni > m || nj > n) continue;
      const int rp = pi(ni), rq = qj(nj);
      const bool closing = ni == m && nj == n;
      if (!closing && (used[size_t(rp * n + rq)] || !rungOk(P[size_t(rp)], Q[size_t(rq)]))) continue;
      Tri tri = move == 0 ? Tri{uint8_t(P[size_t(pi(i))]), uint8_t(P[size_t(pi(i + 1))]), uint8_t(Q[size_t(qj(j))])}
                          : Tri{uint8_t(Q[size_t(qj(j + 1))]), uint8_t(Q[size_t(qj(j))]), uint8_t(P[size_t(pi(i))])};
      if (!closing) used[size_t(rp * n + rq)] = 1;
      cur.push_back(tri);
      dfs(ni, nj, cost + area(tri));
      cur.pop_back();
      if (!closing) used[size_t(rp * n + rq)] = 0;
    }
  };
  for (s = 0; s < m; ++s)
    for (t = 0; t < n; ++t) {
      if (!rungOk(P[size_t(s)], Q[size_t(t)])) continue;
      std::fill(used.begin(), used.end(), 0);
      used[size_t(s * n + t)] = 1;
      dfs(0, 0, 0.0);
    }
  if (best_tris.empty()) return false;
  out.insert(out.end(), best_tris.begin(), best_tris.end());
  return true;
}

/// @brief Tube between P and Q through a ring of three interior vertices (ids 12, 13, 14):
/// strip P-ring plus strip ring-Q, (m + 3) + (3 + n) triangles. Every rung has an interior
/// endpoint, so no cell edge except the face segments can be shared with a neighbour. For the
/// choice of rungs the ring is a small triangle around the axis between the two cycles'
/// centroids, winding like P; mc33InteriorPoints() places it from the resulting adjacency.
bool triangulateRingTube(const std::vector<int>& P, const std::vector<int>& Q, std::vector<Tri>& out) {
  const Geometry& g = geo();
  Vec3 pos[kInterior + 3];
  for (int e = 0; e < 12; ++e) pos[e] = g.mid[size_t(e)];
  auto centroid = [&](const std::vector<int>& C) {
    Vec3 s;
    for (int e : C) s += pos[e];
    return s / double(C.size());
  };
  const Vec3 cp = centroid(P), cq = centroid(Q), mid = (cp + cq) * 0.5;
  Vec3 np;  // area vector of P: P winds counter-clockwise around it
  for (size_t i = 0; i < P.size(); ++i) np += cross(pos[P[i]] - cp, pos[P[(i + 1) % P.size()]] - cp);
  Vec3 axis = cq - cp;
  if (length(axis) < 1e-9) axis = np;
  axis = normalize(axis);
  const bool ccw = dot(np, axis) >= 0;
  const Vec3 helper = std::fabs(axis.x) < 0.6 ? Vec3(1, 0, 0) : Vec3(0, 1, 0);
  const Vec3 u = normalize(cross(axis, helper)), w = cross(axis, u);
  double r = 0;
  for (const auto* C : {&P, &Q})
    for (int e : *C) {
      const Vec3 d = pos[e] - mid;
      r += length(d - axis * dot(d, axis));
    }
  r *= 0.5 / double(P.size() + Q.size());
  std::vector<int> ring;
  for (int k = 0; k < 3; ++k) {
    const double a = 2.0943951023931957 * k;  // 2 pi k / 3
    pos[kInterior + k] = mid + (u * std::cos(a) + w * std::sin(a)) * r;
    ring.push_back(kInterior + (ccw ? k : 2 - k));  // winds like P around the axis
  }
  const std::vector<int> ring_rev(ring.rbegin(), ring.rend());
  // The ring's edges must be traversed in opposite directions by the two strips.
  std::vector<Tri> tris;
  if (!triangulateTube(P, ring_rev, pos, tris) || !triangulateTube(ring, Q, pos, tris)) return false;
  out.insert(out.end(), tris.begin(), tris.end());
  return true;
}

Tiling fromTris(const std::vector<Tri>& tris) {
  if (tris.size() > size_t(kMaxTriangles))
    throw std::logic_error("mc33: tiling exceeds kMc33MaxTriangles = " + std::to_string(kMaxTriangles) + " triangles");
  Tiling tl;
  tl.ntri = uint8_t(tris.size());
  for (size_t i = 0; i < tris.size(); ++i)
    for (int k = 0; k < 3; ++k) {
      const uint8_t id = tris[i][size_t(k)];
      tl.verts[3 * i + size_t(k)] = id;
      if (id >= kInterior) tl.ninterior = std::max(tl.ninterior, uint8_t(id - kInterior + 1));
    }
  if (tl.ninterior > kMc33MaxInterior) throw std::logic_error("mc33: too many interior vertices");
  tl.ring = tl.ninterior == 3;
  return tl;
}

Tiling mcTiling(unsigned c) {
  const McCase& mc = mcCaseTable()[c];
  std::vector<Tri> tris;
  for (int i = 0; i < mc.ntri; ++i)
    tris.push_back({uint8_t(mc.edges[3 * i]), uint8_t(mc.edges[3 * i + 1]), uint8_t(mc.edges[3 * i + 2])});
  return fromTris(tris);
}

Tiling buildTiling(unsigned c, const CaseInfo& ci, unsigned facebits, unsigned sweep, BuildReport& rep) {
  Topology t = faceTopology(c, ci, facebits);
  // Boundary cycles.
  std::vector<Cycle> cycles;
  const uint16_t transverse = mcTransverseEdges(uint8_t(c));
  uint16_t seen = 0;
  for (int e0 = 0; e0 < 12; ++e0) {
    if (!((transverse >> e0) & 1) || ((seen >> e0) & 1)) continue;
    Cycle cy;
    for (int e = e0; !((seen >> e) & 1); e = t.next[e]) {
      if (e < 0 || !((transverse >> e) & 1))
        throw std::logic_error("mc33: open boundary cycle in case " + std::to_string(c));
      seen |= uint16_t(1u << e);
      cy.e.push_back(e);
    }
    const auto& ev = kMcEdgeVertices[size_t(cy.e[0])];
    const int in = t.inside[ev[0]] ? ev[0] : ev[1], out = t.inside[ev[0]] ? ev[1] : ev[0];
    cy.region[1] = t.uf.find(in);
    cy.region[0] = t.uf.find(out);
    cycles.push_back(cy);
  }
  // Interior joins of two boundary regions.
  std::vector<std::array<int, 3>> joins;  // {sign, region a, region b}
  for (int bit = 0; bit < 4; ++bit) {
    if (!((sweep >> bit) & 1)) continue;
    const bool s = kSweepInside[bit];
    const int a = t.uf.find(cornerOnLine(t, kSweepLines[bit][0], s));
    const int b = t.uf.find(cornerOnLine(t, kSweepLines[bit][1], s));
    if (a == b) continue;
    const std::array<int, 3> j{int(s), std::min(a, b), std::max(a, b)};
    if (std::find(joins.begin(), joins.end(), j) == joins.end()) joins.push_back(j);
  }
  int tube_p = -1, tube_q = -1;
  if (joins.size() == 1) {
    const int s = joins[0][0], ra = joins[0][1], rb = joins[0][2];
    int found = 0;
    for (size_t p = 0; p < cycles.size(); ++p)
      for (size_t q = 0; q < cycles.size(); ++q) {
        if (cycles[p].region[s] != ra || cycles[q].region[s] != rb) continue;
        if (cycles[p].region[1 - s] != cycles[q].region[1 - s]) continue;
        ++found;
        tube_p = int(p);
        tube_q = int(q);
      }
    if (found != 1) {
      tube_p = tube_q = -1;
      ++rep.tube_fallbacks;
    }
  } else if (joins.size() > 1) {
    ++rep.tube_fallbacks;
  }
  std::vector<Tri> tris;
  const uint32_t fb0 = rep.tube_fallbacks;
  if (tube_p >= 0) {
    const std::vector<int>& P = cycles[size_t(tube_p)].e;
    const std::vector<int>& Q = cycles[size_t(tube_q)].e;
    if (triangulateTube(P, Q, geo().mid.data(), tris)) {
      ++rep.tunnels;
    } else if (triangulateRingTube(P, Q, tris)) {
      ++rep.tunnels;
      ++rep.ring_tubes;
    } else {
      ++rep.tube_fallbacks;
      tube_p = tube_q = -1;
    }
  }
  const bool failed = rep.tube_fallbacks != fb0 || (!joins.empty() && tube_p < 0);
  if (tube_p < 0 && ci.namb == 0) {  // no ambiguity: plain marching cubes
    Tiling tl = mcTiling(c);
    tl.fallback = failed;
    return tl;
  }
  for (size_t k = 0; k < cycles.size(); ++k) {
    if (int(k) == tube_p || int(k) == tube_q) continue;
    const std::vector<int>& p = cycles[k].e;
    if (p.size() >= 8) {
      fanAroundInterior(p, tris);
      ++rep.interior_fans;
    } else if (!triangulateDisk(p, tris)) {
      fanAroundInterior(p, tris);
      ++rep.disk_fallbacks;
    }
  }
  Tiling tl = fromTris(tris);
  tl.fallback = failed;
  return tl;
}

Tables build() {
  Tables T;
  std::map<std::vector<uint8_t>, uint16_t> pool;
  auto intern = [&](const Tiling& tl) -> uint16_t {
    std::vector<uint8_t> key(tl.verts, tl.verts + 3 * tl.ntri);
    key.push_back(tl.ntri);
    key.push_back(tl.fallback);
    auto it = pool.find(key);
    if (it != pool.end()) return it->second;
    const uint16_t id = uint16_t(T.tilings.size());
    T.tilings.push_back(tl);
    pool.emplace(std::move(key), id);
    return id;
  };
  for (unsigned c = 0; c < 256; ++c) {
    CaseInfo& ci = T.cases[c];
    for (int f = 0; f < 6; ++f) {
      const int* q = kFace[f];
      const bool i0 = (c >> q[0]) & 1, i1 = (c >> q[1]) & 1, i2 = (c >> q[2]) & 1, i3 = (c >> q[3]) & 1;
      if (!(i0 == i2 && i1 == i3 && i0 != i1)) continue;
      AmbiguousFace& a = ci.amb[ci.namb++];
      a.face = uint8_t(f);
      const int in0 = i0 ? q[0] : q[1], in1 = i0 ? q[2] : q[3];
      const int out0 = i0 ? q[1] : q[0], out1 = i0 ? q[3] : q[2];
      a.in0 = uint8_t(in0);
      a.in1 = uint8_t(in1);
      a.out0 = uint8_t(out0);
      a.out1 = uint8_t(out1);
    }
    ci.entry_base = uint32_t(T.entries.size());
    for (unsigned fb = 0; fb < (1u << ci.namb); ++fb) {
      Entry en;
      if (c != 0 && c != 255) {
        Topology t = faceTopology(c, ci, fb);
        en.sweep_mask = relevantSweeps(t);
        for (unsigned s = 0; s < 16; ++s) {
          if ((s & en.sweep_mask) != s) continue;
          en.tiling[s] = intern(buildTiling(c, ci, fb, s, T.report));
        }
        for (unsigned s = 0; s < 16; ++s) en.tiling[s] = en.tiling[s & en.sweep_mask];
      } else {
        const uint16_t empty = intern(Tiling{});
        for (auto& x : en.tiling) x = empty;
      }
      T.entries.push_back(en);
    }
    ci.simple = ci.namb == 0 && T.entries[ci.entry_base].sweep_mask == 0;
  }
  T.report.entries = uint32_t(T.entries.size());
  T.report.tilings = uint32_t(T.tilings.size());
  return T;
}

}  // namespace

const Tables& tables() {
  static const Tables t = build();
  return t;
}

bool sweepJoin(const double f[8], int bit) {
  const int* l = kSweepLines[bit];
  const bool s = kSweepInside[bit];
  double lo = 0, hi = 1;
  // Restrict z to where line k has sign `want` (f >= 0 is inside).
  auto clip = [&](int k, bool want) {
    const double f0 = f[k], f1 = f[k + 4];
    const bool i0 = f0 >= 0, i1 = f1 >= 0;
    if (i0 == want && i1 == want) return true;
    if (i0 != want && i1 != want) return false;
    const double r = f0 / (f0 - f1);
    if (i0 == want) hi = std::min(hi, r);
    else lo = std::max(lo, r);
    return true;
  };
  if (!clip(l[0], s) || !clip(l[1], s) || !clip(l[2], !s) || !clip(l[3], !s) || !(lo < hi)) return false;
  // h(z) = a(z) b(z) - c(z) d(z), the cross-section saddle numerator of diagonal (a, b):
  // positive where (a, b) is joined. Quadratic A z^2 + B z + C; only an interior maximum
  // inside the feasible interval can join what the faces (z = 0, 1) and the side faces did not.
  const double a0 = f[l[0]], b0 = f[l[1]], c0 = f[l[2]], d0 = f[l[3]];
  const double da = f[l[0] + 4] - a0, db = f[l[1] + 4] - b0, dc = f[l[2] + 4] - c0, dd = f[l[3] + 4] - d0;
  const double A = da * db - dc * dd;
  if (!(A < 0)) return false;
  const double B = a0 * db + b0 * da - c0 * dd - d0 * dc;
  const double z = -B / (2 * A);
  if (!(z > lo && z < hi)) return false;
  auto at = [&](int k) { return (1 - z) * f[k] + z * f[k + 4]; };
  const double h = at(l[0]) * at(l[1]) - at(l[2]) * at(l[3]);
  return s ? h >= 0 : h > 0;
}

const Tiling& lookup(unsigned c, const double f[8], uint64_t& face_tests, uint64_t& interior_tests) {
  const Tables& T = tables();
  const CaseInfo& ci = T.cases[c];
  unsigned bits = 0;
  for (int k = 0; k < ci.namb; ++k) {
    const AmbiguousFace& a = ci.amb[k];
    if (f[a.in0] * f[a.in1] >= f[a.out0] * f[a.out1]) bits |= 1u << k;
  }
  face_tests += ci.namb;
  const Entry& e = T.entries[ci.entry_base + bits];
  unsigned sweep = 0;
  if (e.sweep_mask) {
    bool finite = true;
    for (int i = 0; i < 8; ++i) finite = finite && std::isfinite(f[i]);
    if (finite)
      for (int b = 0; b < 4; ++b)
        if ((e.sweep_mask >> b) & 1) {
          ++interior_tests;
          if (sweepJoin(f, b)) sweep |= 1u << b;
        }
  }
  return T.tilings[e.tiling[sweep]];
}

}  // namespace voxlab::isosurface::mc33detail
