// readMeshFile keeps the indexed triangle list exactly as the file stores it, whatever its
// defects (OpenMesh's half-edge kernel would split non-manifold vertices and drop faces).
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "core/error.h"
#include "core/mesh_file.h"
#include "metrics/defect_meshes.h"
#include "metrics/mesh_topology.h"

using namespace voxlab;

namespace {

std::string tmpPath(const std::string& name) {
  return (std::filesystem::temp_directory_path() / ("voxlab_mesh_file_" + name)).string();
}

void writeOff(const Mesh& m, const std::string& path) {
  std::ofstream o(path);
  o << "OFF\n" << m.numVertices() << " " << m.numTriangles() << " 0\n";
  for (size_t v = 0; v < m.numVertices(); ++v) o << m.positions[3 * v] << " " << m.positions[3 * v + 1] << " " << m.positions[3 * v + 2] << "\n";
  for (size_t t = 0; t < m.numTriangles(); ++t) o << "3 " << m.triangles[3 * t] << " " << m.triangles[3 * t + 1] << " " << m.triangles[3 * t + 2] << "\n";
}

void writeObj(const Mesh& m, const std::string& path) {
  std::ofstream o(path);
  for (size_t v = 0; v < m.numVertices(); ++v) o << "v " << m.positions[3 * v] << " " << m.positions[3 * v + 1] << " " << m.positions[3 * v + 2] << "\n";
  for (size_t t = 0; t < m.numTriangles(); ++t) o << "f " << m.triangles[3 * t] + 1 << " " << m.triangles[3 * t + 1] + 1 << " " << m.triangles[3 * t + 2] + 1 << "\n";
}

/// Writes `m` in every indexed format and expects the same vertices, triangles and counts back.
void expectReadAsStored(const Mesh& m, const std::string& name) {
  for (const std::string ext : {".off", ".obj", ".ply"}) {
    const std::string path = tmpPath(name + ext);
    if (ext == ".off") writeOff(m, path);
    else if (ext == ".obj") writeObj(m, path);
    else writeMesh(m, path);
    MeshFileCounts c;
    const Mesh r = readMeshFile(path, &c);
    SCOPED_TRACE(path);
    EXPECT_EQ(c.vertices, m.numVertices());
    EXPECT_EQ(c.faces, m.numTriangles());
    EXPECT_EQ(c.triangles, m.numTriangles());
    EXPECT_EQ(r.triangles, m.triangles);
    ASSERT_EQ(r.positions.size(), m.positions.size());
    for (size_t i = 0; i < m.positions.size(); ++i) EXPECT_NEAR(r.positions[i], m.positions[i], 1e-5);
    EXPECT_EQ(r.normals.size(), r.positions.size());
    std::filesystem::remove(path);
  }
}

}  // namespace

TEST(MeshFile, TwoCubesSharingAnEdgeReadAsStored) {
  expectReadAsStored(testmesh::twoCubesSharingAnEdge(), "cubes");
}
TEST(MeshFile, FourTrianglesOnOneEdgeReadAsStored) {
  expectReadAsStored(testmesh::fourTrianglesOnOneEdge(), "hinge");
}
TEST(MeshFile, BowTieReadAsStored) { expectReadAsStored(testmesh::bowTie(), "bowtie"); }
TEST(MeshFile, DuplicatedFacesReadAsStored) {
  expectReadAsStored(testmesh::tetrahedronWithDuplicates(), "dups");
}

TEST(MeshFile, PolygonsAreFannedAndDegenerateFacesKept) {
  const std::string path = tmpPath("poly.off");
  {
    std::ofstream o(path);
    o << "OFF\n5 3 0\n0 0 0\n1 0 0\n1 1 0\n0 1 0\n2 2 0\n4 0 1 2 3\n3 1 1 4\n3 0 1 2\n";
  }
  MeshFileCounts c;
  const Mesh r = readMeshFile(path, &c);
  EXPECT_EQ(c.vertices, 5u);
  EXPECT_EQ(c.faces, 3u);
  EXPECT_EQ(c.triangles, 4u);
  EXPECT_EQ(r.triangles, (std::vector<uint32_t>{0, 1, 2, 0, 2, 3, 1, 1, 4, 0, 1, 2}));
  const TopologyReport t = meshTopology(r);
  EXPECT_EQ(t.degenerate_triangles, 1u);
  EXPECT_EQ(t.duplicate_triangles, 1u);
  std::filesystem::remove(path);
}

TEST(MeshFile, FaceBeyondTheVerticesIsAnError) {
  const std::string path = tmpPath("bad.obj");
  {
    std::ofstream o(path);
    o << "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\nf 1 2 9\n";
  }
  EXPECT_THROW(readMeshFile(path), InputError);
  std::filesystem::remove(path);
}
