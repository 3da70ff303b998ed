// OpenVDB pieces shared by the translation units that use OpenVDB (vdb_io.cpp, the contour
// field, the voxeliser). Include from .cpp files only: OpenVDB headers are slow to compile.
#pragma once

#include <openvdb/openvdb.h>

#include <string>

#include "core/vec.h"

namespace voxlab::io {

/// openvdb::initialize(), once per process.
void initVdb();

/// The linear transform that puts VDB index (i, j, k) at origin + (i, j, k) * spacing, as
/// Volume::indexToWorld does.
openvdb::math::Transform::Ptr volumeTransform(const Vec3& spacing, const Vec3& origin);

/// Writes the grids to a .vdb file; OpenVDB errors become InputError naming the path.
void writeVdbGrids(const openvdb::GridPtrVec& grids, const std::string& path);

}  // namespace voxlab::io
