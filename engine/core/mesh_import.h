// The checks around OpenMesh's mesh readers: the element counts of a file's header are held
// against the file's size before anything is reserved, and text that OpenMesh's parsers would
// misread (non-finite coordinates, OFF faces that outrun the file, PLY headers that never end)
// is refused first, naming its line.
#pragma once

#include <cstdint>
#include <string>

#include "core/mesh.h"

namespace voxlab {

/// The file's extension in lower case (".ply"): the format it is read as.
std::string meshFileExtension(const std::string& path);

/// The checks before any reader runs: the file exists, its text coordinates are finite, an
/// ASCII OFF's faces name existing vertices and a PLY header ends. Returns the file's size.
int64_t checkMeshFileBeforeRead(const std::string& path);
/// Refuses header counts that the file's `file_bytes` cannot hold (called from an importer's
/// reserve(), before anything is allocated).
void checkMeshCounts(const std::string& path, uint64_t vertices, uint64_t faces, int64_t file_bytes);
/// Refuses a vertex that is not finite (binary readers write positions past the importer).
void checkFiniteVertex(const std::string& path, uint64_t vertex, double x, double y, double z);

}  // namespace voxlab
