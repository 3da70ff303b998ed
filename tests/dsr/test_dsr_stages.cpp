// dsr.*, cut.*, metric.surface_image through small configs: bad parameters fail their point with a
// clear message; the view is a query parameter (the float copy is built once).
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "cli.h"
#include "csv.h"

using namespace voxlab::driver;
namespace fs = std::filesystem;

namespace {

CsvTable runYaml(const std::string& yaml, const std::string& name) {
  const fs::path dir = fs::temp_directory_path() / ("voxlab_dsr_stages_" + std::to_string(::getpid())) / name;
  fs::remove_all(dir);
  fs::create_directories(dir);
  const fs::path cfg = dir / "c.yaml";
  std::ofstream(cfg) << yaml;
  std::vector<std::string> args = {"voxlab", "run", cfg.string(), "--no-progress", "--out", (dir / "out").string()};
  std::vector<char*> argv;
  for (auto& a : args) argv.push_back(a.data());
  std::ostringstream o, e;
  cliMain(int(argv.size()), argv.data(), o, e);
  return readCsv((dir / "out" / "summary.csv").string());
}

std::string config(const std::string& step) {
  return "experiment: test/dsr_stages\ndatasets:\n  sphere: {stage: source.sphere, params: {dims: [20, 20, 20]}}\n"
         "steps:\n  - " + step + "\nrepeats: 1\n";
}

}  // namespace

TEST(DsrStages, BadParametersFailWithAClearMessage) {
  const std::pair<const char*, const char*> cases[] = {
      {"{stage: dsr.render, params: {threshold: 0, width: 8, height: 8, planes: [0, 0, 1]}}", "4 numbers per plane"},
      {"{stage: dsr.render, params: {threshold: 0, width: 8, height: 8, mirrors: [z]}}", "is not one of -x +x"},
      {"{stage: dsr.render, params: {threshold: 0, width: 8, height: 8, texture: true, texture_range: [1]}}",
       "texture_range needs two numbers"},
      {"{stage: cut.planes, params: {width: 8, height: 8}}", "thresholds must list at least one"},
      {"{stage: cut.buffer, params: {width: 8, height: 8, thresholds: [0], colours: [1, 1]}}", "3 numbers per surface"},
  };
  int k = 0;
  for (const auto& [step, msg] : cases) {
    SCOPED_TRACE(step);
    const CsvTable t = runYaml(config(step), "bad" + std::to_string(k++));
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
  const CsvTable t = runYaml(head + "  - {stage: metric.surface_image, label: e, inputs: {geometry: d.geometry}}\n" + sweep, "sweep");
  ASSERT_EQ(t.rows.size(), 3u);
  for (size_t i = 0; i < 3; ++i) {
    EXPECT_EQ(t.cell(i, "status"), "ok") << t.cell(i, "message");
    EXPECT_EQ(t.cell(i, "d.build_median_ms"), t.cell(0, "d.build_median_ms"));  // one build for every view
    EXPECT_EQ(t.cell(i, "e.holes"), "0");
    EXPECT_NE(t.cell(i, "e.depth_mean_voxels"), "");
  }
  // the metric on the shaded image (no view attributes) fails the point with a clear message
  const CsvTable b = runYaml(head + "  - {stage: metric.surface_image, label: bad, inputs: {geometry: d.image}}\n" + sweep, "bad_geometry");
  ASSERT_EQ(b.rows.size(), 3u);
  for (size_t i = 0; i < 3; ++i) {
    EXPECT_EQ(b.cell(i, "status"), "failed");
    EXPECT_NE(b.cell(i, "message").find("connect the geometry output"), std::string::npos) << b.cell(i, "message");
  }
}
