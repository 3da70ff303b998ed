// Triangle meshes (isosurfaces, voxeliser input, contour reconstructions) on OpenMesh's TriMesh.
#pragma once

#include <OpenMesh/Core/Mesh/TriMesh_ArrayKernelT.hh>

#include <cstddef>
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "core/vec.h"

namespace voxlab {

namespace mesh_internal {
/// Arrays of at least this many bytes live in transparent huge pages (see allocateHuge).
constexpr size_t kHugeBytes = size_t(4) << 20;
/// @brief n elements of `size` bytes (at least kHugeBytes), aligned to 2 MiB and advised as transparent huge pages: an
/// extractor's first touch of an 8 MB output then takes 4 page faults instead of 2,000 (the
/// kernel's page faults were a sixth of iso.fast's time on CThead). Throws std::bad_alloc.
void* allocateHuge(size_t n, size_t size);
void freeHuge(void* p) noexcept;
}  // namespace mesh_internal

/// @brief std::allocator whose value-less construct() default-initialises: resize() leaves new
/// floats and indices uninitialised. An extractor that counts first allocates its output once and
/// writes every element in parallel, so the pages are first touched by the threads that fill them
/// instead of by one serial zero-fill. Large arrays come from mesh_internal::allocateHuge.
template <class T>
struct DefaultInitAllocator : std::allocator<T> {
  template <class U>
  struct rebind {
    using other = DefaultInitAllocator<U>;
  };
  DefaultInitAllocator() = default;
  template <class U>
  DefaultInitAllocator(const DefaultInitAllocator<U>&) noexcept {}
  T* allocate(size_t n) {
    if (n > mesh_internal::kHugeBytes / sizeof(T)) return static_cast<T*>(mesh_internal::allocateHuge(n, sizeof(T)));
    return std::allocator<T>::allocate(n);
  }
  void deallocate(T* p, size_t n) noexcept {
    if (n > mesh_internal::kHugeBytes / sizeof(T)) mesh_internal::freeHuge(p);
    else std::allocator<T>::deallocate(p, n);
  }
  template <class U>
  void construct(U* p) noexcept {
    ::new (static_cast<void*>(p)) U;
  }
  template <class U, class... A>
  void construct(U* p, A&&... a) {
    ::new (static_cast<void*>(p)) U(std::forward<A>(a)...);
  }
};

/// The arrays of a Mesh (see DefaultInitAllocator: resize() does not zero them).
template <class T>
using MeshArray = std::vector<T, DefaultInitAllocator<T>>;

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
  MeshArray<float> positions;     ///< xyz per vertex, world units
  MeshArray<float> normals;       ///< xyz per vertex (unit, outward), empty if none
  MeshArray<float> scalars;       ///< one per vertex, empty if none
  MeshArray<uint32_t> triangles;  ///< three vertex indices per triangle, counter-clockwise seen from outside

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
