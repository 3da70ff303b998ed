#include "core/mesh.h"

#include <OpenMesh/Core/IO/MeshIO.hh>

#include <sys/mman.h>

#include <cstdint>
#include <cstdlib>
#include <filesystem>
#include <new>
#include <fstream>
#include <vector>

#include "core/error.h"
#include "core/mesh_file.h"

namespace voxlab {

namespace mesh_internal {

void* allocateHuge(size_t n, size_t size) {
  constexpr size_t kPage = size_t(2) << 20;
  if (n > (SIZE_MAX - kPage) / size) throw std::bad_array_new_length();
  const size_t bytes = (n * size + kPage - 1) / kPage * kPage;
  void* p = std::aligned_alloc(kPage, bytes);
  if (!p) throw std::bad_alloc();
#if defined(MADV_HUGEPAGE)
  madvise(p, bytes, MADV_HUGEPAGE);  // advice: a kernel without huge pages only forgoes the speed
#endif
  return p;
}

void freeHuge(void* p) noexcept { std::free(p); }

}  // namespace mesh_internal

std::pair<Vec3, Vec3> Mesh::bounds() const {
  if (positions.empty()) return {Vec3{}, Vec3{}};
  Vec3 lo = vertex(0), hi = lo;
  for (size_t i = 1; i < numVertices(); ++i) {
    lo = vmin(lo, vertex(i));
    hi = vmax(hi, vertex(i));
  }
  return {lo, hi};
}

void Mesh::computeVertexNormals() {
  std::vector<double> acc(positions.size(), 0.0);
  for (size_t t = 0; t < numTriangles(); ++t) {
    uint32_t a = triangles[3 * t], b = triangles[3 * t + 1], c = triangles[3 * t + 2];
    Vec3 n = cross(vertex(b) - vertex(a), vertex(c) - vertex(a));  // |n| = 2 * area
    for (uint32_t v : {a, b, c})
      for (int d = 0; d < 3; ++d) acc[3 * v + d] += n[d];
  }
  normals.assign(positions.size(), 0.0f);
  for (size_t v = 0; v < numVertices(); ++v) {
    Vec3 n = normalize(Vec3(acc[3 * v], acc[3 * v + 1], acc[3 * v + 2]));
    for (int d = 0; d < 3; ++d) normals[3 * v + d] = float(n[d]);
  }
}

TriMesh Mesh::trimesh(size_t* rejected) const {
  TriMesh m;
  std::vector<TriMesh::VertexHandle> vh(numVertices());
  for (size_t i = 0; i < numVertices(); ++i)
    vh[i] = m.add_vertex(TriMesh::Point(positions[3 * i], positions[3 * i + 1], positions[3 * i + 2]));
  if (!normals.empty())
    for (size_t i = 0; i < numVertices(); ++i)
      m.set_normal(vh[i], TriMesh::Normal(normals[3 * i], normals[3 * i + 1], normals[3 * i + 2]));
  if (!scalars.empty()) {
    OpenMesh::VPropHandleT<float> sp;
    m.add_property(sp, "scalar");
    for (size_t i = 0; i < numVertices(); ++i) m.property(sp, vh[i]) = scalars[i];
  }
  size_t bad = 0;
  for (size_t t = 0; t < numTriangles(); ++t) {
    auto f = m.add_face(vh[triangles[3 * t]], vh[triangles[3 * t + 1]], vh[triangles[3 * t + 2]]);
    if (!f.is_valid()) ++bad;
  }
  if (rejected) *rejected = bad;
  return m;
}

Mesh Mesh::fromTriMesh(const TriMesh& m) {
  Mesh out;
  out.positions.reserve(m.n_vertices() * 3);
  for (auto v : m.vertices()) {
    auto p = m.point(v);
    out.positions.insert(out.positions.end(), {p[0], p[1], p[2]});
  }
  if (m.has_vertex_normals()) {
    for (auto v : m.vertices()) {
      auto n = m.normal(v);
      out.normals.insert(out.normals.end(), {n[0], n[1], n[2]});
    }
  }
  for (auto f : m.faces()) {
    std::vector<uint32_t> idx;
    for (auto v : m.fv_range(f)) idx.push_back(uint32_t(v.idx()));
    for (size_t i = 1; i + 1 < idx.size(); ++i) out.addTriangle(idx[0], idx[i], idx[i + 1]);
  }
  return out;
}

Mesh readMesh(const std::string& path) { return readMeshFile(path); }

namespace {
/// Binary little-endian PLY written directly from the arrays: lossless even for the
/// non-manifold meshes OpenMesh's half-edge structure refuses (those are what the topology
/// experiments study).
void writePly(const Mesh& mesh, const std::string& path) {
  std::ofstream out(path, std::ios::binary);
  if (!out) throw InputError(path + ": cannot write mesh");
  const bool normals = mesh.normals.size() == mesh.positions.size() && !mesh.normals.empty();
  const bool scalars = mesh.scalars.size() == mesh.numVertices() && !mesh.scalars.empty();
  out << "ply\nformat binary_little_endian 1.0\ncomment voxlab\nelement vertex " << mesh.numVertices()
      << "\nproperty float x\nproperty float y\nproperty float z\n";
  if (normals) out << "property float nx\nproperty float ny\nproperty float nz\n";
  if (scalars) out << "property float scalar\n";
  out << "element face " << mesh.numTriangles() << "\nproperty list uchar uint vertex_indices\nend_header\n";
  std::vector<char> buf;
  buf.reserve(mesh.numVertices() * 28 + mesh.numTriangles() * 13);
  auto put = [&](const void* p, size_t n) { buf.insert(buf.end(), (const char*)p, (const char*)p + n); };
  for (size_t i = 0; i < mesh.numVertices(); ++i) {
    put(&mesh.positions[3 * i], 12);
    if (normals) put(&mesh.normals[3 * i], 12);
    if (scalars) put(&mesh.scalars[i], 4);
  }
  for (size_t t = 0; t < mesh.numTriangles(); ++t) {
    const unsigned char three = 3;
    put(&three, 1);
    put(&mesh.triangles[3 * t], 12);
  }
  out.write(buf.data(), std::streamsize(buf.size()));
  if (!out) throw InputError(path + ": write failed");
}
}  // namespace

void writeMesh(const Mesh& mesh, const std::string& path) {
  std::filesystem::path fp(path);
  if (fp.has_parent_path()) std::filesystem::create_directories(fp.parent_path());
  if (fp.extension() == ".ply") return writePly(mesh, path);
  TriMesh m = mesh.trimesh();
  OpenMesh::IO::Options opt;
  if (!mesh.normals.empty()) opt += OpenMesh::IO::Options::VertexNormal;
  std::filesystem::path p(path);
  if (p.has_parent_path()) std::filesystem::create_directories(p.parent_path());
  if (p.extension() == ".ply" || p.extension() == ".stl") opt += OpenMesh::IO::Options::Binary;
  if (!OpenMesh::IO::write_mesh(m, path, opt))
    throw InputError(path + ": could not write mesh (supported: .ply, .obj, .off, .stl)");
}

}  // namespace voxlab
