// The scan-like open test mesh (experiments/bench/holed_sphere.h) and the winding-number signs of
// the voxeliser on it: without holes the sphere is closed (shared edges welded), with its many
// holes every voxel's state equals the exact sum of solid angles (neither the row walk nor the
// block-by-block decision changes a byte).
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>

#include "bench/holed_sphere.h"
#include "voxelise/vox_test_util.h"
#include "voxelise/voxelise.h"
#include "voxelise/winding.h"

using namespace voxlab;
using namespace voxlab::voxelise;

TEST(HoledSphere, ClosedWithoutHolesAndOpenWithThem) {
  bench::HoledSphereOptions o;
  o.n = 10;
  o.patch_holes = 0;
  o.single_holes = 0;
  o.base_opening = false;
  const Mesh closed = bench::holedSphere(o);
  EXPECT_EQ(closed.numTriangles(), 2000u);
  EXPECT_EQ(closed.numVertices(), 10u * 10u * 10u + 2u);  // 10 n^2 + 2 on a subdivided icosahedron
  EXPECT_EQ(makeBoundaryCaps(closed).boundary_edges, 0u);
  o.patch_holes = 6;
  o.single_holes = 20;
  o.base_opening = true;
  const Mesh open = bench::holedSphere(o);
  EXPECT_LT(open.numTriangles(), 2000u);
  const BoundaryCaps caps = makeBoundaryCaps(open);
  EXPECT_GT(caps.boundary_edges, 60u);
  EXPECT_GE(caps.components.size(), 10u);  // the opening, patches and single drop-outs (some merge)
}

TEST(HoledSphere, WindingSignsEqualTheExactSumOnAGrid) {
  bench::HoledSphereOptions ho;
  ho.n = 12;
  ho.patch_holes = 8;
  ho.single_holes = 25;
  const Mesh m = bench::holedSphere(ho);
  VoxeliseOptions o;
  cubicGridForMesh(m, 22, 2, o);
  testutil::expectWalkChangesNothing(m, o);
  VoxeliseResult walk;  // the default: blocks
  testutil::expectBlocksChangeNothing(m, o, &walk);
  ASSERT_EQ(walk.state.size(), size_t(22 * 22 * 22));
  size_t checked = 0, errors = 0, inside = 0;
  for (int64_t k = 0; k < 22; ++k)
    for (int64_t j = 0; j < 22; ++j)
      for (int64_t i = 0; i < 22; ++i) {
        if (walk.state.at(i, j, k) == 1) continue;  // on the surface
        const double w = windingNumberBrute(m, walk.sdf.indexToWorld(Vec3(double(i), double(j), double(k))));
        if (std::fabs(std::fabs(w) - 0.5) < 1e-9) continue;
        ++checked;
        inside += std::fabs(w) >= 0.5;
        errors += (walk.state.at(i, j, k) == 2) != (std::fabs(w) >= 0.5);
      }
  EXPECT_EQ(errors, 0u) << "of " << checked;
  EXPECT_GT(inside, 1000u);
  EXPECT_GT(checked, 10000u);
}

namespace {

/// Blocks against the exact evaluation on the grid (n^3 around the mesh): identical states, and
/// fewer evaluations than the reference (expectBlocksChangeNothing); some blocks of more than one
/// voxel must be decided at once (on these small grids mostly of edge 2 and 4: a hole every few
/// voxels leaves few whole 8^3 tiles clear of the caps).
void expectBlocksExact(const Mesh& m, int64_t n) {
  VoxeliseOptions o;
  cubicGridForMesh(m, n, 2, o);
  VoxeliseResult r;
  testutil::expectBlocksChangeNothing(m, o, &r);
  const auto& a = r.stats.winding_blocks_accepted;
  EXPECT_GT(a[0] + a[1] + a[2], 0u);
  EXPECT_GT(r.stats.winding_block_voxels, 0u);
  // Tiles are decided independently: one thread gives the same states and counters as many.
  o.method = DistanceMethod::Exact;
  o.candidates = Candidates::Binned;
  const VoxeliseResult one = testutil::voxeliseWithThreads(m, o, 1);
  EXPECT_EQ(std::memcmp(one.state.data(), r.state.data(), r.state.size()), 0);
  EXPECT_EQ(one.stats.exact_winding_voxels, r.stats.exact_winding_voxels);
  EXPECT_EQ(one.stats.winding_block_evaluations, r.stats.winding_block_evaluations);
  EXPECT_EQ(one.stats.winding_blocks_accepted, a);
}

bench::HoledSphereOptions holes(int n, int patches, int singles, uint64_t seed) {
  bench::HoledSphereOptions ho;
  ho.n = n;
  ho.patch_holes = patches;
  ho.single_holes = singles;
  ho.seed = seed;
  return ho;
}

}  // namespace

TEST(HoledSphere, BlocksDecideLikeTheExactEvaluationForManyHoleLayouts) {
  expectBlocksExact(bench::holedSphere(holes(12, 0, 0, 1)), 40);    // the base opening alone
  expectBlocksExact(bench::holedSphere(holes(12, 3, 0, 2)), 40);    // a few components
  expectBlocksExact(bench::holedSphere(holes(16, 20, 60, 3)), 48);  // many, some merged
  bench::HoledSphereOptions no_base = holes(14, 12, 30, 4);
  no_base.base_opening = false;  // small holes only
  expectBlocksExact(bench::holedSphere(no_base), 44);
}

TEST(HoledSphere, BlocksDecideLikeTheExactEvaluationOnDefectiveMeshes) {
  const Mesh base = bench::holedSphere(holes(12, 6, 20, 5));
  // Duplicate faces and a non-manifold fin: three triangles hanging off edges of the sphere.
  Mesh defect = base;
  for (size_t f = 0; f < 300; f += 7)
    defect.triangles.insert(defect.triangles.end(), base.triangles.begin() + long(3 * f),
                            base.triangles.begin() + long(3 * f + 3));
  for (size_t f = 400; f < 403; ++f) {
    const uint32_t a = base.triangles[3 * f], b = base.triangles[3 * f + 1];
    const uint32_t tip = uint32_t(defect.numVertices());
    defect.addVertex((defect.vertex(a) + defect.vertex(b)) * 0.5 * 1.3);
    defect.addTriangle(a, b, tip);
  }
  expectBlocksExact(defect, 40);
  // Every face twice: each rim edge has multiplicity 2 and the winding number doubles.
  Mesh twice = base;
  twice.triangles.insert(twice.triangles.end(), base.triangles.begin(), base.triangles.end());
  const BoundaryCaps caps = makeBoundaryCaps(twice);
  ASSERT_FALSE(caps.components.empty());
  for (const auto& c : caps.components) EXPECT_EQ(c.multiplicity, 2);
  expectBlocksExact(twice, 40);
}
