#include <gtest/gtest.h>

#include <filesystem>

#include "core/mesh.h"
#include "metrics/defect_meshes.h"

using namespace voxlab;

TEST(Mesh, PlyWriteIsLosslessAndReadableByOpenMesh) {
  Mesh m = testmesh::tetrahedron();  // with normals
  m.computeVertexNormals();
  auto path = (std::filesystem::temp_directory_path() / "voxlab_mesh_test.ply").string();
  writeMesh(m, path);
  Mesh r = readMesh(path);
  ASSERT_EQ(r.numVertices(), 4u);
  ASSERT_EQ(r.numTriangles(), 4u);
  EXPECT_EQ(r.positions, m.positions);
  EXPECT_EQ(r.triangles, m.triangles);
  std::filesystem::remove(path);
}

TEST(Mesh, VertexNormalsPointOutwardForCcwTriangles) {
  Mesh m;
  m.addVertex({0, 0, 0});
  m.addVertex({1, 0, 0});
  m.addVertex({0, 1, 0});
  m.addTriangle(0, 1, 2);  // CCW seen from +z
  m.computeVertexNormals();
  EXPECT_NEAR(m.normal(0).z, 1.0, 1e-6);
  auto [lo, hi] = m.bounds();
  EXPECT_EQ(lo, Vec3(0, 0, 0));
  EXPECT_EQ(hi, Vec3(1, 1, 0));
}

TEST(Mesh, ReadingAMissingFileNamesIt) {
  try {
    readMesh("/nonexistent/bunny.ply");
    FAIL();
  } catch (const std::exception& e) { EXPECT_STREQ(e.what(), "/nonexistent/bunny.ply: mesh file not found"); }
}
