// One stated convention across stage families: the threshold-range warning of every
// thresholded stage, and diagnostics timed in their own columns, outside <label>.time_ms.
#include <gtest/gtest.h>

#include "config_test_util.h"

using namespace voxlab;

TEST(Conventions, EveryThresholdedStageWarnsOutsideTheDataRange) {
  const char* yaml = R"(experiment: tests/conventions
datasets:
  s: {stage: source.sphere, params: {dims: [12, 12, 12], radius: 3}}
steps:
  - {stage: dsr.render, label: dsr, params: {threshold: 1000, width: 8, height: 8}}
  - {stage: shade.grey6, label: g6, params: {threshold: -1000, width: 8, height: 8}}
  - {stage: iso.marching_cubes, label: mc, params: {threshold: 0}}
  - {stage: vox.distance, label: vox, inputs: {mesh: mc, like: dataset}}
  - {stage: vox.composite, label: comp, inputs: {volume: dataset, sdf: vox.volume}, params: {threshold: 1000}}
)";
  const auto runs = testutil::runYaml(yaml, "conventions", "range", "runs.csv");
  ASSERT_EQ(runs.rows.size(), 1u);
  const std::string msg = runs.cell(0, "message");
  EXPECT_NE(msg.find("dsr: threshold 1000 is outside the data range"), std::string::npos) << msg;
  EXPECT_NE(msg.find("g6: threshold -1000 is outside the data range"), std::string::npos) << msg;
  EXPECT_NE(msg.find("comp: threshold 1000 is outside the data range"), std::string::npos) << msg;
  EXPECT_EQ(msg.find("mc: threshold"), std::string::npos) << msg;
}

TEST(Conventions, IsosurfaceStagesWarnOnlyWhenTheRangeLeavesTheSurfaceEmpty) {
  // The extractors scan the volume's range only for an empty mesh: a threshold above every
  // sample warns; one below every sample with the virtual shell draws the volume's border and
  // does not claim an empty surface.
  const char* yaml = R"(experiment: tests/conventions
datasets:
  s: {stage: source.sphere, params: {dims: [12, 12, 12], radius: 3}}
steps:
  - {stage: iso.marching_cubes, label: mc, params: {threshold: 1000}}
  - {stage: iso.fast, label: fast, params: {threshold: 1000}}
  - {stage: iso.mc33, label: m33, params: {threshold: 1000}}
  - {stage: iso.marching_tetrahedra, label: tet, params: {threshold: 1000}}
  - {stage: iso.octree, label: oct, params: {threshold: 1000}}
  - {stage: iso.index, label: idx, params: {threshold: 1000}}
  - {stage: iso.fast, label: shell, params: {threshold: -1000, shell: true}}
)";
  const auto runs = testutil::runYaml(yaml, "conventions", "iso_range", "runs.csv");
  ASSERT_EQ(runs.rows.size(), 1u);
  const std::string msg = runs.cell(0, "message");
  for (const char* label : {"mc", "fast", "m33", "tet", "oct", "idx"})
    EXPECT_NE(msg.find(std::string(label) + ": threshold 1000 is outside the data range"), std::string::npos)
        << label << ": " << msg;
  EXPECT_EQ(msg.find("shell: threshold"), std::string::npos) << msg;
  EXPECT_GT(runs.column("shell.triangles"), 0);
}

TEST(Conventions, DiagnosticsHaveTheirOwnTimingColumns) {
  const char* yaml = R"(experiment: tests/conventions
datasets:
  s: {stage: source.sphere, params: {dims: [12, 12, 12], radius: 3}}
steps:
  - {stage: iso.chain_of_cubes, label: cc, params: {threshold: 0}}
)";
  const auto runs = testutil::runYaml(yaml, "conventions", "diag", "runs.csv");
  EXPECT_GE(runs.column("cc.report_missed_ms"), 0);
  EXPECT_GE(runs.column("cc.time_ms"), 0);
}
