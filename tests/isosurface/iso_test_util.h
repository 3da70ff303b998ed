// Helpers shared by the isosurface tests: volumes sampled from a function, the signed volume a
// closed mesh encloses.
#pragma once

#include <cstdint>
#include <functional>

#include "core/mesh.h"
#include "core/volume.h"

namespace voxlab::isotest {

/// Samples f at every voxel's world position.
template <class T>
Volume<T> makeVolume(int64_t nx, int64_t ny, int64_t nz, const std::function<double(const Vec3&)>& f,
                     Vec3 spacing = {1, 1, 1}, Vec3 origin = {0, 0, 0}) {
  Volume<T> v(nx, ny, nz, spacing, origin);
  for (int64_t k = 0; k < nz; ++k)
    for (int64_t j = 0; j < ny; ++j)
      for (int64_t i = 0; i < nx; ++i) v.at(i, j, k) = T(f(v.indexToWorld(Vec3(double(i), double(j), double(k)))));
  return v;
}

/// Signed enclosed volume; positive for a closed mesh oriented counter-clockwise from outside.
inline double signedVolume(const Mesh& m) {
  double s = 0;
  for (size_t t = 0; t < m.numTriangles(); ++t) {
    const Vec3 a = m.vertex(m.triangles[3 * t]), b = m.vertex(m.triangles[3 * t + 1]),
               c = m.vertex(m.triangles[3 * t + 2]);
    s += dot(a, cross(b, c));
  }
  return s / 6;
}

/// Number of grid edges with one end >= tau and the other < tau (shell points count as outside).
template <class T>
uint64_t transverseEdges(const Volume<T>& v, double tau, bool shell) {
  const int64_t p = shell ? 1 : 0;
  auto in = [&](int64_t i, int64_t j, int64_t k) {
    if (i < 0 || j < 0 || k < 0 || i >= v.nx() || j >= v.ny() || k >= v.nz()) return false;
    return double(v.at(i, j, k)) >= tau;
  };
  uint64_t n = 0;
  for (int64_t k = -p; k < v.nz() + p; ++k)
    for (int64_t j = -p; j < v.ny() + p; ++j)
      for (int64_t i = -p; i < v.nx() + p; ++i) {
        if (i + 1 < v.nx() + p && in(i, j, k) != in(i + 1, j, k)) ++n;
        if (j + 1 < v.ny() + p && in(i, j, k) != in(i, j + 1, k)) ++n;
        if (k + 1 < v.nz() + p && in(i, j, k) != in(i, j, k + 1)) ++n;
      }
  return n;
}

}  // namespace voxlab::isotest
