// The chapter 4 configs in their CI-sized (--quick) variants: DSR is the most accurate surface
// renderer on the analytic sphere (below a stated depth bound and below every voxel shading
// method), the exact rule is never less accurate than the linear one against the trilinear
// interpolant it renders, and cut extraction equals a full re-render with the same planes.
#include <gtest/gtest.h>

#include <filesystem>
#include <string>

#include "driver/config_test_util.h"

using namespace voxlab::testutil;

namespace {
const char* kVoxelMethods[] = {"depth", "zgc", "zgf", "zgb", "const", "ctx", "g6", "g26", "adapt"};
const char* kNormalMethods[] = {"zgc", "zgf", "zgb", "const", "ctx", "g6", "g26", "adapt"};
}  // namespace

TEST(DsrConfigs, AccuracyDsrBeatsEveryVoxelMethodAndExactIsNeverWorse) {
  const auto t = runQuick("configs/thesis/dsr_accuracy.yaml", "dsr_accuracy");
  ASSERT_EQ(t.rows.size(), 10u);  // 5 fields x 2 views
  int spheres = 0;
  for (size_t i = 0; i < t.rows.size(); ++i) {
    const std::string ds = t.cell(i, "dataset");
    SCOPED_TRACE(ds + " " + t.cell(i, "dsr.view"));
    ASSERT_EQ(t.cell(i, "status"), "ok") << t.cell(i, "message");
    // The exact rule against the exact roots of the trilinear interpolant: float precision, never
    // worse than eq. 4.14, and it never misses a crossing the linear rule finds.
    EXPECT_LT(num(t, i, "tri_dsrx.depth_max_voxels"), 1e-4);
    EXPECT_LE(num(t, i, "tri_dsrx.depth_mean_voxels"), num(t, i, "tri_dsr.depth_mean_voxels") + 1e-6);
    EXPECT_LE(num(t, i, "tri_dsrx.depth_max_voxels"), num(t, i, "tri_dsr.depth_max_voxels") + 1e-6);
    EXPECT_LE(num(t, i, "tri_dsrx.holes"), num(t, i, "tri_dsr.holes"));
    EXPECT_LE(num(t, i, "err_dsrx.holes"), num(t, i, "err_dsr.holes"));
    EXPECT_LE(num(t, i, "err_dsrx.depth_p95_voxels"), num(t, i, "err_dsr.depth_p95_voxels") + 1e-6);
    // Same rays, same traversal; every span the linear rule finds transverse has a root of the
    // cubic, so the exact rule stops in the same cell or earlier.
    EXPECT_LE(num(t, i, "dsrx.cells_visited"), num(t, i, "dsr.cells_visited"));
    EXPECT_GE(num(t, i, "dsrx.hit_pixels"), num(t, i, "dsr.hit_pixels"));
    if (ds != "sphere") continue;
    ++spheres;
    // The analytic sphere: DSR within 0.05 voxel (mean) and 0.25 voxel (max) of the true surface,
    // normals within 0.1 degree (mean); no holes, no false hits.
    for (const char* m : {"dsr", "dsrx"}) {
      SCOPED_TRACE(m);
      const std::string e = std::string("err_") + m;
      EXPECT_LT(num(t, i, e + ".depth_mean_voxels"), 0.05);
      EXPECT_LT(num(t, i, e + ".depth_max_voxels"), 0.25);
      EXPECT_LT(num(t, i, e + ".normal_mean_deg"), 0.1);
      EXPECT_EQ(num(t, i, e + ".holes"), 0);
      EXPECT_EQ(num(t, i, e + ".false_hits"), 0);
      for (const char* v : kVoxelMethods) {
        SCOPED_TRACE(v);
        EXPECT_LT(num(t, i, e + ".depth_mean_voxels"), num(t, i, std::string("err_") + v + ".depth_mean_voxels"));
        EXPECT_LT(num(t, i, e + ".depth_p95_voxels"), num(t, i, std::string("err_") + v + ".depth_p95_voxels"));
      }
      for (const char* v : kNormalMethods) {
        SCOPED_TRACE(v);
        EXPECT_LT(num(t, i, e + ".normal_mean_deg"), num(t, i, std::string("err_") + v + ".normal_mean_deg"));
      }
      // Against Embree on the marching-cubes mesh of the same volume: a few hundredths of a voxel.
      EXPECT_LT(num(t, i, std::string("mesh_") + m + ".depth_mean_voxels"), 0.02);
    }
  }
  EXPECT_EQ(spheres, 2);
}

TEST(CutConfigs, Table41ExtractionEqualsReRenderAndBufferIsAsReported) {
  if (!std::filesystem::is_directory(std::string(VOXLAB_SHARED_DATA) + "/volumes/cthead"))
    GTEST_SKIP() << "../shared/data/volumes not found: skipping Table 4.1 (CThead, MNI152, hydrogen)";
  const auto t = runQuick("configs/thesis/table_4_1.yaml", "table_4_1");
  ASSERT_EQ(t.rows.size(), 12u);  // 3 data sets x 4 plane sets
  for (size_t i = 0; i < t.rows.size(); ++i) {
    SCOPED_TRACE(t.cell(i, "dataset") + " " + t.cell(i, "cut.planes"));
    ASSERT_EQ(t.cell(i, "status"), "ok") << t.cell(i, "message");
    // cut extraction is pixel-identical to dsr.render with the same planes
    EXPECT_EQ(num(t, i, "same.max_error"), 0);
    // buffer memory as reported: 4-byte offsets per pixel (+1) and 16 bytes per intersection
    const double px = num(t, i, "cut.rays");
    EXPECT_EQ(num(t, i, "cut.buffer_bytes"), 4 * (px + 1) + 16 * num(t, i, "cut.entries"));
    EXPECT_EQ(num(t, i, "cut.thesis_buffer_bytes"), 4 * px + 8 * num(t, i, "cut.entries"));
    // one cast keeps every intersection: at least the first-hit pixels of the uncut render
    EXPECT_GE(num(t, i, "cut.entries"), num(t, i, "dsr.hit_pixels"));
    EXPECT_EQ(num(t, i, "cut.hit_pixels"), num(t, i, "dsr.hit_pixels"));
    EXPECT_GT(num(t, i, "mc.mesh_bytes"), 0);
  }
}

TEST(ShadeConfigs, Figures47To412RenderEveryMethodAndDsrIsBestOnTheSphere) {
  if (!std::filesystem::is_directory(std::string(VOXLAB_SHARED_DATA) + "/volumes/cthead"))
    GTEST_SKIP() << "../shared/data/volumes not found: skipping Figures 4.7-4.12 (CThead, hydrogen)";
  const auto t = runQuick("configs/thesis/shading_4_7.yaml", "shading_4_7");
  ASSERT_EQ(t.rows.size(), 3u);
  for (size_t i = 0; i < t.rows.size(); ++i) {
    const std::string ds = t.cell(i, "dataset");
    SCOPED_TRACE(ds);
    ASSERT_EQ(t.cell(i, "status"), "ok") << t.cell(i, "message");
    for (const char* m : {"depth", "grad", "g6", "g26", "dsr"})
      EXPECT_GT(num(t, i, std::string(m) + ".hit_pixels"), 0) << m;
    if (ds != "sphere") continue;
    for (const char* m : {"grad", "g6", "g26"}) {
      EXPECT_LT(num(t, i, "err_dsr.normal_mean_deg"), num(t, i, std::string("err_") + m + ".normal_mean_deg")) << m;
      EXPECT_LT(num(t, i, "err_dsr.depth_mean_voxels"), num(t, i, std::string("err_") + m + ".depth_mean_voxels")) << m;
    }
  }
}

TEST(DsrConfigs, GalleryMirrorsAndTextureAndAnimationFrames) {
  if (!std::filesystem::is_directory(std::string(VOXLAB_SHARED_DATA) + "/volumes"))
    GTEST_SKIP() << "../shared/data/volumes not found: skipping the gallery (hydrogen)";
  const auto g = runQuick("configs/thesis/dsr_gallery.yaml", "dsr_gallery");
  ASSERT_EQ(g.rows.size(), 2u);
  for (size_t i = 0; i < g.rows.size(); ++i) {
    ASSERT_EQ(g.cell(i, "status"), "ok") << g.cell(i, "message");
    EXPECT_GT(num(g, i, "mirrors.reflected_rays"), 0);
    EXPECT_EQ(num(g, i, "texture.texture_samples"), num(g, i, "texture.hit_pixels"));
  }
  const auto a = runQuick("configs/thesis/dsr_animation.yaml", "dsr_animation");
  ASSERT_EQ(a.rows.size(), 21u);
  for (size_t i = 0; i < a.rows.size(); ++i) EXPECT_EQ(a.cell(i, "status"), "ok");
  EXPECT_GT(num(a, 12, "dsr.hit_pixels"),
            num(a, 20, "dsr.hit_pixels"));  // frame 12 (tau 10) covers more than frame 20 (tau 250)
}
