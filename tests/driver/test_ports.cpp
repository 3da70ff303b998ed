// Port binding: an optional input binds only where the config names it (or the stage documents
// a default, recorded in resolved.yaml); bindings that would fail are rejected by check.
#include <gtest/gtest.h>
#include <yaml-cpp/yaml.h>

#include "config_test_util.h"

using namespace voxlab;
using testutil::num;

namespace {
const char* kSdfWithoutBand = R"(experiment: tests/ports
datasets:
  s: {stage: source.sphere, params: {dims: [14, 14, 14], radius: 4}}
steps:
  - {stage: iso.marching_cubes, label: mc, params: {threshold: 0}}
  - {stage: vox.distance, label: vox, inputs: {mesh: mc}, params: {resolution: 12, triangles: binned}}
  - {stage: metric.sdf_vs_mesh, label: err, inputs: {volume: vox.volume, mesh: mc}, params: {sample_stride: 0}}
  - {stage: metric.mesh_vs_analytic, label: ana, inputs: {mesh: mc}}
  - {stage: vox.distance, label: vox2, inputs: {mesh: mc}, params: {resolution: 8, triangles: binned}}
)";
}  // namespace

TEST(Ports, AnUnnamedOptionalInputStaysUnconnected) {
  // band has no default: sdf_vs_mesh measures every voxel (it used to bind vox's float
  // distance volume as the band and fail every point); vox2's `like` is not vox's grid.
  int rc = 0;
  const auto runs = testutil::runYaml(kSdfWithoutBand, "ports", "unconnected", "runs.csv", &rc);
  ASSERT_EQ(rc, 0);
  ASSERT_EQ(runs.rows.size(), 1u);
  EXPECT_EQ(runs.cell(0, "status"), "ok") << runs.cell(0, "message");
  EXPECT_EQ(num(runs, 0, "err.distance_voxels"), num(runs, 0, "vox.voxels"));
  EXPECT_LT(num(runs, 0, "vox2.voxels"), num(runs, 0, "vox.voxels"));
}

TEST(Ports, DocumentedDefaultsAreRecordedInResolvedYaml) {
  testutil::runYaml(kSdfWithoutBand, "ports", "resolved", "runs.csv");
  const YAML::Node r = YAML::LoadFile(
      (testutil::freshDir("ports", "resolved_read").parent_path() / "resolved" / "out" / "resolved.yaml").string());
  const YAML::Node steps = r["steps"];
  ASSERT_EQ(steps.size(), 5u);
  EXPECT_FALSE(steps[2]["default_inputs"]);  // err: every input named or unconnected
  ASSERT_TRUE(steps[3]["default_inputs"]);
  EXPECT_EQ(steps[3]["default_inputs"]["field"].as<std::string>(), "dataset");
  EXPECT_EQ(steps[3]["default_inputs"]["volume"].as<std::string>(), "vox.volume");
  EXPECT_FALSE(steps[4]["default_inputs"]);  // vox2: like has no default
}

TEST(Ports, DescribeSaysHowEachInputBindsWhenUnnamed) {
  std::string out;
  std::vector<std::string> args = {"voxlab", "describe", "metric.surface_image"};
  std::vector<char*> argv;
  for (auto& a : args) argv.push_back(a.data());
  std::ostringstream o, e;
  ASSERT_EQ(driver::cliMain(int(argv.size()), argv.data(), o, e), 0);
  out = o.str();
  EXPECT_NE(out.find("mesh for truth: mesh (no default: name it, e.g. mesh: dataset) [unnamed: optional; unconnected "
                     "unless named; required when truth=mesh]"),
            std::string::npos)
      << out;
  EXPECT_NE(out.find("leaves the accuracy empty) [unnamed: optional; default: the latest field]"), std::string::npos);
  EXPECT_NE(out.find("for truth: trilinear [dense] [unnamed: optional; default: the latest volume; required when "
                     "truth=trilinear]"),
            std::string::npos);
  EXPECT_NE(out.find("geometry: the render's geometry output [unnamed: the latest image]"), std::string::npos);
}

TEST(Ports, AnOutputTheStepDidNotMakeFailsThePointSayingWhatItMade) {
  // vox.distance with storage: sparse makes only `volume` (the band is its active set): a step
  // that names vox.band fails its point with a message that says so, and the sweep goes on.
  const char* yaml = R"(experiment: tests/ports
datasets:
  s: {stage: source.sphere, params: {dims: [14, 14, 14], radius: 4}}
steps:
  - {stage: iso.marching_cubes, label: mc, params: {threshold: 0}}
  - {stage: vox.distance, label: vox, inputs: {mesh: mc}, params: {resolution: 12, storage: sparse}}
  - {stage: metric.sdf_vs_mesh, label: err, inputs: {volume: vox.volume, band: vox.band, mesh: mc}}
)";
  int rc = 0;
  const auto runs = testutil::runYaml(yaml, "ports", "not_made", "runs.csv", &rc);
  ASSERT_EQ(runs.rows.size(), 1u);
  EXPECT_EQ(runs.cell(0, "status"), "failed");
  const std::string msg = runs.cell(0, "message");
  EXPECT_NE(msg.find("produced no volume 'band'"), std::string::npos) << msg;
  EXPECT_NE(msg.find("it made: volume"), std::string::npos) << msg;
}
