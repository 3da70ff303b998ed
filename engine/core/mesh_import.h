// Checked mesh import through OpenMesh's readers: the element counts of a file's header are
// held against the file's size before anything is reserved, and vertices that are not finite
// or faces that name a vertex the file does not have are errors naming the element, instead of
// a silently dropped face and a library line on stderr.
#pragma once

#include <cstdint>
#include <string>

#include "core/mesh.h"

namespace voxlab {

/// @brief Reads a PLY, OBJ, OFF or STL file into `m` (cleared first).
/// @throws InputError e.g. "bad.off: the header declares 1000000000 vertices and 1 faces, more
///         than the 64-byte file can hold", "bad.ply: vertex 3 is (nan, 0, 1), expected finite
///         coordinates", "bad.off: face 7 refers to vertex 12, but the file has 8 vertices (0..7)",
///         "<file>: could not read mesh (expected a PLY, OBJ, OFF or STL file)".
void importMesh(TriMesh& m, const std::string& path);

/// The checks before any reader runs: the file exists, its text coordinates are finite, an
/// ASCII OFF's faces name existing vertices and a PLY header ends. Returns the file's size.
int64_t checkMeshFileBeforeRead(const std::string& path);
/// Refuses header counts that the file's `file_bytes` cannot hold (called from an importer's
/// reserve(), before anything is allocated).
void checkMeshCounts(const std::string& path, uint64_t vertices, uint64_t faces, int64_t file_bytes);
/// Refuses a vertex that is not finite (binary readers write positions past the importer).
void checkFiniteVertex(const std::string& path, uint64_t vertex, double x, double y, double z);

}  // namespace voxlab
