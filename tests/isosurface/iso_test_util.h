// Helpers shared by the isosurface tests: volumes sampled from a function, the signed volume a
// closed mesh encloses.
#pragma once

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
    const Vec3 a = m.vertex(m.triangles[3 * t]), b = m.vertex(m.triangles[3 * t + 1]), c = m.vertex(m.triangles[3 * t + 2]);
    s += dot(a, cross(b, c));
  }
  return s / 6;
}

}  // namespace voxlab::isotest
