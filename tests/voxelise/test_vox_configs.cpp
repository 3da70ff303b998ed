// The chapter 5 voxelisation configs in their CI-sized (--quick) variants and the claims on their
// results: band distances equal Embree's within 1e-5 voxel, zero sign errors with winding
// numbers (bunny.ply has holes), parity failing there, the narrow band an order of magnitude
// cheaper than the naive method, the Table 5.1 polyhedra's triangle counts. The polyhedra run
// everywhere; the parts on ../shared/data are skipped with a message when it is absent.
#include <gtest/gtest.h>

#include <filesystem>
#include <sstream>
#include <string>
#include <unistd.h>

#include "cli.h"
#include "csv.h"

using namespace voxlab::driver;
namespace fs = std::filesystem;

namespace {

bool haveMeshes() { return fs::is_regular_file(std::string(VOXLAB_SHARED_DATA) + "/meshes/bunny.ply"); }

CsvTable runQuick(const std::string& config, const std::string& name, std::vector<std::string> extra = {}) {
  fs::path out = fs::temp_directory_path() / ("voxlab_vox_" + std::to_string(::getpid())) / name;
  fs::remove_all(out);
  std::vector<std::string> args = {"voxlab", "run", config, "--quick", "--no-progress", "--out", out.string()};
  for (auto& e : extra) args.push_back(e);
  std::vector<char*> argv;
  for (auto& a : args) argv.push_back(a.data());
  std::ostringstream o, e;
  const int rc = cliMain(int(argv.size()), argv.data(), o, e);
  EXPECT_EQ(rc, 0) << e.str();
  return readCsv((out / "summary.csv").string());
}

double num(const CsvTable& t, size_t row, const std::string& col) {
  const std::string& s = t.cell(row, col);
  EXPECT_FALSE(s.empty()) << col;
  return s.empty() ? -1 : std::stod(s);
}

}  // namespace

TEST(VoxConfigs, Table51QuickDistancesEqualEmbreeAndSignsAreExact) {
  std::vector<std::string> extra;
  if (!haveMeshes()) extra = {"--set", "dataset=[octahedron, dodecahedron, soccerball]"};
  const CsvTable t = runQuick("configs/thesis/table_5_1.yaml", "t51", extra);
  ASSERT_EQ(t.rows.size(), haveMeshes() ? 6u : 3u);
  for (size_t i = 0; i < t.rows.size(); ++i) {
    const std::string ds = t.cell(i, "dataset");
    SCOPED_TRACE(ds);
    ASSERT_EQ(t.cell(i, "status"), "ok") << t.cell(i, "message");
    EXPECT_LT(num(t, i, "err.max_abs_error_voxels"), 1e-5);
    EXPECT_GT(num(t, i, "err.distance_voxels"), 100);
    EXPECT_EQ(num(t, i, "err.sign_errors"), 0);
    EXPECT_EQ(num(t, i, "err.sign_voxels"), 27000 - num(t, i, "vox.on_voxels"));
    EXPECT_EQ(num(t, i, "vox.fallback_voxels"), 0);
    EXPECT_LT(num(t, i, "vox.band_percent"), 40);
    if (ds == "octahedron") EXPECT_EQ(num(t, i, "vox.triangles"), 8);
    if (ds == "dodecahedron") EXPECT_EQ(num(t, i, "vox.triangles"), 36);
    if (ds == "soccerball") EXPECT_EQ(num(t, i, "vox.triangles"), 116);
    // The deterministic columns at 30^3 (a regression oracle: any change to the scan
    // conversion, the band or the culling shows here).
    if (ds == "octahedron") {
      EXPECT_EQ(num(t, i, "vox.distance_computations"), 32832);
      EXPECT_EQ(num(t, i, "vox.closest_part_computations"), 10506);
      EXPECT_EQ(num(t, i, "vox.inside_voxels"), 1760);
    }
    if (ds == "dodecahedron") {
      EXPECT_EQ(num(t, i, "vox.distance_computations"), 251424);
      EXPECT_EQ(num(t, i, "vox.closest_part_computations"), 51984);
      EXPECT_EQ(num(t, i, "vox.inside_voxels"), 5144);
    }
    if (ds == "soccerball") {
      EXPECT_EQ(num(t, i, "vox.distance_computations"), 868608);
      EXPECT_EQ(num(t, i, "vox.closest_part_computations"), 152136);
      EXPECT_EQ(num(t, i, "vox.inside_voxels"), 6024);
    }
    // Table 5.1's count: every band voxel against every triangle.
    EXPECT_EQ(num(t, i, "vox.distance_computations"), num(t, i, "vox.band_voxels") * num(t, i, "vox.triangles"));
  }
}

TEST(VoxConfigs, Table52QuickNarrowBandIsAnOrderOfMagnitudeCheaperThanNaive) {
  if (!haveMeshes()) GTEST_SKIP() << "../shared/data/meshes not found: " << VOXLAB_SHARED_DATA;
  const CsvTable t = runQuick("configs/thesis/table_5_2.yaml", "t52");
  ASSERT_EQ(t.rows.size(), 1u);
  ASSERT_EQ(t.cell(0, "status"), "ok") << t.cell(0, "message");
  const double naive = num(t, 0, "naive.distance_computations");
  EXPECT_EQ(naive, 24.0 * 24 * 24 * 3674);  // N X Y Z
  // Voxel reduction alone (Table 5.1's count): a fraction of the naive pairs; with culling the
  // closest-part and distance computations drop by more than an order of magnitude.
  EXPECT_LT(num(t, 0, "two.distance_computations") * 2, naive);
  EXPECT_LT(num(t, 0, "all3.closest_part_computations") * 10, naive);
  EXPECT_LT(num(t, 0, "binned.closest_part_computations") * 20, naive);
  for (const char* s : {"naive", "two", "all3", "two3d", "all3d", "exact", "binned"}) {
    EXPECT_LT(num(t, 0, std::string("err_") + s + ".max_abs_error_voxels"), 1e-5) << s;
    if (std::string(s) != "naive")
      EXPECT_EQ(num(t, 0, std::string(s) + ".band_voxels"), num(t, 0, "two.band_voxels")) << s;
  }
  // The naive volume is exact everywhere, signs included.
  EXPECT_EQ(num(t, 0, "err_naive.distance_voxels"), 24.0 * 24 * 24);
  EXPECT_EQ(num(t, 0, "err_naive.sign_errors"), 0);
}

TEST(VoxConfigs, ScalingQuickWindingHasNoSignErrorsOnTheHoledBunnyParityHas) {
  if (!haveMeshes()) GTEST_SKIP() << "../shared/data/meshes not found: " << VOXLAB_SHARED_DATA;
  const CsvTable t = runQuick("configs/thesis/vox_scaling.yaml", "scaling");
  ASSERT_EQ(t.rows.size(), 4u);
  for (size_t i = 0; i < t.rows.size(); ++i) {
    const std::string ds = t.cell(i, "dataset");
    SCOPED_TRACE(ds + " " + t.cell(i, "v3d.resolution"));
    ASSERT_EQ(t.cell(i, "status"), "ok") << t.cell(i, "message");
    for (const char* s : {"v3d", "v2d", "vex", "vpar"})
      EXPECT_LT(num(t, i, std::string("err_") + s + ".max_abs_error_voxels"), 1e-5) << s;
    EXPECT_EQ(num(t, i, "err_vex.sign_errors"), 0);
    EXPECT_GT(num(t, i, "err_vex.sign_voxels"), 1000);
    // The three distance methods do the same work on the same voxels: the same candidates; the
    // closest parts computed differ only where the nearest-triangle seed carried from voxel to
    // voxel differs at ties (equal distances rounded differently by the methods).
    EXPECT_EQ(num(t, i, "v3d.distance_computations"), num(t, i, "vex.distance_computations"));
    EXPECT_NEAR(num(t, i, "v3d.closest_part_computations"), num(t, i, "vex.closest_part_computations"),
                0.01 * num(t, i, "vex.closest_part_computations"));
    EXPECT_EQ(num(t, i, "v2d.band_voxels"), num(t, i, "vex.band_voxels"));
    if (ds == "bunny") {
      EXPECT_GT(num(t, i, "vex.boundary_edges"), 0);
      EXPECT_GT(num(t, i, "err_vpar.sign_errors"), 0);  // parity fails through the holes
    } else {
      EXPECT_EQ(num(t, i, "err_vpar.sign_errors"), 0);  // femur is closed
    }
  }
}
