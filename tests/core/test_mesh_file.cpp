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

// What this file takes from the metrics (voxlab::metrics).
using voxlab::metrics::meshTopology;
using voxlab::metrics::TopologyReport;

namespace {

std::string tmpPath(const std::string& name) {
  return (std::filesystem::temp_directory_path() / ("voxlab_mesh_file_" + name)).string();
}

void writeOff(const Mesh& m, const std::string& path) {
  std::ofstream o(path);
  o << "OFF\n" << m.numVertices() << " " << m.numTriangles() << " 0\n";
  for (size_t v = 0; v < m.numVertices(); ++v)
    o << m.positions[3 * v] << " " << m.positions[3 * v + 1] << " " << m.positions[3 * v + 2] << "\n";
  for (size_t t = 0; t < m.numTriangles(); ++t)
    o << "3 " << m.triangles[3 * t] << " " << m.triangles[3 * t + 1] << " " << m.triangles[3 * t + 2] << "\n";
}

void writeObj(const Mesh& m, const std::string& path) {
  std::ofstream o(path);
  for (size_t v = 0; v < m.numVertices(); ++v)
    o << "v " << m.positions[3 * v] << " " << m.positions[3 * v + 1] << " " << m.positions[3 * v + 2] << "\n";
  for (size_t t = 0; t < m.numTriangles(); ++t)
    o << "f " << m.triangles[3 * t] + 1 << " " << m.triangles[3 * t + 1] + 1 << " " << m.triangles[3 * t + 2] + 1
      << "\n";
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

TEST(MeshFile, TwoCubesSharingAnEdgeReadAsStored) { expectReadAsStored(testmesh::twoCubesSharingAnEdge(), "cubes"); }
TEST(MeshFile, FourTrianglesOnOneEdgeReadAsStored) { expectReadAsStored(testmesh::fourTrianglesOnOneEdge(), "hinge"); }
TEST(MeshFile, BowTieReadAsStored) { expectReadAsStored(testmesh::bowTie(), "bowtie"); }
TEST(MeshFile, DuplicatedFacesReadAsStored) { expectReadAsStored(testmesh::tetrahedronWithDuplicates(), "dups"); }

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
  EXPECT_EQ(r.triangles, (MeshArray<uint32_t>{0, 1, 2, 0, 2, 3, 1, 1, 4, 0, 1, 2}));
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

namespace {

std::string writeText(const std::string& name, const std::string& text) {
  const std::string path = tmpPath(name);
  std::ofstream(path, std::ios::binary) << text;
  return path;
}

/// The InputError message of reading `text` as a mesh file named `name`.
std::string readError(const std::string& name, const std::string& text) {
  const std::string path = writeText(name, text);
  try {
    readMeshFile(path);
  } catch (const InputError& e) {
    std::filesystem::remove(path);
    return e.what();
  }
  std::filesystem::remove(path);
  return "(read without error)";
}

const char* kPlyHead =
    "ply\nformat ascii 1.0\nelement vertex 4\nproperty float x\nproperty float y\nproperty float z\n"
    "element face 2\nproperty list uchar int vertex_indices\nend_header\n";

}  // namespace

// Text PLY goes through our own parser: it must give what OpenMesh's parser gives on the real
// scan (extra vertex properties, faces of one list) to the last bit of every coordinate.
namespace {

/// readMeshFile against OpenMesh's parse of the same file: the same counts, triangles and
/// coordinates to the last bit (both round each text number once, to float). Returns our counts.
MeshFileCounts expectAsOpenMeshReads(const std::string& path) {
  SCOPED_TRACE(path);
  MeshFileCounts ours, theirs;
  const Mesh a = readMeshFile(path, &ours);
  const Mesh b = mesh_file_internal::readThroughOpenMesh(path, int64_t(std::filesystem::file_size(path)), theirs);
  EXPECT_EQ(ours.vertices, theirs.vertices);
  EXPECT_EQ(ours.faces, theirs.faces);
  EXPECT_EQ(ours.triangles, theirs.triangles);
  EXPECT_EQ(a.triangles, b.triangles);
  EXPECT_EQ(a.positions, b.positions);
  return ours;
}

}  // namespace

TEST(MeshFile, TextPlyParserMatchesOpenMeshOnTheBunny) {
  const std::string path = std::string(VOXLAB_SHARED_DATA) + "/meshes/bunny.ply";
  if (!std::filesystem::exists(path)) GTEST_SKIP() << path << " absent (shared data not installed)";
  const MeshFileCounts ours = expectAsOpenMeshReads(path);
  EXPECT_EQ(ours.vertices, 35947u);
  EXPECT_EQ(ours.faces, 69451u);
}

TEST(MeshFile, TextPlySkipsOtherPropertiesAndElements) {
  // Properties before, between and after x, y, z; a list before the face indices; an element
  // the reader does not use; CRLF line ends; a polygon fanned from its first vertex.
  const std::string path = writeText(
      "extra.ply",
      "ply\r\nformat ascii 1.0\r\ncomment made by hand\r\nelement vertex 4\r\nproperty uchar red\r\n"
      "property float x\r\nproperty double y\r\nproperty list uchar float uv\r\nproperty float z\r\n"
      "element face 2\r\nproperty int flags\r\nproperty list uchar int vertex_indices\r\nproperty float quality\r\n"
      "element edge 1\r\nproperty int vertex1\r\nproperty int vertex2\r\nend_header\r\n"
      "255 0 0 2 0.5 0.5 0\r\n1 1 0 0 0\r\n2 1 1 1 7 +1\r\n3 0 1 2 1 2 -0.0\r\n"
      "0 4 0 1 2 3 0.25\r\n1 3 0 2 1 1e-3\r\n0 1\r\n");
  MeshFileCounts c;
  const Mesh m = readMeshFile(path, &c);
  EXPECT_EQ(c.vertices, 4u);
  EXPECT_EQ(c.faces, 2u);
  EXPECT_EQ(c.triangles, 3u);
  EXPECT_EQ(m.triangles, (MeshArray<uint32_t>{0, 1, 2, 0, 2, 3, 0, 2, 1}));
  EXPECT_EQ(m.positions, (MeshArray<float>{0, 0, 0, 1, 0, 0, 1, 1, 1, 0, 1, -0.0f}));
  std::filesystem::remove(path);
}

// Every way the body can disagree with its header is an error naming the line and the element.
TEST(MeshFile, TextPlyBodyThatDisagreesWithItsHeaderIsRefused) {
  const std::string head = kPlyHead;
  const std::string verts = "0 0 0\n1 0 0\n0 1 0\n0 0 1\n";
  // A shifted body: a coordinate lands where a face's count is read (the fuzzer's find, which
  // OpenMesh's stream reader followed until memory ran out).
  EXPECT_NE(readError("shift.ply", head + "0 0 0\n1 0 0\n0 1 0\n0 0 1 0.5\n3 0 1 2\n3 0 2 3\n")
                .find(":13: face 0 property 'vertex_indices': '0.5' is not a whole number"),
            std::string::npos);
  EXPECT_NE(readError("count.ply", head + verts + "3 0 1 2\n200 0 2 3\n").find(":15: the file ends before face 1"),
            std::string::npos);
  EXPECT_NE(readError("index.ply", head + verts + "3 0 1 2\n3 0 2 9\n")
                .find("face 1 refers to vertex 9, but the file has 4 vertices (0..3)"),
            std::string::npos);
  EXPECT_NE(readError("neg.ply", head + verts + "3 0 1 2\n3 0 -2 3\n").find("refers to vertex -2"), std::string::npos);
  EXPECT_NE(readError("word.ply", head + "0 0 0\n1 zero 0\n0 1 0\n0 0 1\n3 0 1 2\n3 0 2 3\n")
                .find(":11: vertex 1 property 'y': 'zero' is not a number"),
            std::string::npos);
  EXPECT_NE(readError("nan.ply", head + "0 0 0\n1 nan 0\n0 1 0\n0 0 1\n3 0 1 2\n3 0 2 3\n")
                .find(":11: vertex 1 is (1, nan, 0), expected finite coordinates"),
            std::string::npos);
  EXPECT_NE(
      readError("left.ply", head + verts + "3 0 1 2\n3 0 2 3\n3 1 2 3\n").find(":16: numbers follow the last element"),
      std::string::npos);
  EXPECT_NE(readError("short.ply", head + "0 0 0\n1 0 0\n").find("the file ends before vertex 2"), std::string::npos);
  EXPECT_NE(readError("noxyz.ply", "ply\nformat ascii 1.0\nelement vertex 1\nproperty float x\nend_header\n0\n")
                .find("no scalar x, y and z"),
            std::string::npos);
}

// OBJ goes through our own parser: on the shared OBJ meshes it must give what OpenMesh's parser
// gives, to the last bit of every coordinate.
TEST(MeshFile, ObjParserMatchesOpenMeshOnTheSharedMeshes) {
  for (const char* name : {"teapot.obj", "bunny_lowres.obj"}) {
    const std::string path = std::string(VOXLAB_SHARED_DATA) + "/meshes/" + name;
    if (!std::filesystem::exists(path)) GTEST_SKIP() << path << " absent (shared data not installed)";
    EXPECT_GT(expectAsOpenMeshReads(path).faces, 900u);
  }
}

TEST(MeshFile, ObjFaceFormsRelativeIndicesContinuationsAndOtherStatements) {
  const std::string path = writeText("forms.obj",
                                     "# comment\r\nmtllib a.mtl\no thing\nv 0 0 0\nv +1 0 0 1.0\nvt 0 0\nvn 0 0 1\n"
                                     "v 1 1 0 0.5 0.5 0.5\nv 0 1 0\ng side\ns off\nusemtl m\n"
                                     "f 1/1/1 2/1/1 3//1 4\nf -4 -3 \\\n -2\nl 1 2\n");
  MeshFileCounts c;
  const Mesh r = readMeshFile(path, &c);
  EXPECT_EQ(c.vertices, 4u);
  EXPECT_EQ(c.faces, 2u);
  EXPECT_EQ(c.triangles, 3u);
  EXPECT_EQ(r.triangles, (MeshArray<uint32_t>{0, 1, 2, 0, 2, 3, 0, 1, 2}));
  EXPECT_EQ(r.positions[3], 1.0f);
  std::filesystem::remove(path);
}

TEST(MeshFile, HostileObjIsRefusedOnItsLine) {
  const std::string v3 = "v 0 0 0\nv 1 0 0\nv 0 1 0\n";
  const std::vector<std::pair<std::string, std::string>> cases = {
      {v3 + "f\n", ":4: face 1 lists no vertices"},
      {v3 + "f a b c\n", ":4: face 1: 'a' is not a vertex number"},
      {v3 + "f 1 2 3x\n", ":4: face 1: '3x' is not a vertex number"},
      {v3 + "f 0 1 2\n", ":4: face 1 refers to vertex 0, but 3 vertices are defined before it (1..3, or -1..-3)"},
      {v3 + "f 1 2 4\nv 1 1 1\n", ":4: face 1 refers to vertex 4, but 3 vertices are defined before it"},
      {v3 + "f -4 1 2\n", ":4: face 1 refers to vertex -4"},
      {v3 + "f 1 2 99999999999999999999\n", "is not a vertex number"},
      {"v 0 0\n", ":1: vertex 1 has 2 coordinates, expected 3"},
      {"v 0 0 zero\n", ":1: vertex 1: 'zero' is not a number"},
      {"v 0 0 1e60\n", ":1: vertex 1: '1e60' is beyond float's range"},
      {"v 0 0 nan\n", ":1: vertex 1 is (0, 0, nan), expected finite coordinates"},
      {"v 0 0 -inf\n", ":1: vertex 1 is (0, 0, -inf), expected finite coordinates"},
  };
  for (const auto& [text, expected] : cases) {
    SCOPED_TRACE(text);
    const std::string msg = readError("hostile.obj", text);
    EXPECT_NE(msg.find(expected), std::string::npos) << msg;
  }
}
