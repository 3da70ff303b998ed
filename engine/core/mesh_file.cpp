#include "core/mesh_file.h"
#include "core/mesh_import.h"

#include <OpenMesh/Core/IO/IOManager.hh>
#include <OpenMesh/Core/IO/importer/BaseImporter.hh>

#include <filesystem>
#include <fstream>
#include <optional>

#include "core/error.h"
#include "core/mesh_obj.h"
#include "core/mesh_ply.h"

namespace voxlab {
namespace mesh_file_internal {

using OpenMesh::EdgeHandle;
using OpenMesh::FaceHandle;
using OpenMesh::HalfedgeHandle;
using OpenMesh::Vec2f;
using OpenMesh::Vec3d;
using OpenMesh::Vec3f;
using OpenMesh::Vec3uc;
using OpenMesh::Vec4f;
using OpenMesh::Vec4uc;
using OpenMesh::VertexHandle;
namespace Attributes = OpenMesh::Attributes;

/// Records vertices and polygons exactly as OpenMesh's parsers deliver them; every attribute
/// call (colours, normals, texture coordinates, status) is ignored.
class ArrayImporter : public OpenMesh::IO::BaseImporter {
 public:
  Mesh mesh;
  uint64_t faces = 0;
  uint64_t bad_face = UINT64_MAX;  ///< first polygon referencing a missing vertex
  uint64_t bad_index = 0;

  VertexHandle add_vertex(const Vec3f& p) override {
    mesh.positions.insert(mesh.positions.end(), {p[0], p[1], p[2]});
    return VertexHandle(int(mesh.numVertices() - 1));
  }
  VertexHandle add_vertex(const Vec3d& p) override { return add_vertex(Vec3f(p)); }
  VertexHandle add_vertex() override { return add_vertex(Vec3f(0, 0, 0)); }
  void set_point(VertexHandle v, const Vec3f& p) override {
    if (v.is_valid() && size_t(v.idx()) < mesh.numVertices())
      for (int a = 0; a < 3; ++a) mesh.positions[3 * size_t(v.idx()) + a] = p[a];
  }
  FaceHandle add_face(const VHandles& idx) override {
    const uint64_t f = faces++;
    for (const auto& v : idx)
      if (!v.is_valid() || size_t(v.idx()) >= mesh.numVertices()) {
        if (bad_face == UINT64_MAX) {
          bad_face = f;
          bad_index = uint64_t(int64_t(v.idx()));
        }
        return FaceHandle(int(f));
      }
    for (size_t i = 1; i + 1 < idx.size(); ++i)
      mesh.addTriangle(uint32_t(idx[0].idx()), uint32_t(idx[i].idx()), uint32_t(idx[i + 1].idx()));
    return FaceHandle(int(f));
  }
  size_t n_vertices() const override { return mesh.numVertices(); }
  size_t n_faces() const override { return size_t(faces); }
  size_t n_edges() const override { return 0; }
  void reserve(unsigned nv, unsigned, unsigned nf) override {
    checkMeshCounts(path, nv, nf, file_bytes);  // before anything is reserved
    declared_vertices = nv;
    mesh.positions.reserve(size_t(nv) * 3);
    mesh.triangles.reserve(size_t(nf) * 3);
  }
  std::string path;
  int64_t file_bytes = 0;
  uint64_t declared_vertices = 0;

  // Half-edge construction and attributes: not part of the indexed list.
  HalfedgeHandle add_edge(VertexHandle, VertexHandle) override { return HalfedgeHandle(); }
  FaceHandle add_face(HalfedgeHandle) override { return FaceHandle(); }
  void add_face_texcoords(FaceHandle, VertexHandle, const std::vector<Vec2f>&) override {}
  void add_face_texcoords(FaceHandle, VertexHandle, const std::vector<Vec3f>&) override {}
  void set_face_texindex(FaceHandle, int) override {}
  void set_halfedge(VertexHandle, HalfedgeHandle) override {}
  void set_normal(VertexHandle, const Vec3f&) override {}
  void set_normal(VertexHandle, const Vec3d&) override {}
  void set_color(VertexHandle, const Vec3uc&) override {}
  void set_color(VertexHandle, const Vec4uc&) override {}
  void set_color(VertexHandle, const Vec3f&) override {}
  void set_color(VertexHandle, const Vec4f&) override {}
  void set_texcoord(VertexHandle, const Vec2f&) override {}
  void set_status(VertexHandle, const Attributes::StatusInfo&) override {}
  void set_next(HalfedgeHandle, HalfedgeHandle) override {}
  void set_face(HalfedgeHandle, FaceHandle) override {}
  void request_face_texcoords2D() override {}
  void set_texcoord(HalfedgeHandle, const Vec2f&) override {}
  void set_texcoord(VertexHandle, const Vec3f&) override {}
  void set_texcoord(HalfedgeHandle, const Vec3f&) override {}
  void set_status(HalfedgeHandle, const Attributes::StatusInfo&) override {}
  void set_color(EdgeHandle, const Vec3uc&) override {}
  void set_color(EdgeHandle, const Vec4uc&) override {}
  void set_color(EdgeHandle, const Vec3f&) override {}
  void set_color(EdgeHandle, const Vec4f&) override {}
  void set_status(EdgeHandle, const Attributes::StatusInfo&) override {}
  void set_normal(FaceHandle, const Vec3f&) override {}
  void set_normal(FaceHandle, const Vec3d&) override {}
  void set_color(FaceHandle, const Vec3uc&) override {}
  void set_color(FaceHandle, const Vec4uc&) override {}
  void set_color(FaceHandle, const Vec3f&) override {}
  void set_color(FaceHandle, const Vec4f&) override {}
  void set_status(FaceHandle, const Attributes::StatusInfo&) override {}
  void add_texture_information(int, std::string) override {}
};

/// The file through OpenMesh's parsers (binary PLY, OFF, STL), checked as it is read.
Mesh readThroughOpenMesh(const std::string& path, int64_t file_bytes, MeshFileCounts& counts) {
  ArrayImporter imp;
  imp.path = path;
  imp.file_bytes = file_bytes;
  OpenMesh::IO::Options opt;
  if (!OpenMesh::IO::IOManager().read(path, imp, opt))
    throw InputError(path + ": could not read mesh (expected a PLY, OBJ, OFF or STL file)");
  const auto& pos = imp.mesh.positions;
  for (size_t v = 0; v * 3 < pos.size(); ++v) checkFiniteVertex(path, v, pos[3 * v], pos[3 * v + 1], pos[3 * v + 2]);
  if (imp.declared_vertices > imp.mesh.numVertices())
    throw InputError(path + ": the header declares " + std::to_string(imp.declared_vertices) +
                     " vertices, but the file holds " + std::to_string(imp.mesh.numVertices()) + " (truncated?)");
  if (imp.bad_face != UINT64_MAX)
    throw InputError(path + ": face " + std::to_string(imp.bad_face) + " refers to vertex " +
                     std::to_string(int64_t(imp.bad_index)) + ", but the file has " +
                     std::to_string(imp.mesh.numVertices()) + " vertices" +
                     (imp.mesh.numVertices() ? " (0.." + std::to_string(imp.mesh.numVertices() - 1) + ")" : ""));
  counts = {imp.mesh.numVertices(), imp.faces, imp.mesh.numTriangles()};
  return std::move(imp.mesh);
}

/// A text PLY file through our own parser (see core/mesh_ply.h); nullopt for binary PLY.
std::optional<Mesh> readTextPly(const std::string& path, int64_t file_bytes, MeshFileCounts& counts) {
  std::ifstream in(path, std::ios::binary);
  readPlyMagic(in, path);
  const PlyHeader header = readPlyHeader(in, path);
  if (header.format != "ascii") return std::nullopt;
  uint64_t vertices = 0, faces = 0;
  for (const PlyElement& e : header.elements) {
    if (e.name == "vertex") vertices = e.count;
    if (e.name == "face") faces = e.count;
  }
  checkMeshCounts(path, vertices, faces, file_bytes);  // the same message as every other format's
  const std::streamoff body_at = in.tellg();
  if (body_at < 0 || body_at > file_bytes) throw InputError(path + ": cannot find the end of the PLY header");
  std::string body(size_t(file_bytes - body_at), '\0');  // the file's own size, not a header's claim
  in.read(body.data(), std::streamsize(body.size()));
  body.resize(size_t(in.gcount()));
  TextMesh m = readTextPlyBody(body, header, path);
  counts = {m.mesh.numVertices(), m.faces, m.mesh.numTriangles()};
  return std::move(m.mesh);
}

/// An OBJ file through our own parser (see core/mesh_obj.h).
Mesh readObj(const std::string& path, int64_t file_bytes, MeshFileCounts& counts) {
  std::ifstream in(path, std::ios::binary);
  std::string text(size_t(file_bytes), '\0');  // the file's own size
  in.read(text.data(), std::streamsize(text.size()));
  text.resize(size_t(in.gcount()));
  TextMesh m = readTextObj(text, path);
  counts = {m.mesh.numVertices(), m.faces, m.mesh.numTriangles()};
  return std::move(m.mesh);
}

}  // namespace mesh_file_internal

Mesh readMeshFile(const std::string& path, MeshFileCounts* counts) {
  using namespace mesh_file_internal;
  const int64_t bytes = checkMeshFileBeforeRead(path);
  MeshFileCounts c;
  const std::string ext = meshFileExtension(path);
  std::optional<Mesh> ours;
  if (ext == ".ply") ours = readTextPly(path, bytes, c);
  else if (ext == ".obj") ours = readObj(path, bytes, c);
  Mesh m = ours ? std::move(*ours) : readThroughOpenMesh(path, bytes, c);
  if (counts) *counts = c;
  m.computeVertexNormals();
  return m;
}

}  // namespace voxlab
