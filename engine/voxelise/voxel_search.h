// The nearest-triangle search of one band voxel (§5.5): the 3D or 2D method or an exact
// closest-point routine per (voxel, triangle) pair with plane culling (§5.5.5), over every
// triangle or a candidate list with bounding-sphere lower bounds. Shared by the dense band
// (voxelise_distance.cpp) and the sparse voxeliser (voxelise_sparse_blocks.cpp), so both give a
// band voxel the same distance.
#pragma once

#include <cmath>
#include <cstdint>
#include <limits>
#include <vector>

#include "core/mesh.h"
#include "voxelise/triangle_distance.h"
#include "voxelise/voxelise.h"

namespace voxlab::voxelise::voxelise_internal {

/// A candidate triangle's bounding sphere, stored beside the candidate list so the lower-bound
/// test streams through 32 bytes per candidate instead of gathering whole prepared triangles.
struct CandidateSphere {
  double x, y, z, r;
};

/// The mesh's triangles prepared for the distance methods; counts the degenerate ones in `st`.
std::vector<PreparedTriangle> prepareTriangles(const Mesh& mesh, VoxeliseStats& st);

/// Work counts of the distance loop.
struct DistanceCounts {
  uint64_t dc = 0, cp = 0, fb = 0;  ///< distance computations, closest parts, fallbacks
};

/// The nearest triangle of one voxel by the method of `o`: the band voxel loop's inner search.
class VoxelSearch {
 public:
  VoxelSearch(const std::vector<PreparedTriangle>& tris, const VoxeliseOptions& o, double R)
      : tris_(tris), o_(o), R_(R), lower_bound_(o.candidates == Candidates::Binned) {}

  /// The distance of the voxel at p over the `count` candidates of `list` (their bounding
  /// spheres beside them, one per list entry), or +inf past R when nothing lies within the cull
  /// radius and the caller must search again; `seed` is tried first and updated.
  double listed(const Vec3& p, const uint32_t* list, const CandidateSphere* spheres, size_t count, uint32_t& seed,
                DistanceCounts& n) const {
    return search(
        p, list, count, [&](size_t q2) -> const CandidateSphere& { return spheres[q2]; }, seed, n);
  }
  /// The same with the spheres gathered by triangle from `spheres` (one per triangle).
  double gathered(const Vec3& p, const uint32_t* list, const CandidateSphere* spheres, size_t count, uint32_t& seed,
                  DistanceCounts& n) const {
    return search(
        p, list, count, [&](size_t q2) -> const CandidateSphere& { return spheres[list[q2]]; }, seed, n);
  }
  /// Every triangle, culled by its plane when `use_cull`.
  double all(const Vec3& p, bool use_cull, DistanceCounts& n) const {
    Best b;
    for (const auto& T : tris_) {
      ++n.dc;
      if (lower_bound_) {  // binned search: skip triangles whose bounding sphere is no nearer than the best
        const Vec3 dcv = p - T.centre;
        const double lim = b.d + T.radius;
        if (dot(dcv, dcv) >= lim * lim) continue;
      }
      evaluate(p, T, 0xffffffffu, use_cull, b, n);
    }
    return b.d;
  }

 private:
  struct Best {
    double d = std::numeric_limits<double>::infinity();
    uint32_t tri = 0xffffffffu;
  };
  /// The candidates' loop: the lower-bound test on sphereOf(list position), then the exact part.
  template <class SphereOf>
  double search(const Vec3& p, const uint32_t* list, size_t count, SphereOf sphereOf, uint32_t& seed,
                DistanceCounts& n) const {
    Best b;
    if (seed != 0xffffffffu) {
      ++n.dc;
      evaluate(p, tris_[seed], seed, o_.cull, b, n);
    }
    for (size_t q2 = 0; q2 < count; ++q2) {
      ++n.dc;
      const CandidateSphere& sp = sphereOf(q2);
      const double dx = p.x - sp.x, dy = p.y - sp.y, dz = p.z - sp.z, lim = b.d + sp.r;
      if (dx * dx + dy * dy + dz * dz >= lim * lim) continue;
      const uint32_t f = list[q2];
      if (f != seed) evaluate(p, tris_[f], f, o_.cull, b, n);
    }
    seed = b.tri;
    return b.d;
  }
  /// The exact part of one (voxel, triangle) pair; the lower-bound test is done by the caller.
  void evaluate(const Vec3& p, const PreparedTriangle& T, uint32_t f, bool use_cull, Best& b, DistanceCounts& n) const {
    double d;
    if (T.degenerate) {
      d = T.degenerateDistance(p);
    } else if (o_.method == DistanceMethod::TwoD) {
      const Vec3 dl = p - T.p1;
      const double x = dot(T.ex, dl);  // the rotated x: distance to the plane (§5.5.5)
      if (use_cull && std::fabs(x) > R_) return;
      if (lower_bound_ && std::fabs(x) >= b.d) return;  // binned: the plane is no nearer than the best
      d = distance2DFromLocal(T, x, dot(T.ey, dl), dot(T.ez, dl));
    } else {
      const double pd = std::fabs(T.planeDistance(p));
      if (use_cull && pd > R_) return;
      if (lower_bound_ && pd >= b.d) return;  // binned: the plane is no nearer than the best
      d = o_.method == DistanceMethod::ThreeD ? distance3D(T, p) : distanceExact(T, p);
    }
    ++n.cp;
    if (d < b.d) {
      b.d = d;
      b.tri = f;
    }
  }

  const std::vector<PreparedTriangle>& tris_;
  const VoxeliseOptions& o_;
  const double R_;
  const bool lower_bound_;
};

}  // namespace voxlab::voxelise::voxelise_internal
