// What the dense and the sparse soft-field samplers share (soft_field.cpp, soft_sparse.cpp), so
// that both visit the same voxels of each soft object and sum the same terms.
#pragma once

#include <array>
#include <cstdint>

#include "soft/soft_field.h"

namespace voxlab::soft::soft_internal {

inline Vec3 voxelCentre(const Vec3& origin, const Vec3& spacing, int64_t i, int64_t j, int64_t k) {
  return {origin.x + double(i) * spacing.x, origin.y + double(j) * spacing.y, origin.z + double(k) * spacing.z};
}

/// A soft object's voxel bounding box, widened by one voxel against rounding (the r^2 < R^2 test
/// decides), clipped to the grid of n voxels; lo > hi on an axis: no voxel.
struct VoxelBox {
  int64_t lo[3], hi[3];
  bool empty() const { return lo[0] > hi[0] || lo[1] > hi[1] || lo[2] > hi[2]; }
};
VoxelBox voxelBox(const Primitive& q, const std::array<int64_t, 3>& n, const Vec3& spacing, const Vec3& origin);

}  // namespace voxlab::soft::soft_internal
