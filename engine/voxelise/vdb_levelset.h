// The voxeliser's narrow band as an OpenVDB FloatGrid level set (.vdb). OpenVDB-free header:
// the one OpenVDB translation unit of the voxeliser is vdb_levelset.cpp.
#pragma once

#include <cstdint>
#include <string>

#include "core/volume.h"

namespace voxlab::voxelise {

/// @brief Writes the band voxels (band != 0) of a signed distance volume as the active voxels of
/// an OpenVDB level set (GRID_LEVEL_SET, inside negative as OpenVDB expects: values are negated
/// when `inside_positive`), background = `background` (world units), signs of the inactive
/// voxels and tiles by tools::signedFloodFill. Voxel (i, j, k) is VDB coordinate (i, j, k); the
/// transform scales by the spacing and translates by the origin (as io::writeVdb).
/// @return the number of active voxels
/// @throws InputError when the file cannot be written or the volumes differ in size
int64_t writeLevelSetVdb(const Volume<float>& sdf, const Volume<uint8_t>& band, bool inside_positive, float background,
                         const std::string& path, const std::string& grid_name = "sdf");

}  // namespace voxlab::voxelise
