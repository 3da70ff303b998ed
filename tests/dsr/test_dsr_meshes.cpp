// DSR on voxelised real meshes against Embree on the mesh (configs/thesis/dsr_meshes.yaml, quick):
// DSR's hits are closer to the mesh's than the 26-neighbour voxel method's, with no more false hits.
#include <gtest/gtest.h>

#include <filesystem>

#include "driver/config_test_util.h"

using namespace voxlab::testutil;

TEST(DsrMeshes, DsrOnVoxelisedMeshesBeatsTheVoxelMethodAgainstEmbree) {
  if (!std::filesystem::is_directory(std::string(VOXLAB_SHARED_DATA) + "/meshes"))
    GTEST_SKIP() << "../shared/data/meshes not found: skipping DSR on voxelised meshes";
  const auto t = runQuick("configs/thesis/dsr_meshes.yaml", "dsr_meshes");
  ASSERT_EQ(t.rows.size(), 4u);
  for (size_t i = 0; i < t.rows.size(); ++i) {
    SCOPED_TRACE(t.cell(i, "dataset"));
    ASSERT_EQ(t.cell(i, "status"), "ok") << t.cell(i, "message");
    EXPECT_GT(num(t, i, "err_dsr.compared"), 200);  // 96 x 96 pixels in the quick variant
    EXPECT_LT(num(t, i, "err_dsr.depth_mean_voxels"), num(t, i, "err_g26.depth_mean_voxels"));
    EXPECT_LT(num(t, i, "err_dsrx.depth_mean_voxels"), num(t, i, "err_g26.depth_mean_voxels"));
    EXPECT_LE(num(t, i, "err_dsr.false_hits"), num(t, i, "err_g26.false_hits"));
  }
}
