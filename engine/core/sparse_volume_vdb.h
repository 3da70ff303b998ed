// The OpenVDB side of SparseVolume: for the translation units that read or build the grid
// (sources, producers, sparse-aware methods). Include from .cpp files only.
#pragma once

#include <openvdb/openvdb.h>

#include <variant>

#include "core/sparse_volume.h"

namespace voxlab {

using UInt8Tree = openvdb::tree::Tree4<uint8_t, 5, 4, 3>::Type;
using UInt8Grid = openvdb::Grid<UInt8Tree>;

struct SparseVolume::Impl {
  std::variant<openvdb::FloatGrid::ConstPtr, UInt8Grid::ConstPtr> grid;
};

/// Wraps a grid (linear transform, axis-aligned voxels) as a SparseVolume.
/// @throws InputError for a non-linear or rotated transform.
SparseVolume wrapGrid(openvdb::FloatGrid::ConstPtr grid);
SparseVolume wrapGrid(UInt8Grid::ConstPtr grid);

/// The float grid of a float SparseVolume (null for uint8).
openvdb::FloatGrid::ConstPtr floatGrid(const SparseVolume& s);

}  // namespace voxlab
