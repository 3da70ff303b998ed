// dsr.*, cut.*, metric.surface_image through small configs: bad parameters fail their point with a
// clear message; the view is a query parameter (the float copy is built once).
#include <gtest/gtest.h>

#include <string>

#include "driver/config_test_util.h"

using namespace voxlab::testutil;
using voxlab::driver::CsvTable;

namespace {

/// Runs a config whose points may fail (the exit status is not checked).
CsvTable runPoints(const std::string& yaml, const std::string& name) {
  int rc = 0;
  return voxlab::testutil::runYaml(yaml, "dsr_stages", name, "summary.csv", &rc);
}

std::string config(const std::string& step) {
  return "experiment: test/dsr_stages\ndatasets:\n  sphere: {stage: source.sphere, params: {dims: [20, 20, 20]}}\n"
         "steps:\n  - " +
         step + "\nrepeats: 1\n";
}

}  // namespace

TEST(DsrStages, BadParametersFailWithAClearMessage) {
  const std::pair<const char*, const char*> cases[] = {
      {"{stage: dsr.render, params: {threshold: 0, width: 8, height: 8, planes: [0, 0, 1]}}", "4 numbers per plane"},
      {"{stage: dsr.render, params: {threshold: 0, width: 8, height: 8, mirrors: [z]}}", "is not one of -x +x"},
      {"{stage: dsr.render, inputs: {texture: dataset}, params: {threshold: 0, width: 8, height: 8, texture: true, "
       "texture_range: [1]}}",
       "texture_range needs two numbers"},
      {"{stage: cut.planes, params: {width: 8, height: 8}}", "thresholds must list at least one"},
      {"{stage: cut.buffer, params: {width: 8, height: 8, thresholds: [0], colours: [1, 1]}}", "3 numbers per surface"},
  };
  int k = 0;
  for (const auto& [step, msg] : cases) {
    SCOPED_TRACE(step);
    const CsvTable t = runPoints(config(step), "bad" + std::to_string(k++));
    ASSERT_EQ(t.rows.size(), 1u);
    EXPECT_EQ(t.cell(0, "status"), "failed");
    EXPECT_NE(t.cell(0, "message").find(msg), std::string::npos) << t.cell(0, "message");
  }
}

TEST(DsrStages, ViewSweepBuildsOnceAndMetricNeedsTheGeometryOutput) {
  const std::string head =
      "experiment: test/dsr_sweep\ndatasets:\n  sphere: {stage: source.sphere, params: {dims: [20, 20, 20]}}\n"
      "steps:\n  - {stage: dsr.render, label: d, params: {threshold: 0, width: 16, height: 16}}\n";
  const std::string sweep = "sweep:\n  grid:\n    d.view: [[0, 0, 0], [90, 0, 0], [30, 40, 0]]\nrepeats: 1\n";
  const CsvTable t = runPoints(
      head + "  - {stage: metric.surface_image, label: e, inputs: {geometry: d.geometry}}\n" + sweep, "sweep");
  ASSERT_EQ(t.rows.size(), 3u);
  for (size_t i = 0; i < 3; ++i) {
    EXPECT_EQ(t.cell(i, "status"), "ok") << t.cell(i, "message");
    EXPECT_EQ(t.cell(i, "d.build_median_ms"), t.cell(0, "d.build_median_ms"));  // one build for every view
    EXPECT_EQ(t.cell(i, "e.holes"), "0");
    EXPECT_NE(t.cell(i, "e.depth_mean_voxels"), "");
  }
  // the metric on the shaded image (no view attributes) fails the point with a clear message
  const CsvTable b = runPoints(
      head + "  - {stage: metric.surface_image, label: bad, inputs: {geometry: d.image}}\n" + sweep, "bad_geometry");
  ASSERT_EQ(b.rows.size(), 3u);
  for (size_t i = 0; i < 3; ++i) {
    EXPECT_EQ(b.cell(i, "status"), "failed");
    EXPECT_NE(b.cell(i, "message").find("connect the geometry output"), std::string::npos) << b.cell(i, "message");
  }
}
