// The sparse voxeliser (voxeliseMeshSparse) against the dense one on the same grid: every voxel
// of the grid reads the dense signed distance bit for bit, the active voxels are exactly the
// dense band, and the counters of the band agree. Meshes with the defects real data has: holes
// (winding and parity signs), duplicate faces, a non-manifold fin, a mesh cut by the grid border,
// an axis-aligned cube whose faces lie on voxel planes.
#include <gtest/gtest.h>
#include <tbb/global_control.h>

#include <cstring>

#include "bench/holed_sphere.h"
#include "core/error.h"
#include "core/sparse_volume_vdb.h"
#include "metrics/defect_meshes.h"
#include "voxelise/polyhedra.h"
#include "voxelise/voxelise.h"

using namespace voxlab;
using namespace voxlab::voxelise;

namespace {

uint32_t bits(float v) {
  uint32_t b;
  std::memcpy(&b, &v, 4);
  return b;
}

/// Sparse and dense voxelisations of `m` with options `o` agree on every voxel; returns the
/// sparse stats.
VoxeliseStats expectSparseEqualsDense(const Mesh& m, const VoxeliseOptions& o) {
  const VoxeliseResult dense = voxeliseMesh(m, o);
  VoxeliseStats st;
  const SparseVolume sv = voxeliseMeshSparse(m, o, st);
  const auto grid = floatGrid(sv);
  EXPECT_TRUE(grid);
  if (!grid) return st;
  const auto acc = grid->getConstAccessor();
  size_t wrong_value = 0, wrong_active = 0, active = 0;
  for (int64_t k = 0; k < o.dims[2]; ++k)
    for (int64_t j = 0; j < o.dims[1]; ++j)
      for (int64_t i = 0; i < o.dims[0]; ++i) {
        const openvdb::Coord c{int(i), int(j), int(k)};
        const float want = dense.sdf.at(i, j, k);
        const float got = acc.getValue(c);
        if (bits(want) != bits(got) && wrong_value++ < 5)
          ADD_FAILURE() << "voxel (" << i << ", " << j << ", " << k << "): dense " << want << ", sparse " << got;
        const bool band = dense.band.at(i, j, k) != 0;
        active += acc.isValueOn(c);
        if (band != acc.isValueOn(c) && wrong_active++ < 5)
          ADD_FAILURE() << "voxel (" << i << ", " << j << ", " << k << "): dense band " << band;
      }
  EXPECT_EQ(wrong_value, 0u);
  EXPECT_EQ(wrong_active, 0u);
  EXPECT_EQ(uint64_t(sv.activeVoxels()), active);
  EXPECT_EQ(st.band_voxels, dense.stats.band_voxels);
  EXPECT_EQ(st.on_voxels, dense.stats.on_voxels);
  EXPECT_EQ(st.inside_voxels, dense.stats.inside_voxels);
  EXPECT_EQ(st.fallback_voxels, dense.stats.fallback_voxels);
  EXPECT_EQ(st.voxels, dense.stats.voxels);
  EXPECT_EQ(st.sparse_leaves, uint64_t(sv.leafNodes()));
  return st;
}

void bothSigns(const Mesh& m, VoxeliseOptions o) {
  for (SignRule sign : {SignRule::Winding, SignRule::Parity}) {
    SCOPED_TRACE(sign == SignRule::Winding ? "winding" : "parity");
    o.sign = sign;
    expectSparseEqualsDense(m, o);
  }
}

Mesh holed(int holes) {
  bench::HoledSphereOptions ho;
  ho.n = 12;
  ho.patch_holes = holes;
  ho.single_holes = 3 * holes;
  return bench::holedSphere(ho);
}

/// The bumpy sphere without holes, cut open above z = cut * radius: a deep bowl whose opening's
/// |w| = 1/2 surface bulges away from the cap, far from every triangle.
Mesh bowl(double cut) {
  bench::HoledSphereOptions ho;
  ho.n = 12;
  ho.patch_holes = 0;
  ho.single_holes = 0;
  ho.base_opening = false;
  const Mesh s = bench::holedSphere(ho);
  double r = 0;
  for (size_t v = 0; v < s.numVertices(); ++v) r = std::max(r, length(s.vertex(uint32_t(v))));
  Mesh m = s;
  m.triangles.clear();
  for (size_t f = 0; f < s.numTriangles(); ++f) {
    const Vec3 c =
        (s.vertex(s.triangles[3 * f]) + s.vertex(s.triangles[3 * f + 1]) + s.vertex(s.triangles[3 * f + 2])) / 3.0;
    if (c.z < cut * r) m.addTriangle(s.triangles[3 * f], s.triangles[3 * f + 1], s.triangles[3 * f + 2]);
  }
  return m;
}

}  // namespace

TEST(SparseVoxelise, DeepBowlEqualsDense) {
  for (double cut : {0.6, 0.2}) {
    const Mesh m = bowl(cut);
    VoxeliseOptions o;
    cubicGridForMesh(m, 48, 3, o);
    bothSigns(m, o);
  }
}

TEST(SparseVoxelise, ClosedMeshEqualsDenseEitherInsideSign) {
  const Mesh m = polyhedron("icosahedron", 10.0, {0.3, -0.2, 0.1});
  VoxeliseOptions o;
  cubicGridForMesh(m, 37, 3, o);
  bothSigns(m, o);
  o.inside_positive = false;
  bothSigns(m, o);
}

TEST(SparseVoxelise, OpenMeshWithHolesEqualsDense) {
  const Mesh m = holed(8);
  VoxeliseOptions o;
  cubicGridForMesh(m, 40, 2, o);
  const VoxeliseStats st = expectSparseEqualsDense(m, o);  // winding: the caps decide near holes
  EXPECT_GT(st.exact_winding_voxels, 0u);
  EXPECT_GT(st.boundary_edges, 0u);
  o.sign = SignRule::Parity;  // parity: the +x shadows of the hole rims change states far away
  expectSparseEqualsDense(m, o);
}

TEST(SparseVoxelise, DuplicateFacesAndNonManifoldFinEqualDense) {
  Mesh m = testmesh::tetrahedronWithDuplicates();
  VoxeliseOptions o;
  cubicGridForMesh(m, 24, 3, o);
  bothSigns(m, o);
  m = testmesh::fourTrianglesOnOneEdge();
  cubicGridForMesh(m, 24, 3, o);
  bothSigns(m, o);
}

TEST(SparseVoxelise, CubeOnVoxelPlanesAndTwoCubesOnAnEdgeEqualDense) {
  const Mesh m = testmesh::twoCubesSharingAnEdge();
  VoxeliseOptions o;
  o.dims = {21, 21, 11};
  o.spacing = {0.125, 0.125, 0.125};
  o.origin = {-0.25, -0.25, -0.125};  // faces at 0, 1, 2 fall on voxel planes
  bothSigns(m, o);
}

TEST(SparseVoxelise, MeshCutByTheGridBorderEqualsDense) {
  const Mesh m = polyhedron("dodecahedron", 10.0);
  VoxeliseOptions o;
  o.dims = {30, 19, 23};
  o.spacing = {0.5, 0.5, 0.5};
  o.origin = {-4, -9.5, -3};  // inside voxels on five faces of the grid
  bothSigns(m, o);
}

TEST(SparseVoxelise, SameGridAndCountersForAnyThreadCount) {
  const Mesh m = holed(5);
  VoxeliseOptions o;
  cubicGridForMesh(m, 33, 2, o);
  VoxeliseStats s1, s2;
  std::vector<float> v1, v2;
  for (size_t threads : {size_t(1), size_t(2)}) {
    tbb::global_control gc(tbb::global_control::max_allowed_parallelism, threads);
    VoxeliseStats& st = threads == 1 ? s1 : s2;
    const SparseVolume sv = voxeliseMeshSparse(m, o, st);
    auto& v = threads == 1 ? v1 : v2;
    for (auto it = floatGrid(sv)->cbeginValueOn(); it; ++it) v.push_back(*it);
  }
  EXPECT_EQ(v1, v2);
  EXPECT_EQ(s1.distance_computations, s2.distance_computations);
  EXPECT_EQ(s1.crossings, s2.crossings);
  EXPECT_EQ(s1.exact_winding_voxels, s2.exact_winding_voxels);
  EXPECT_EQ(s1.sparse_blocks, s2.sparse_blocks);
}

TEST(SparseVoxelise, RefusesOtherBandModes) {
  const Mesh m = polyhedron("cube", 1.0);
  VoxeliseOptions o;
  cubicGridForMesh(m, 16, 2, o);
  o.band = BandMode::Dense;
  VoxeliseStats st;
  EXPECT_THROW(voxeliseMeshSparse(m, o, st), InputError);
}
