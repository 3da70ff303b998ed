// The soft.* stages through the driver: their volumes carry the analytic field (so
// metric.mesh_vs_analytic measures against it), and bad parameters fail the point with a
// message naming the parameter.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <unistd.h>

#include "cli.h"
#include "csv.h"
#include "driver/config_test_util.h"

using namespace voxlab::driver;
namespace fs = std::filesystem;

namespace {

CsvTable runConfig(const std::string& yaml, const std::string& name, int* rc_out = nullptr) {
  return voxlab::testutil::runYaml(yaml, "soft_stages", name, "runs.csv", rc_out);
}

std::string config(const std::string& dataset_params, const std::string& stage = "soft.field") {
  return "experiment: test/soft_stages\n"
         "datasets:\n"
         "  d: {stage: " +
         stage + ", params: {" + dataset_params +
         "}}\n"
         "steps:\n"
         "  - {stage: iso.marching_cubes, label: mc, params: {threshold: 0.5}}\n"
         "  - {stage: metric.mesh_vs_analytic, label: err}\n"
         "repeats: 1\nwarmups: 0\n";
}

std::string failure(const std::string& params, const std::string& stage = "soft.field") {
  int rc = 0;
  const CsvTable t = runConfig(config(params, stage), "fail", &rc);
  EXPECT_EQ(rc, 1);
  if (t.rows.empty()) return "";
  EXPECT_EQ(t.cell(0, "status"), "failed");
  return t.cell(0, "message");
}

}  // namespace

TEST(SoftStages, FieldVolumeCarriesTheAnalyticField) {
  int rc = 0;
  const CsvTable t = runConfig(
      config("dims: [32, 32, 32], centres: [10, 16, 16, 22, 16, 16, 16, 16, 24], kinds: [soft, blob, superquadric], "
             "radii: [9], decays: [0.2], exponents: [0.5, 1], strengths: [1, 0.6, 0.8]"),
      "ok", &rc);
  ASSERT_EQ(rc, 0);
  ASSERT_EQ(t.rows.size(), 1u);
  ASSERT_EQ(t.cell(0, "status"), "ok") << t.cell(0, "message");
  EXPECT_EQ(t.cell(0, "source.primitives"), "3");
  EXPECT_EQ(t.cell(0, "source.direct_max_abs_diff"), "0");
  // Two primitives without a finite radius: 2 x 32^3 plus the voxels within R of the soft one.
  EXPECT_GT(std::stod(t.cell(0, "source.primitive_evaluations")), 2.0 * 32 * 32 * 32);
  EXPECT_LT(std::stod(t.cell(0, "source.primitive_evaluations")), 3.0 * 32 * 32 * 32);
  EXPECT_GT(std::stod(t.cell(0, "err.vertices_measured")), 0);
  EXPECT_LT(std::stod(t.cell(0, "err.rms_voxels")), 0.1);
}

TEST(SoftStages, BadParametersFailThePointNamingThem) {
  EXPECT_NE(failure("centres: [1, 2, 3, 4, 5, 6], strengths: [1, 2, 3]").find("strengths"), std::string::npos);
  EXPECT_NE(failure("centres: [1, 2, 3, 4, 5, 6], kinds: [soft, blob, soft]").find("kinds"), std::string::npos);
  EXPECT_NE(failure("centres: [1, 2, 3, 4, 5, 6], radii: [-3]").find("radius"), std::string::npos);
  EXPECT_NE(failure("centres: [1, 2, 3, 4]").find("centres"), std::string::npos);
  EXPECT_NE(failure("centres: [1, 2, 3], kinds: [metaball]").find("metaball"), std::string::npos);
  EXPECT_NE(failure("centres: [1, 2, 3], kinds: [superquadric], exponents: [1, 1, 1]").find("exponents"),
            std::string::npos);
  EXPECT_NE(failure("frame: 100", "soft.droplets").find("frame"), std::string::npos);
  EXPECT_NE(failure("frame: 161", "soft.particles").find("frame"), std::string::npos);
  EXPECT_NE(failure("position: [0, 0, 1]", "soft.particles").find("position"), std::string::npos);
}
