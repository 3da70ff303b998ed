// The scan-like open test mesh (experiments/bench/holed_sphere.h) and the winding-number signs of
// the voxeliser on it: without holes the sphere is closed (shared edges welded), with its many
// holes every voxel's state equals the exact sum of solid angles (the row walk changes no byte).
#include <gtest/gtest.h>

#include <cmath>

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
  VoxeliseResult walk;
  testutil::expectWalkChangesNothing(m, o, &walk);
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
