// Small meshes with known topological defects, built vertex by vertex so every count is known.
#pragma once

#include <array>
#include <cmath>

#include "core/mesh.h"

namespace voxlab::testmesh {

/// Index of `p` in `m`, added if no vertex has exactly that position (welds shared corners).
inline uint32_t weld(Mesh& m, const Vec3& p) {
  for (size_t i = 0; i < m.numVertices(); ++i)
    if (m.vertex(i) == p) return uint32_t(i);
  m.addVertex(p);
  return uint32_t(m.numVertices() - 1);
}

/// Unit cube at `o`: 8 vertices (welded with existing ones), 12 triangles, outward CCW.
inline void addCube(Mesh& m, const Vec3& o) {
  const Vec3 c = o + Vec3(0.5, 0.5, 0.5);
  for (int axis = 0; axis < 3; ++axis)
    for (int side = 0; side < 2; ++side) {
      const int u = (axis + 1) % 3, w = (axis + 2) % 3;
      std::array<uint32_t, 4> q;
      for (int k = 0; k < 4; ++k) {
        Vec3 p = o;
        p[axis] += side;
        p[u] += (k == 1 || k == 2);
        p[w] += (k >= 2);
        q[k] = weld(m, p);
      }
      for (auto [a, b, d] : {std::array<int, 3>{0, 1, 2}, std::array<int, 3>{0, 2, 3}}) {
        const Vec3 pa = m.vertex(q[a]), pb = m.vertex(q[b]), pd = m.vertex(q[d]);
        const bool outward = dot(cross(pb - pa, pd - pa), (pa + pb + pd) / 3.0 - c) > 0;
        if (outward) m.addTriangle(q[a], q[b], q[d]);
        else m.addTriangle(q[a], q[d], q[b]);
      }
    }
}

/// Two closed unit cubes touching along one edge: V 14, F 24, E 35, one non-manifold edge
/// (four triangles), its two end vertices non-manifold.
inline Mesh twoCubesSharingAnEdge() {
  Mesh m;
  addCube(m, {0, 0, 0});
  addCube(m, {1, 1, 0});
  return m;
}

/// Four triangles hinged on edge 0-1: V 6, F 4, E 9, one non-manifold edge, 8 boundary edges,
/// vertices 0 and 1 non-manifold.
inline Mesh fourTrianglesOnOneEdge() {
  Mesh m;
  m.addVertex({0, 0, 0});
  m.addVertex({0, 0, 1});
  for (int k = 0; k < 4; ++k) {
    m.addVertex({std::cos(k * 1.5), std::sin(k * 1.5), 0.5});
    m.addTriangle(0, 1, uint32_t(2 + k));
  }
  return m;
}

/// Two triangles sharing only vertex 0: V 5, F 2, E 6, no non-manifold edge, one bow-tie vertex.
inline Mesh bowTie() {
  Mesh m;
  m.addVertex({0, 0, 0});
  m.addVertex({1, 0.5, 0});
  m.addVertex({1, -0.5, 0});
  m.addVertex({-1, -0.5, 0});
  m.addVertex({-1, 0.5, 0});
  m.addTriangle(0, 2, 1);
  m.addTriangle(0, 4, 3);
  return m;
}

/// Closed tetrahedron, counter-clockwise seen from outside: V 4, F 4, E 6.
inline Mesh tetrahedron() {
  Mesh m;
  m.addVertex({0, 0, 0});
  m.addVertex({1, 0, 0});
  m.addVertex({0, 1, 0});
  m.addVertex({0, 0, 1});
  m.addTriangle(0, 2, 1);
  m.addTriangle(0, 1, 3);
  m.addTriangle(0, 3, 2);
  m.addTriangle(1, 2, 3);
  return m;
}

/// The tetrahedron plus a copy of face 0 and a reversed copy of face 1: F 6, two duplicates;
/// without them the surface is closed and manifold.
inline Mesh tetrahedronWithDuplicates() {
  Mesh m = tetrahedron();
  m.addTriangle(0, 2, 1);
  m.addTriangle(3, 1, 0);
  return m;
}

}  // namespace voxlab::testmesh
