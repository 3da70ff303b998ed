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

// configs/examples/cutting.yaml (embedded data): one intersection buffer of two thresholds, and
// every cut image extracted from a buffer equals the full re-render with the same planes.
TEST(DsrExamples, CuttingExampleExtractsExactlyTheReRender) {
  const auto t = runQuick("configs/examples/cutting.yaml", "cutting");
  ASSERT_EQ(t.rows.size(), 3u);
  for (size_t i = 0; i < t.rows.size(); ++i) {
    ASSERT_EQ(t.cell(i, "status"), "ok") << t.cell(i, "message");
    EXPECT_EQ(num(t, i, "same.max_error"), 0);
    EXPECT_GT(num(t, i, "buffer.entries"), num(t, i, "buffer.hit_pixels"));  // two nested surfaces
    EXPECT_EQ(num(t, i, "buffer.buffer_bytes"), 4 * (256 * 256 + 1) + 16 * num(t, i, "buffer.entries"));
  }
}
