// meshTopology on hand-made meshes: closed, open, non-manifold, misoriented, degenerate.
#include <gtest/gtest.h>

#include "core/error.h"
#include "metrics/defect_meshes.h"
#include "metrics/mesh_topology.h"

using namespace voxlab;

// What this file takes from the metrics (voxlab::metrics).
using voxlab::metrics::meshTopology;
using voxlab::metrics::TopologyReport;

using testmesh::tetrahedron;

TEST(MeshTopology, TetrahedronIsClosedWithEulerTwo) {
  const TopologyReport r = meshTopology(tetrahedron());
  EXPECT_EQ(r.vertices, 4u);
  EXPECT_EQ(r.edges, 6u);
  EXPECT_EQ(r.triangles, 4u);
  EXPECT_EQ(r.euler, 2);
  EXPECT_EQ(r.boundary_edges, 0u);
  EXPECT_EQ(r.nonmanifold_edges, 0u);
  EXPECT_EQ(r.inconsistent_edges, 0u);
  EXPECT_EQ(r.nonmanifold_vertices, 0u);
  EXPECT_EQ(r.components, 1u);
  EXPECT_EQ(r.degenerate_triangles, 0u);
  EXPECT_EQ(r.zero_area_triangles, 0u);
  EXPECT_EQ(r.duplicate_triangles, 0u);
  EXPECT_TRUE(r.watertight);
  EXPECT_TRUE(r.manifold);
  EXPECT_TRUE(r.oriented);
}

TEST(MeshTopology, OpenSquareHasFourBoundaryEdges) {
  Mesh m;
  m.addVertex({0, 0, 0});
  m.addVertex({1, 0, 0});
  m.addVertex({1, 1, 0});
  m.addVertex({0, 1, 0});
  m.addVertex({5, 5, 5});  // unreferenced: not counted
  m.addTriangle(0, 1, 2);
  m.addTriangle(0, 2, 3);
  const TopologyReport r = meshTopology(m);
  EXPECT_EQ(r.vertices, 4u);
  EXPECT_EQ(r.edges, 5u);
  EXPECT_EQ(r.boundary_edges, 4u);
  EXPECT_EQ(r.euler, 1);
  EXPECT_EQ(r.components, 1u);
  EXPECT_FALSE(r.watertight);
  EXPECT_TRUE(r.manifold);
  EXPECT_TRUE(r.oriented);
}

TEST(MeshTopology, ThreeTrianglesOnOneEdgeAreNonManifold) {
  Mesh m;
  m.addVertex({0, 0, 0});
  m.addVertex({1, 0, 0});
  m.addVertex({0, 1, 0});
  m.addVertex({0, -1, 0});
  m.addVertex({0, 0, 1});
  m.addTriangle(0, 1, 2);
  m.addTriangle(1, 0, 3);
  m.addTriangle(0, 1, 4);
  const TopologyReport r = meshTopology(m);
  EXPECT_EQ(r.nonmanifold_edges, 1u);
  EXPECT_EQ(r.boundary_edges, 6u);
  EXPECT_EQ(r.edges, 7u);
  EXPECT_EQ(r.euler, 5 - 7 + 3);
  EXPECT_FALSE(r.manifold);
  EXPECT_FALSE(r.watertight);
  EXPECT_TRUE(r.oriented);  // inconsistency is only judged on two-triangle edges
}

TEST(MeshTopology, FlippedTriangleIsInconsistent) {
  Mesh m = tetrahedron();
  std::swap(m.triangles[10], m.triangles[11]);  // reverse the last triangle
  const TopologyReport r = meshTopology(m);
  EXPECT_EQ(r.inconsistent_edges, 3u);
  EXPECT_FALSE(r.oriented);
  EXPECT_TRUE(r.watertight);
  EXPECT_TRUE(r.manifold);
  EXPECT_EQ(r.euler, 2);
}

TEST(MeshTopology, BowTieComponentsDegenerateAndDuplicates) {
  Mesh m;
  for (int i = 0; i < 8; ++i) m.addVertex({double(i), double(i * i % 5), 0});
  m.addVertex({10, 10, 10});  // unreferenced
  m.addTriangle(0, 1, 2);
  m.addTriangle(0, 3, 4);  // shares only vertex 0 with the first: a bow-tie
  m.addTriangle(5, 6, 7);  // separate component
  m.addTriangle(5, 5, 6);  // degenerate: ignored apart from the count
  m.addTriangle(7, 6, 5);  // same vertex set as (5, 6, 7)
  const TopologyReport r = meshTopology(m);
  EXPECT_EQ(r.triangles, 5u);
  EXPECT_EQ(r.degenerate_triangles, 1u);
  EXPECT_EQ(r.duplicate_triangles, 1u);
  EXPECT_EQ(r.vertices, 8u);
  EXPECT_EQ(r.components, 2u);  // vertex sharing joins the bow-tie
  EXPECT_EQ(r.nonmanifold_vertices, 1u);
  EXPECT_FALSE(r.manifold);
  EXPECT_EQ(r.euler, 8 - 9 + 3);  // F counts the repeated face once

  Mesh z;
  z.addVertex({0, 0, 0});
  z.addVertex({1, 1, 1});
  z.addVertex({2, 2, 2});
  z.addTriangle(0, 1, 2);
  EXPECT_EQ(meshTopology(z).zero_area_triangles, 1u);
  EXPECT_EQ(meshTopology(Mesh{}).components, 0u);
  EXPECT_FALSE(meshTopology(Mesh{}).watertight);

  z.addTriangle(0, 1, 3);
  EXPECT_THROW(meshTopology(z), InputError);
}

// --- meshes with real-world defects (counts derived in defect_meshes.h) ----------------------

TEST(MeshTopology, TwoCubesSharingAnEdge) {
  const TopologyReport r = meshTopology(testmesh::twoCubesSharingAnEdge());
  EXPECT_EQ(r.vertices, 14u);
  EXPECT_EQ(r.triangles, 24u);
  EXPECT_EQ(r.edges, 35u);
  EXPECT_EQ(r.boundary_edges, 0u);
  EXPECT_EQ(r.nonmanifold_edges, 1u);
  EXPECT_EQ(r.nonmanifold_vertices, 2u);  // the ends of the shared edge
  EXPECT_EQ(r.inconsistent_edges, 0u);
  EXPECT_EQ(r.components, 1u);
  EXPECT_EQ(r.euler, 14 - 35 + 24);
  EXPECT_FALSE(r.watertight);
  EXPECT_FALSE(r.manifold);
}

TEST(MeshTopology, FourTrianglesOnOneEdge) {
  const TopologyReport r = meshTopology(testmesh::fourTrianglesOnOneEdge());
  EXPECT_EQ(r.vertices, 6u);
  EXPECT_EQ(r.edges, 9u);
  EXPECT_EQ(r.boundary_edges, 8u);
  EXPECT_EQ(r.nonmanifold_edges, 1u);
  EXPECT_EQ(r.nonmanifold_vertices, 2u);
  EXPECT_FALSE(r.manifold);
}

TEST(MeshTopology, BowTieVertex) {
  const TopologyReport r = meshTopology(testmesh::bowTie());
  EXPECT_EQ(r.vertices, 5u);
  EXPECT_EQ(r.edges, 6u);
  EXPECT_EQ(r.boundary_edges, 6u);
  EXPECT_EQ(r.nonmanifold_edges, 0u);
  EXPECT_EQ(r.nonmanifold_vertices, 1u);
  EXPECT_EQ(r.components, 1u);
  EXPECT_FALSE(r.manifold);
}

TEST(MeshTopology, DuplicatedFacesAreCountedOnceInEdgesAndReported) {
  const TopologyReport r = meshTopology(testmesh::tetrahedronWithDuplicates());
  EXPECT_EQ(r.triangles, 6u);
  EXPECT_EQ(r.duplicate_triangles, 2u);
  EXPECT_EQ(r.edges, 6u);
  EXPECT_EQ(r.nonmanifold_edges, 0u);  // a repeated face is a duplicate, not a third sheet
  EXPECT_EQ(r.nonmanifold_vertices, 0u);
  EXPECT_EQ(r.boundary_edges, 0u);
  EXPECT_EQ(r.inconsistent_edges, 0u);
  EXPECT_EQ(r.euler, 2);
  EXPECT_FALSE(r.watertight);  // winding numbers count the repeated faces twice
  EXPECT_FALSE(r.manifold);
}
