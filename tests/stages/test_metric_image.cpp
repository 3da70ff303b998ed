// metric.image through a config: a render against itself is exact, against another sampling it
// is not; mismatched sizes are a clear per-point failure.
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
  return voxlab::testutil::runYaml(yaml, "metric_image", name, "summary.csv", rc_out);
}

const char* kConfig = R"(experiment: test/metric_image
datasets:
  sphere: {stage: source.sphere, params: {dims: [24, 24, 24]}}
steps:
  - {stage: vr.mip, label: a, params: {width: 32, height: 32, reference: false}}
  - {stage: vr.mip, label: b, params: {width: 32, height: 32, reference: false, sampling: bilinear}}
  - {stage: vr.mip, label: c, params: {width: WIDTH, height: 32, reference: false}}
  - {stage: metric.image, label: same, inputs: {image: a, reference: a}}
  - {stage: metric.image, label: diff, inputs: {image: b, reference: a}}
  - {stage: metric.image, label: size, inputs: {image: c, reference: a}}
repeats: 1
warmups: 0
)";

std::string config(int width) {
  std::string s = kConfig;
  s.replace(s.find("WIDTH"), 5, std::to_string(width));
  return s;
}

}  // namespace

TEST(MetricImage, ExactAgainstItselfAndNotAgainstAnotherSampling) {
  const CsvTable t = runConfig(config(32), "ok");
  ASSERT_EQ(t.rows.size(), 1u);
  ASSERT_EQ(t.cell(0, "status"), "ok") << t.cell(0, "message");
  EXPECT_EQ(t.cell(0, "same.rmse"), "0");
  EXPECT_EQ(t.cell(0, "same.pixels"), "1024");
  EXPECT_GT(std::stod(t.cell(0, "diff.rmse")), 0.0);
  EXPECT_LT(std::stod(t.cell(0, "diff.rmse")), 0.1);
}

TEST(MetricImage, DifferentSizesFailThePointWithAClearMessage) {
  int rc = 0;
  const CsvTable t = runConfig(config(31), "size", &rc);
  EXPECT_NE(rc, 0);
  ASSERT_EQ(t.rows.size(), 1u);
  EXPECT_EQ(t.cell(0, "status"), "failed");
  EXPECT_NE(t.cell(0, "message").find("metric.image: image is 31x32 but reference is 32x32"), std::string::npos)
      << t.cell(0, "message");
}

TEST(MetricImage, VolumeRenderingExampleMeasuresEveryModelAgainstItsReference) {
  // configs/examples/volume_rendering.yaml (embedded data): depth cueing and MIP against their
  // reference renders, and bilinear against trilinear sampling through metric.image.
  std::ifstream in("configs/examples/volume_rendering.yaml");
  std::stringstream ss;
  ss << in.rdbuf();
  std::string yaml = ss.str();
  const CsvTable t = runConfig(yaml + "\n", "example");
  ASSERT_EQ(t.rows.size(), 2u);  // full size: the quick variant is for CI scripts
  for (size_t i = 0; i < t.rows.size(); ++i) {
    SCOPED_TRACE(t.cell(i, "levoy.view"));
    ASSERT_EQ(t.cell(i, "status"), "ok") << t.cell(i, "message");
    EXPECT_LT(std::stod(t.cell(i, "cue.rmse")), 0.02);
    EXPECT_LT(std::stod(t.cell(i, "mip.rmse")), 0.02);
    EXPECT_EQ(t.cell(i, "cue.normals_computed"), "0");  // depth cueing replaces shading
  }
  // Along an axis every trilinear step-1 sample already lies on a cell face: bilinear is exact.
  EXPECT_EQ(t.cell(1, "levoy.view"), "[0, 90, 0]");
  EXPECT_EQ(t.cell(1, "bil_vs_tri.rmse"), "0");
  EXPECT_GT(std::stod(t.cell(0, "bil_vs_tri.rmse")), 0.0);
}
