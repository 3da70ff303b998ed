#include "isosurface/mc_subcases.h"

#include <mutex>
#include <stdexcept>
#include <vector>

#include "isosurface/mc_tables.h"

namespace voxlab::isosurface {

namespace {

/// Faces in counter-clockwise corner order seen from outside, built from geometry so the order
/// cannot be mistyped: the corners of the face in cyclic order around the square, reversed if
/// the right-hand normal points into the cube.
std::array<std::array<int, 4>, 6> buildFaces() {
  std::array<std::array<int, 4>, 6> faces{};
  for (int f = 0; f < 6; ++f) {
    const int axis = f / 2, side = f % 2;
    const int u = (axis + 1) % 3, v = (axis + 2) % 3;
    // Cyclic order in the (u, v) square: (0,0) (1,0) (1,1) (0,1).
    const int uv[4][2] = {{0, 0}, {1, 0}, {1, 1}, {0, 1}};
    std::array<int, 4> c{};
    for (int q = 0; q < 4; ++q) {
      int bits[3];
      bits[axis] = side;
      bits[u] = uv[q][0];
      bits[v] = uv[q][1];
      c[size_t(q)] = bits[0] | bits[1] << 1 | bits[2] << 2;
    }
    // (u, v, axis) is a right-handed frame, so the order above is counter-clockwise seen from
    // +axis: keep it for the side = 1 face, reverse it for side = 0.
    if (side == 0) std::swap(c[1], c[3]);
    faces[size_t(f)] = c;
  }
  return faces;
}

int edgeBetween(int a, int b) {
  for (int e = 0; e < 12; ++e) {
    const auto& ev = kMcEdgeVertices[size_t(e)];
    if ((ev[0] == a && ev[1] == b) || (ev[0] == b && ev[1] == a)) return e;
  }
  throw std::logic_error("mc_subcases: corners are not adjacent");
}

/// Bit f set iff cube edge e lies on face f.
uint8_t edgeFaces(int e) {
  const auto& ev = kMcEdgeVertices[size_t(e)];
  uint8_t m = 0;
  for (int f = 0; f < 6; ++f) {
    const int axis = f / 2, side = f % 2;
    if (((ev[0] >> axis) & 1) == side && ((ev[1] >> axis) & 1) == side) m |= uint8_t(1u << f);
  }
  return m;
}

/// Triangulates a loop (polygon of edge points) so that no diagonal joins two points on one
/// cube face: such a diagonal lies in the face and the neighbouring cell may use it too, which
/// makes non-manifold edges and duplicate triangles. Dynamic programming over the sub-polygons;
/// returns false (and leaves `tris` empty) if no such triangulation exists.
bool triangulateLoop(const std::vector<int>& loop, std::vector<std::array<int, 3>>& tris) {
  const int n = int(loop.size());
  auto good = [&](int i, int j) {                           // chord between loop positions i < j
    if (j == i + 1 || (i == 0 && j == n - 1)) return true;  // a loop edge
    return (edgeFaces(loop[size_t(i)]) & edgeFaces(loop[size_t(j)])) == 0;
  };
  // split[i][j] = apex k of the triangle on chord (i, j), -1 if none; ok[i][j] sub-polygon i..j.
  std::vector<std::vector<int>> split(size_t(n), std::vector<int>(size_t(n), -1));
  std::vector<std::vector<char>> ok(size_t(n), std::vector<char>(size_t(n), 0));
  for (int i = 0; i + 1 < n; ++i) ok[size_t(i)][size_t(i + 1)] = 1;
  for (int len = 2; len < n; ++len)
    for (int i = 0; i + len < n; ++i) {
      const int j = i + len;
      if (!good(i, j)) continue;
      for (int k = i + 1; k < j; ++k)
        if (ok[size_t(i)][size_t(k)] && ok[size_t(k)][size_t(j)] && good(i, k) && good(k, j)) {
          ok[size_t(i)][size_t(j)] = 1;
          split[size_t(i)][size_t(j)] = k;
          break;
        }
    }
  if (!ok[0][size_t(n - 1)]) return false;
  std::vector<std::pair<int, int>> todo{{0, n - 1}};
  while (!todo.empty()) {
    auto [i, j] = todo.back();
    todo.pop_back();
    if (j - i < 2) continue;
    const int k = split[size_t(i)][size_t(j)];
    tris.push_back({loop[size_t(i)], loop[size_t(k)], loop[size_t(j)]});
    todo.push_back({i, k});
    todo.push_back({k, j});
  }
  return true;
}

}  // namespace

const std::array<std::array<int, 4>, 6>& mcFaceVertices() {
  static const auto faces = buildFaces();
  return faces;
}

uint8_t mcAmbiguousFaces(uint8_t c) {
  uint8_t m = 0;
  const auto& faces = mcFaceVertices();
  for (int f = 0; f < 6; ++f) {
    const auto& q = faces[size_t(f)];
    const bool a = (c >> q[0]) & 1, b = (c >> q[1]) & 1, cc = (c >> q[2]) & 1, d = (c >> q[3]) & 1;
    if (a == cc && b == d && a != b) m |= uint8_t(1u << f);
  }
  return m;
}

McSubcase mcTraceSubcase(uint8_t c, uint8_t connect) {
  const auto& faces = mcFaceVertices();
  // next[e] = the edge point that follows edge point e on the loop.
  int next[12];
  for (int& n : next) n = -1;
  const uint8_t amb = mcAmbiguousFaces(c);
  for (int f = 0; f < 6; ++f) {
    const auto& q = faces[size_t(f)];
    bool in[4];
    int edge[4];  // edge[k] joins corners k and k+1
    for (int k = 0; k < 4; ++k) {
      in[k] = (c >> q[size_t(k)]) & 1;
      edge[k] = edgeBetween(q[size_t(k)], q[size_t((k + 1) % 4)]);
    }
    // Exits: edge k with corner k inside and corner k+1 outside; entries the reverse.
    std::vector<int> exits, entries;
    for (int k = 0; k < 4; ++k) {
      if (in[k] && !in[(k + 1) % 4]) exits.push_back(k);
      if (!in[k] && in[(k + 1) % 4]) entries.push_back(k);
    }
    if (exits.empty()) continue;
    if (exits.size() == 1) {
      next[edge[exits[0]]] = edge[entries[0]];
      continue;
    }
    // Ambiguous face: two exits, two entries. Connected inside corners: cut off each outside
    // corner (exit k -> entry k+1); separated: cut off each inside corner (exit k -> entry k-1).
    const bool conn = ((amb >> f) & 1) && ((connect >> f) & 1);
    for (int k : exits) {
      const int ent = conn ? (k + 1) % 4 : (k + 3) % 4;
      next[edge[k]] = edge[ent];
    }
  }
  McSubcase out;
  bool done[12] = {};
  int t = 0;
  for (int start = 0; start < 12; ++start) {
    if (next[start] < 0 || done[start]) continue;
    std::vector<int> loop;
    for (int e = start; !done[e]; e = next[e]) {
      if (next[e] < 0) throw std::logic_error("mc_subcases: open loop");
      done[e] = true;
      loop.push_back(e);
    }
    // The loop runs with the inside on its left seen from outside the cube, i.e.
    // counter-clockwise seen from the inside of the surface: emit triangles the other way round.
    // Prefer a triangulation without in-face diagonals; else a fan (documented limitation).
    std::vector<std::array<int, 3>> tris;
    if (!triangulateLoop(loop, tris)) {
      if (out.ncentres >= 2) throw std::logic_error("mc_subcases: more than two loops need a centre");
      const int centre = 12 + out.ncentres;
      uint16_t mask = 0;
      for (size_t i = 0; i < loop.size(); ++i) {
        tris.push_back({centre, loop[i], loop[(i + 1) % loop.size()]});
        mask |= uint16_t(1u << loop[i]);
      }
      out.centre_loop[out.ncentres++] = mask;
    }
    for (const auto& tr : tris) {
      out.edges[3 * t] = int8_t(tr[0]);
      out.edges[3 * t + 1] = int8_t(tr[2]);
      out.edges[3 * t + 2] = int8_t(tr[1]);
      ++t;
    }
  }
  out.ntri = uint8_t(t);
  return out;
}

const McSubcase& mcSubcase(uint8_t c, uint8_t connect) {
  static const std::vector<McSubcase> table = [] {
    std::vector<McSubcase> t(256 * 64);
    for (int cs = 0; cs < 256; ++cs) {
      const uint8_t amb = mcAmbiguousFaces(uint8_t(cs));
      for (int m = 0; m < 64; ++m)
        if ((m & ~amb) == 0) t[size_t(cs * 64 + m)] = mcTraceSubcase(uint8_t(cs), uint8_t(m));
    }
    return t;
  }();
  return table[size_t(c) * 64 + size_t(connect & mcAmbiguousFaces(c))];
}

}  // namespace voxlab::isosurface
