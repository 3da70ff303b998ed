// Sparse scalar volumes: an OpenVDB tree with its index-to-world transform and background, the
// storage for data whose interesting part is a thin shell (narrow-band distance fields, contour
// fields, level sets read from .vdb files). Memory follows the active voxels, not the bounding
// box: a 2048^3 narrow band is tens of MB where the dense float volume is 32 GB.
//
// This header is OpenVDB-free on purpose (OpenVDB translation units are slow to compile); the
// grid itself is reached through core/sparse_volume_vdb.h, included from .cpp files only.
#pragma once

#include <cstdint>
#include <memory>

#include "core/volume.h"

namespace voxlab {

/// @brief A sparse volume: float or uint8 voxels in an OpenVDB tree. Voxel (i, j, k) sits at
/// world origin + (i, j, k) * spacing, as for Volume; voxels outside the active set read as the
/// background.
class SparseVolume {
 public:
  struct Impl;  ///< the grid (core/sparse_volume_vdb.h)

  explicit SparseVolume(std::shared_ptr<const Impl> impl);

  VoxelType type() const;  ///< VoxelType::f32 or VoxelType::u8
  Vec3 spacing() const;
  Vec3 origin() const;  ///< world position of index (0, 0, 0)
  double background() const;
  bool isLevelSet() const;
  int64_t activeVoxels() const;
  int64_t leafNodes() const;
  /// Memory of the tree (OpenVDB's memUsage).
  int64_t bytes() const;
  /// The inclusive index box of the active voxels; lo > hi in every axis when there are none.
  void activeBounds(Index3& lo, Index3& hi) const;
  /// The value range of the active voxels (and of the background when any voxel is inactive
  /// inside the active box); {0, 0} for an empty grid.
  std::pair<double, double> range() const;

  const Impl& impl() const { return *impl_; }

 private:
  std::shared_ptr<const Impl> impl_;
};

/// What a conversion between dense and sparse storage cost: the driver reports both in the
/// consuming step's `<label>.densify_ms` / `densify_bytes` columns.
struct ConversionStats {
  double ms = 0;
  int64_t bytes = 0;  ///< bytes of the volume produced
};

/// @brief The dense volume over the active-voxel bounding box (its origin is the world position
/// of the box's minimum corner; inactive voxels inside the box hold the background).
/// @throws InputError for an empty grid or a box over maxVolumeBytes().
AnyVolume densify(const SparseVolume& s, ConversionStats* stats = nullptr);

/// @brief A sparse copy of a dense volume: voxels within @p tolerance of @p background stay
/// inactive. Float and uint8 volumes keep their type; int16 and uint16 become float (OpenVDB has
/// no 16-bit grids registered here).
/// @throws InputError on NaN voxels (OpenVDB would store them as the background).
SparseVolume sparsify(const AnyVolume& v, double background, double tolerance, bool level_set = false,
                      ConversionStats* stats = nullptr);

}  // namespace voxlab
