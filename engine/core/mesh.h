// Triangle meshes (isosurfaces, voxeliser input, contour reconstructions) on OpenMesh's TriMesh.
#pragma once

#include <OpenMesh/Core/Mesh/TriMesh_ArrayKernelT.hh>

#include <string>

#include "core/vec.h"

namespace voxlab {

struct MeshTraits : public OpenMesh::DefaultTraits {
  using Point = OpenMesh::Vec3f;
  using Normal = OpenMesh::Vec3f;
  VertexAttributes(OpenMesh::Attributes::Normal);
  FaceAttributes(OpenMesh::Attributes::Normal);
};

using TriMesh = OpenMesh::TriMesh_ArrayKernelT<MeshTraits>;

/// @brief A triangle mesh in world coordinates with vertex normals and an optional
/// per-vertex scalar (e.g. the value of a second volume mapped onto the surface).
///
/// Isosurface extractors build meshes from index arrays (fast); OpenMesh's half-edge
/// structure is built on demand by `trimesh()` for topology queries and file I/O.
class Mesh {
 public:
  std::vector<float> positions;     ///< xyz per vertex, world units
  std::vector<float> normals;       ///< xyz per vertex (unit, outward), empty if none
  std::vector<float> scalars;       ///< one per vertex, empty if none
  std::vector<uint32_t> triangles;  ///< three vertex indices per triangle, counter-clockwise seen from outside

  size_t numVertices() const { return positions.size() / 3; }
  size_t numTriangles() const { return triangles.size() / 3; }
  bool empty() const { return triangles.empty(); }
  size_t bytes() const { return positions.size() * 4 + normals.size() * 4 + scalars.size() * 4 + triangles.size() * 4; }
  Vec3 vertex(size_t i) const { return {positions[3 * i], positions[3 * i + 1], positions[3 * i + 2]}; }
  Vec3 normal(size_t i) const { return {normals[3 * i], normals[3 * i + 1], normals[3 * i + 2]}; }
  void addVertex(const Vec3& p) {
    positions.push_back(float(p.x));
    positions.push_back(float(p.y));
    positions.push_back(float(p.z));
  }
  void addNormal(const Vec3& n) {
    normals.push_back(float(n.x));
    normals.push_back(float(n.y));
    normals.push_back(float(n.z));
  }
  void addTriangle(uint32_t a, uint32_t b, uint32_t c) {
    triangles.push_back(a);
    triangles.push_back(b);
    triangles.push_back(c);
  }
  /// Bounding box of the vertices (min, max); zero box for an empty mesh.
  std::pair<Vec3, Vec3> bounds() const;
  /// Area-weighted vertex normals from the triangles (geometric normals).
  void computeVertexNormals();

  /// OpenMesh copy (half-edge structure, vertex normals and a "scalar" property when present).
  /// Faces OpenMesh refuses (complex edges) are skipped; their count is returned in `rejected`.
  TriMesh trimesh(size_t* rejected = nullptr) const;
  static Mesh fromTriMesh(const TriMesh& m);
};

/// Reads PLY/OBJ/OFF/STL as stored (see readMeshFile in core/mesh_file.h). Throws InputError.
Mesh readMesh(const std::string& path);
/// Writes by extension (.ply, .obj, .off, .stl) with normals when present. Throws InputError.
void writeMesh(const Mesh& mesh, const std::string& path);

}  // namespace voxlab
