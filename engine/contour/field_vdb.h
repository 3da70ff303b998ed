// The contour field's sparse storage (OpenVDB kept out of this header: its TUs are heavy).
#pragma once

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "core/sparse_volume.h"
#include "core/volume.h"

namespace voxlab::contour {

struct VdbFieldInfo {
  uint64_t active_voxels = 0;
  uint64_t bytes = 0;  ///< memUsage of the pruned grid
};

/// @brief The field as an OpenVDB FloatGrid, written z plane by z plane: active voxels are the
/// band's (their values as computed), every other voxel keeps only its sign as ±band (inside
/// positive; the background is the outside, -band), pruned to tiles.
class FieldGrid {
 public:
  FieldGrid(Vec3 spacing, Vec3 origin, int64_t nx, int64_t ny, float band);
  ~FieldGrid();
  /// Plane k: nx * ny values and active flags (x fastest). Planes may come in any order.
  void addPlane(int64_t k, const float* values, const char* active);
  /// Merges uniform inactive leaves into tiles (values unchanged).
  void prune();
  /// Prunes the tree and reports it.
  VdbFieldInfo info();
  /// Copies the grid over the dense volume's box into @p vol (what is tiled is what the grid holds).
  void toDense(Volume<float>& vol);
  /// The grid as a sparse volume; saves it first when @p path is non-empty.
  SparseVolume finish(const std::string& path);

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

/// @brief Stores @p vol through a FieldGrid whose active voxels are those marked in @p active
/// (the narrow band), then overwrites @p vol from the grid. Saves the grid when @p path is
/// non-empty (world transform as the volume).
VdbFieldInfo storeThroughVdb(Volume<float>& vol, const std::vector<char>& active, float band, const std::string& path);

}  // namespace voxlab::contour
