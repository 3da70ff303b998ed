// The contour field's sparse storage (OpenVDB kept out of this header: its TUs are heavy).
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "core/volume.h"

namespace voxlab::contour {

struct VdbFieldInfo {
  uint64_t active_voxels = 0;
  uint64_t bytes = 0;  ///< memUsage of the pruned grid
};

/// @brief Stores @p vol as an OpenVDB FloatGrid whose active voxels are those marked in
/// @p active (the narrow band); every other voxel is inactive and keeps only its sign as ±band
/// (inactive tiles after pruning). Then overwrites @p vol from the grid, so what is tiled is what
/// the sparse grid holds. Saves the grid when @p path is non-empty (world transform as the volume).
VdbFieldInfo storeThroughVdb(Volume<float>& vol, const std::vector<char>& active, float band, const std::string& path);

}  // namespace voxlab::contour
