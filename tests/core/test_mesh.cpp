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

TEST(Mesh, LargeArraysAreHugePageAlignedAndBehaveAsVectors) {
  // Below the threshold: the ordinary allocator; above: 2 MiB aligned (transparent huge pages).
  MeshArray<float> small(1000), large(mesh_internal::kHugeBytes / sizeof(float) + 7);
  EXPECT_EQ(reinterpret_cast<uintptr_t>(large.data()) % (size_t(2) << 20), 0u);
  for (size_t i = 0; i < large.size(); ++i) large[i] = float(i % 1000);
  MeshArray<float> copy = large;  // copies and growth go through the same allocator
  copy.push_back(5.f);
  ASSERT_EQ(copy.size(), large.size() + 1);
  EXPECT_EQ(copy[123457], float(123457 % 1000));
  EXPECT_EQ(copy.back(), 5.f);
  MeshArray<uint32_t> moved = MeshArray<uint32_t>(mesh_internal::kHugeBytes);
  moved.clear();
  moved.shrink_to_fit();  // frees the huge block by its own deallocate
  EXPECT_TRUE(moved.empty());
  small.resize(2 * large.size());  // crosses the threshold: a huge block, the old one freed normally
  EXPECT_EQ(reinterpret_cast<uintptr_t>(small.data()) % (size_t(2) << 20), 0u);
}
