// The chapter 2 experiment configs in their CI-sized (--quick) variants, and the counter-based
// claims on their results: the index visits exactly the transverse cells on 8-bit data, the
// octree fewer cells than brute force, every traversal the same triangles, chain of cubes all
// of a single surface, and every closed-surface method watertight. The procedural parts run
// everywhere; the parts on ../shared/data are skipped with a message when it is absent.
#include <gtest/gtest.h>

#include <filesystem>
#include <map>
#include <sstream>
#include <string>
#include <unistd.h>

#include "cli.h"
#include "csv.h"
#include "driver/config_test_util.h"

using namespace voxlab::driver;
using namespace voxlab::testutil;
namespace fs = std::filesystem;

namespace {

bool haveData() { return fs::is_directory(std::string(VOXLAB_SHARED_DATA) + "/volumes/cthead"); }

void checkTable24Row(const CsvTable& t, size_t i) {
  const std::string ds = t.cell(i, "dataset");
  SCOPED_TRACE(ds);
  ASSERT_EQ(t.cell(i, "status"), "ok") << t.cell(i, "message");
  // One tiler, four traversals: the same triangles.
  for (const char* s : {"oct", "idx", "fast"}) {
    EXPECT_EQ(num(t, i, std::string(s) + ".triangles"), num(t, i, "mc.triangles")) << s;
    EXPECT_EQ(num(t, i, std::string(s) + ".vertices"), num(t, i, "mc.vertices")) << s;
    EXPECT_EQ(num(t, i, std::string(s) + ".transverse_cells"), num(t, i, "mc.transverse_cells")) << s;
  }
  EXPECT_LT(num(t, i, "oct.cells_visited"), num(t, i, "mc.cells_visited"));
  if (ds != "ct12") {  // 8-bit: fully indexed, candidates are exactly the transverse cells
    EXPECT_EQ(num(t, i, "idx.full_index"), 1);
    EXPECT_EQ(num(t, i, "idx.cells_visited"), num(t, i, "mc.transverse_cells"));
  } else {
    EXPECT_EQ(num(t, i, "idx.full_index"), 0);
    EXPECT_GE(num(t, i, "idx.cells_visited"), num(t, i, "mc.transverse_cells"));
  }
  if (ds == "cube8" || ds == "sphere8") {  // one closed surface: tracking finds all of it
    EXPECT_EQ(num(t, i, "chain.triangles"), num(t, i, "mc.triangles"));
    EXPECT_EQ(num(t, i, "chain.missed_components"), 0);
    // Tracking examines only transverse cells, plus the cells the seeding ray walks through.
    EXPECT_EQ(num(t, i, "chain.tracked_cells"), num(t, i, "mc.transverse_cells"));
    EXPECT_LT(num(t, i, "chain.cells_examined") - num(t, i, "chain.tracked_cells"), 100);
  }
  EXPECT_EQ(num(t, i, "topo.boundary_edges"), 0);
  EXPECT_EQ(num(t, i, "topo.nonmanifold_edges"), 0);
}

}  // namespace

TEST(ThesisConfigs, Table24ProceduralPartHoldsTheCounterClaims) {
  const CsvTable t = runQuick("configs/thesis/table_2_4.yaml", "t24_proc", {"--set", "dataset=[cube8, sphere8]"});
  ASSERT_EQ(t.rows.size(), 2u);
  for (size_t i = 0; i < t.rows.size(); ++i) checkTable24Row(t, i);
}

TEST(ThesisConfigs, Table24OnTheThesisDataHoldsTheCounterClaims) {
  if (!haveData()) GTEST_SKIP() << "../shared/data not found: " << VOXLAB_SHARED_DATA;
  const CsvTable t = runQuick("configs/thesis/table_2_4.yaml", "t24_all");
  ASSERT_EQ(t.rows.size(), 7u);
  for (size_t i = 0; i < t.rows.size(); ++i) checkTable24Row(t, i);
}

TEST(ThesisConfigs, ThresholdSweepQueriesOneBuildAtEveryThreshold) {
  if (!haveData()) GTEST_SKIP() << "../shared/data not found: " << VOXLAB_SHARED_DATA;
  const CsvTable t = runQuick("configs/thesis/threshold_sweep.yaml", "sweep");
  ASSERT_EQ(t.rows.size(), 24u);
  for (size_t i = 0; i < t.rows.size(); ++i) {
    SCOPED_TRACE(t.cell(i, "point"));
    ASSERT_EQ(t.cell(i, "status"), "ok");
    for (const char* s : {"oct", "idx", "fast"})
      EXPECT_EQ(num(t, i, std::string(s) + ".triangles"), num(t, i, "mc.triangles")) << s;
    EXPECT_LT(num(t, i, "oct.cells_visited"), num(t, i, "mc.cells_visited"));
    if (t.cell(i, "dataset") == "ct8") EXPECT_EQ(num(t, i, "idx.cells_visited"), num(t, i, "mc.transverse_cells"));
    // Built once per data set: every row of a data set repeats the same build time.
    if (i > 0 && t.cell(i, "dataset") == t.cell(i - 1, "dataset")) {
      EXPECT_EQ(t.cell(i, "oct.build_ms"), t.cell(i - 1, "oct.build_ms"));
      EXPECT_EQ(t.cell(i, "idx.build_ms"), t.cell(i - 1, "idx.build_ms"));
    }
  }
}

TEST(ThesisConfigs, TopologyOnNoiseClosedWhereTheMethodIsCorrect) {
  std::vector<std::string> extra;
  if (!haveData()) extra = {"--set", "dataset=[noise, noise_up]"};
  const CsvTable t = runQuick("configs/thesis/topology.yaml", "topo", extra);
  ASSERT_GE(t.rows.size(), 2u);
  for (size_t i = 0; i < t.rows.size(); ++i) {
    SCOPED_TRACE(t.cell(i, "dataset"));
    ASSERT_EQ(t.cell(i, "status"), "ok");
    for (const auto& h : t.header) {
      // Every method but Table 2.3 as printed closes its surface with the shell: no boundary
      // and no non-manifold edges (MC33 included, on white noise).
      if (h.rfind("topo_", 0) != 0 || h.rfind("topo_mcp.", 0) == 0) continue;
      if (h.find(".boundary_edges") != std::string::npos || h.find(".nonmanifold_edges") != std::string::npos)
        EXPECT_EQ(num(t, i, h), 0) << h;
    }
    // The printed table's inconsistent ambiguous faces leave holes (Figure 2.6) on noise.
    if (t.cell(i, "dataset") == "noise") EXPECT_GT(num(t, i, "topo_mcp.boundary_edges"), 0);
    // MC33 and iso.fast with the MC33 tiling: the same surface.
    EXPECT_EQ(t.cell(i, "topo_mc33.triangles"), t.cell(i, "topo_fast33.triangles"));
    EXPECT_EQ(t.cell(i, "topo_mc33.euler"), t.cell(i, "topo_fast33.euler"));
  }
}

TEST(ThesisConfigs, AccuracyQuickMeasuresEveryMethodAgainstTheExactSurface) {
  const CsvTable t = runQuick("configs/thesis/accuracy.yaml", "accuracy");
  ASSERT_EQ(t.rows.size(), 4u);
  for (size_t i = 0; i < t.rows.size(); ++i) {
    const std::string ds = t.cell(i, "dataset");
    SCOPED_TRACE(ds);
    ASSERT_EQ(t.cell(i, "status"), "ok") << t.cell(i, "message");
    for (const auto& h : t.header)
      if (h.rfind("err_", 0) == 0 && h.find(".rms_voxels") != std::string::npos) {
        EXPECT_GT(num(t, i, h), 0) << h;
        EXPECT_LT(num(t, i, h), ds == "marschner_lobb" ? 0.5 : 0.15)
            << h;  // linear interpolation: a fraction of a voxel
      }
    // iso.fast tiles exactly what marching cubes does.
    EXPECT_EQ(t.cell(i, "err_fast.rms_voxels"), t.cell(i, "err_mc.rms_voxels"));
  }
}

TEST(ThesisConfigs, Table33QuickHoldsTheRayCastingClaims) {
  if (!haveData()) GTEST_SKIP() << "../shared/data not found: " << VOXLAB_SHARED_DATA;
  const CsvTable t = runQuick("configs/thesis/table_3_3.yaml", "t33");
  ASSERT_EQ(t.rows.size(), 18u);
  std::map<std::string, size_t> row;  // "view|epsilon|sampling" -> row
  for (size_t i = 0; i < t.rows.size(); ++i) {
    ASSERT_EQ(t.cell(i, "status"), "ok") << t.cell(i, "message");
    row[t.cell(i, "vr.view") + "|" + t.cell(i, "vr.epsilon") + "|" + t.cell(i, "vr.sampling")] = i;
    EXPECT_EQ(num(t, i, "vr.rays"), 64 * 64);
    EXPECT_LT(num(t, i, "vr.rmse"), 0.05);
  }
  for (const char* v : {"[45, 45, 45]", "[0, 90, 0]", "[45, 0, 45]"}) {
    SCOPED_TRACE(v);
    for (const char* s : {"trilinear", "jumps", "bilinear"}) {
      // Early termination never increases the samples.
      EXPECT_LE(num(t, row[std::string(v) + "|0.1|" + s], "vr.samples"),
                num(t, row[std::string(v) + "|0|" + s], "vr.samples"));
    }
    // Bilinear sampling computes about half the normals of the jump sampling with the same step.
    const double ratio = num(t, row[std::string(v) + "|0|bilinear"], "vr.normals_computed") /
                         num(t, row[std::string(v) + "|0|jumps"], "vr.normals_computed");
    EXPECT_GT(ratio, 0.4);
    EXPECT_LT(ratio, 0.6);
  }
}

TEST(ThesisConfigs, Table357QuickHoldsTheViewingModelClaims) {
  if (!haveData()) GTEST_SKIP() << "../shared/data not found: " << VOXLAB_SHARED_DATA;
  const CsvTable t = runQuick("configs/thesis/table_3_5_7.yaml", "t357");
  ASSERT_EQ(t.rows.size(), 3u);
  for (size_t i = 0; i < t.rows.size(); ++i) {
    SCOPED_TRACE(t.cell(i, "dataset"));
    ASSERT_EQ(t.cell(i, "status"), "ok") << t.cell(i, "message");
    EXPECT_LE(num(t, i, "std_t.samples"), num(t, i, "std.samples"));
    EXPECT_LE(num(t, i, "bil_t.samples"), num(t, i, "bil.samples"));
    EXPECT_LE(num(t, i, "jump_t.samples"), num(t, i, "jump.samples"));
    EXPECT_EQ(num(t, i, "noshade_t.normals_computed"), 0);
    for (const char* m : {"xray", "mip", "dmip", "sab"})
      EXPECT_EQ(num(t, i, std::string(m) + ".normals_computed"), 0) << m;
    const double ratio = num(t, i, "bil.normals_computed") / num(t, i, "jump.normals_computed");
    EXPECT_GT(ratio, 0.4);
    EXPECT_LT(ratio, 0.6);
    // Adaptive rendering traces fewer rays than there are pixels (48 x 48 in the quick run).
    EXPECT_LT(num(t, i, "adapt.rays"), 48 * 48);
    EXPECT_EQ(num(t, i, "adapt.rays") + num(t, i, "adapt.pixels_interpolated"), 48 * 48);
    // vr.fast: vr.levoy's front-to-back image within the stated tolerance, fewer samples
    // evaluated than the standard render with the same termination (empty space skipped).
    EXPECT_LT(num(t, i, "fast_t.levoy_max_diff"), 1e-3);
    EXPECT_LT(num(t, i, "fast_t.samples"), num(t, i, "std_t.samples"));
    EXPECT_GT(num(t, i, "fast_t.samples_skipped"), 0);
    EXPECT_EQ(num(t, i, "fast_t.rays_hit"), num(t, i, "std_t.rays_hit"));
    EXPECT_LT(num(t, i, "fast_t.rmse"), 0.05);
    // post-classification classifies every sample after interpolation; error against its own reference
    EXPECT_EQ(num(t, i, "post_t.classified_samples"), num(t, i, "post_t.samples"));
    EXPECT_LT(num(t, i, "post_t.rmse"), 0.05);
    // perspective template: one ray per pixel, no shared template
    EXPECT_EQ(num(t, i, "templ_p.rays"), 48 * 48);
    EXPECT_EQ(num(t, i, "templ_p.template_length"), 0);
    // adaptive X-ray without a fixed scale traces fewer rays than pixels
    EXPECT_LT(num(t, i, "adapt_x.rays"), 48 * 48);
    EXPECT_LT(num(t, i, "adapt_x.rmse"), 0.05);
  }
  // a contact sheet per table with a row column, tiling the rows' images
  const fs::path out = fs::temp_directory_path() / ("voxlab_thesis_" + std::to_string(::getpid())) / "t357";
  EXPECT_TRUE(fs::exists(out / "table_3_5_7_sheet.png"));
  EXPECT_TRUE(fs::exists(out / "section_3_5_1_sheet.png"));
  EXPECT_FALSE(fs::exists(out / "table_3_5_7_error_sheet.png"));  // matrix tables have no row images
}
