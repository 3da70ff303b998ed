// Mesh files read as stored: the indexed polygon list of the file, fan-triangulated, with no
// half-edge kernel in between (which would split non-manifold vertices and drop or re-add faces).
#pragma once

#include <cstdint>
#include <string>

#include "core/mesh.h"

namespace voxlab {

/// What the file itself holds, before any triangulation.
struct MeshFileCounts {
  uint64_t vertices = 0;   ///< vertices as stored
  uint64_t faces = 0;      ///< polygons as stored (STL: facets)
  uint64_t triangles = 0;  ///< triangles after fan-triangulating the polygons
};

/// @brief Reads PLY/OBJ/OFF/STL (text PLY with our own parser, core/mesh_ply.h; the others
/// with OpenMesh's) into the exact indexed triangle list
/// the file stores: vertex i of the file is vertex i of the mesh, duplicate and degenerate
/// faces are kept (metric.mesh_topology counts them), polygons are fanned from their first
/// vertex. STL stores no indices; OpenMesh's STL parser merges equal positions. Vertex normals
/// are recomputed from the triangles. Throws InputError (file missing, unparseable, or a face
/// referencing a vertex the file does not have).
Mesh readMeshFile(const std::string& path, MeshFileCounts* counts = nullptr);

namespace mesh_file_internal {
/// The file through OpenMesh's parsers alone (what readMeshFile uses for all but text PLY), after
/// checkMeshFileBeforeRead gave `file_bytes`; tests compare our text PLY parser against it.
Mesh readThroughOpenMesh(const std::string& path, int64_t file_bytes, MeshFileCounts& counts);
}  // namespace mesh_file_internal

}  // namespace voxlab
