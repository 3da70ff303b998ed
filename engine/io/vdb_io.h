// OpenVDB export/import of float volumes. The header is OpenVDB-free on purpose: every OpenVDB
// include lives in vdb_io.cpp (those translation units are slow and memory-hungry to compile).
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "core/sparse_volume.h"
#include "core/volume.h"

namespace voxlab::io {

/// @brief Writes a dense float volume as a sparse OpenVDB FloatGrid.
///
/// Voxels within @p tolerance of @p background stay inactive (and read back as the
/// background); the others become active voxels. Voxel (i, j, k) of the volume is VDB index
/// coordinate (i, j, k); the transform scales by the spacing and translates by the origin, so
/// world positions agree with Volume::indexToWorld().
/// @param vol         the volume (must not contain NaN: OpenVDB would store it as background)
/// @param path        output .vdb file (overwritten)
/// @param grid_name   name of the grid in the file
/// @param background  background value of the sparse grid
/// @param tolerance   |v - background| <= tolerance makes a voxel inactive
/// @param level_set   mark the grid class as level set instead of the default fog volume
/// @return the number of active voxels written
/// @throws InputError on NaN voxels or when the file cannot be written
int64_t writeVdb(const Volume<float>& vol, const std::string& path, const std::string& grid_name = "density",
                 float background = 0.f, float tolerance = 0.f, bool level_set = false);

/// @brief Reads a FloatGrid into a dense volume covering its active-voxel bounding box.
///
/// Spacing is the transform's voxel size, origin the world position of the bounding box's
/// minimum corner voxel; voxels inside the box that are inactive hold their stored (usually
/// background) value.
/// @param path       .vdb file
/// @param grid_name  grid to read; empty = the first FloatGrid in the file
/// @throws InputError for a missing or unreadable file, no FloatGrid, a named grid that is absent
///         (the message lists the grids present) or not float, an empty grid
Volume<float> readVdb(const std::string& path, const std::string& grid_name = "");

/// @brief Reads a FloatGrid as it is stored: sparse, no dense copy (source.vdb).
/// @throws InputError as readVdb()
SparseVolume readSparseVdb(const std::string& path, const std::string& grid_name = "");

/// @brief Writes a sparse volume's grid, as it is, to a .vdb file under @p grid_name.
void writeSparseVdb(const SparseVolume& v, const std::string& path, const std::string& grid_name);

/// @brief One grid of a .vdb file, as listed by listVdbGrids().
struct VdbGridInfo {
  std::string name;
  std::string type;           ///< OpenVDB type name, e.g. "Tree_float_5_4_3"
  bool is_float = false;      ///< a FloatGrid, readable by readVdb()
  int64_t active_voxels = 0;  ///< from the file's metadata (-1 when not recorded)
};

/// @brief Lists the grids of a .vdb file without reading their voxels.
/// @param path  .vdb file
/// @throws InputError for a missing or unreadable file
std::vector<VdbGridInfo> listVdbGrids(const std::string& path);

}  // namespace voxlab::io
