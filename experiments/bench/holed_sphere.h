// Open test meshes that look like a laser scan: a bumpy sphere (icosahedron faces split n x n,
// 20 n^2 triangles before the holes) with one large opening (a scan's missing base) and many
// small drop-outs (missing patches and single missing triangles). Shared by the winding-number
// tests and the winding benchmark; deterministic for a given seed.
#pragma once

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <map>
#include <random>
#include <vector>

#include "core/mesh.h"

namespace voxlab::bench {

struct HoledSphereOptions {
  int n = 50;                ///< splits per icosahedron edge: 20 n^2 triangles before the holes
  int patch_holes = 40;      ///< small round drop-outs (angular radius 0.02-0.12 rad)
  int single_holes = 150;    ///< single missing triangles
  bool base_opening = true;  ///< one large opening (angular radius 0.6 rad) at -z
  uint64_t seed = 1;
};

/// The sphere with holes; vertices on shared icosahedron edges are computed once (welded), so
/// the only boundary is that of the holes.
inline Mesh holedSphere(const HoledSphereOptions& o) {
  const double t = (1 + std::sqrt(5.0)) / 2;
  const std::array<std::array<double, 3>, 12> ico = {{{-1, t, 0},
                                                      {1, t, 0},
                                                      {-1, -t, 0},
                                                      {1, -t, 0},
                                                      {0, -1, t},
                                                      {0, 1, t},
                                                      {0, -1, -t},
                                                      {0, 1, -t},
                                                      {t, 0, -1},
                                                      {t, 0, 1},
                                                      {-t, 0, -1},
                                                      {-t, 0, 1}}};
  const std::array<std::array<int, 3>, 20> faces = {{{0, 11, 5}, {0, 5, 1},  {0, 1, 7},   {0, 7, 10}, {0, 10, 11},
                                                     {1, 5, 9},  {5, 11, 4}, {11, 10, 2}, {10, 7, 6}, {7, 1, 8},
                                                     {3, 9, 4},  {3, 4, 2},  {3, 2, 6},   {3, 6, 8},  {3, 8, 9},
                                                     {4, 9, 5},  {2, 4, 11}, {6, 2, 10},  {8, 6, 7},  {9, 8, 1}}};
  Mesh m;
  // A vertex is keyed by its barycentric weights over the icosahedron vertices in ascending id
  // order, so both faces of an edge compute it identically.
  std::map<std::array<int, 6>, uint32_t> index;
  auto vertex = [&](std::array<std::pair<int, int>, 3> w) {
    std::sort(w.begin(), w.end());
    std::array<int, 6> key{};
    double p[3] = {0, 0, 0};
    int q = 0;
    for (const auto& [id, wt] : w) {
      if (wt == 0) continue;
      key[size_t(2 * q)] = id + 1;
      key[size_t(2 * q + 1)] = wt;
      ++q;
      for (int c = 0; c < 3; ++c) p[c] += ico[size_t(id)][size_t(c)] * wt;
    }
    auto it = index.find(key);
    if (it != index.end()) return it->second;
    const double len = std::sqrt(p[0] * p[0] + p[1] * p[1] + p[2] * p[2]);
    const Vec3 d(p[0] / len, p[1] / len, p[2] / len);
    const double r = 1 + 0.04 * std::sin(5 * d.x) * std::cos(4 * d.y) + 0.03 * std::sin(7 * d.z);
    const uint32_t v = uint32_t(m.numVertices());
    m.addVertex(d * r);
    index.emplace(key, v);
    return v;
  };
  const int n = o.n;
  for (const auto& f : faces)
    for (int i = 0; i < n; ++i)
      for (int j = 0; i + j < n; ++j) {
        auto at = [&](int a, int b) { return vertex({{{f[0], n - a - b}, {f[1], a}, {f[2], b}}}); };
        m.addTriangle(at(i, j), at(i + 1, j), at(i, j + 1));
        if (i + j + 1 < n) m.addTriangle(at(i + 1, j), at(i + 1, j + 1), at(i, j + 1));
      }
  // The holes: triangles whose centroid direction lies within a hole's angular radius.
  std::mt19937_64 g(o.seed);
  std::uniform_real_distribution<double> u(-1, 1), rad(0.02, 0.12);
  auto randomDir = [&]() {
    for (;;) {
      const Vec3 d(u(g), u(g), u(g));
      const double l = length(d);
      if (l > 0.1 && l <= 1) return d / l;
    }
  };
  std::vector<std::pair<Vec3, double>> holes;
  if (o.base_opening) holes.push_back({Vec3(0, 0, -1), std::cos(0.6)});
  for (int h = 0; h < o.patch_holes; ++h) holes.push_back({randomDir(), std::cos(rad(g))});
  std::vector<bool> drop(m.numTriangles(), false);
  for (size_t f = 0; f < m.numTriangles(); ++f) {
    const Vec3 c = m.vertex(m.triangles[3 * f]) + m.vertex(m.triangles[3 * f + 1]) + m.vertex(m.triangles[3 * f + 2]);
    const Vec3 d = c / length(c);
    for (const auto& [hc, cosr] : holes)
      if (dot(d, hc) > cosr) drop[f] = true;
  }
  std::uniform_int_distribution<size_t> pick(0, m.numTriangles() - 1);
  for (int h = 0; h < o.single_holes; ++h) drop[pick(g)] = true;
  MeshArray<uint32_t> kept;
  for (size_t f = 0; f < m.numTriangles(); ++f)
    if (!drop[f]) kept.insert(kept.end(), m.triangles.begin() + long(3 * f), m.triangles.begin() + long(3 * f + 3));
  m.triangles.swap(kept);
  return m;
}

}  // namespace voxlab::bench
