// The span of a ray inside an axis-aligned box (the slab method), shared by the ray casters and
// the ground truths that clip their rays to a volume's box.
#pragma once

#include <algorithm>
#include <utility>

#include "core/vec.h"

namespace voxlab {

/// @brief Narrows [t0, t1] to the parameters t of the points p + t d inside the box [lo, hi]
/// (faces included). A ray parallel to a slab and outside it misses. Returns whether the span
/// is non-empty; t0 and t1 are then its ends (their values are unspecified on a miss).
inline bool clipToBox(const Vec3& p, const Vec3& d, const Vec3& lo, const Vec3& hi, double& t0, double& t1) {
  for (int a = 0; a < 3; ++a) {
    if (d[a] == 0) {
      if (p[a] < lo[a] || p[a] > hi[a]) return false;
      continue;
    }
    double ta = (lo[a] - p[a]) / d[a], tb = (hi[a] - p[a]) / d[a];
    if (ta > tb) std::swap(ta, tb);
    t0 = std::max(t0, ta);
    t1 = std::min(t1, tb);
  }
  return t0 <= t1;
}

}  // namespace voxlab
