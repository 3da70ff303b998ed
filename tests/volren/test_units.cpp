// Data units in the renderers: CT in Hounsfield units (signed, air at -1000) renders with a
// window and unit-named presets, and a preset in other units warns instead of misclassifying.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <filesystem>
#include <fstream>

#include "core/camera.h"
#include "driver/config_test_util.h"
#include "volren/raycast.h"
#include "volren/transfer.h"

using namespace voxlab;
using namespace voxlab::volren;

namespace {

/// A CT-like head in HU: air -1024 around a soft-tissue ball (40 HU) with a bone core (1200 HU).
Volume<int16_t> ctHead(int n = 24) {
  Volume<int16_t> v(n, n, n, {0.96, 0.96, 1.5});
  const double c = (n - 1) / 2.0;
  for (int64_t k = 0; k < n; ++k)
    for (int64_t j = 0; j < n; ++j)
      for (int64_t i = 0; i < n; ++i) {
        const double r = std::sqrt((i - c) * (i - c) + (j - c) * (j - c) + (k - c) * (k - c));
        v.at(i, j, k) = int16_t(r < n * 0.2 ? 1200 : r < n * 0.4 ? 40 : -1024);
      }
  return v;
}

double meanGrey(const Image& img) {
  double s = 0;
  for (int y = 0; y < img.height(); ++y)
    for (int x = 0; x < img.width(); ++x) s += img.pixel(x, y)[0];
  return s / (img.width() * img.height());
}

/// 32 x 32 pixels looking along z at the whole volume.
Camera frontView(const AnyVolume& v) {
  const auto& vol = std::get<Volume<int16_t>>(v);
  return Camera::fromAngles({0, 0, 0}, vol.worldMin(), vol.worldMax(), 32, 32);
}

}  // namespace

TEST(DataUnits, XrayWindowOnHounsfieldDataIsNotBlack) {
  const AnyVolume v = ctHead();
  const Camera cam = frontView(v);
  RenderOptions o;
  o.model = Model::xray_trapezium;
  const Image raw = render(v, TransferFunction{}, cam, o);  // the thesis's raw integrals: air darkens
  o.value_lo = -1024;
  o.value_hi = 3071;  // air attenuates nothing
  const Image img = render(v, TransferFunction{}, cam, o);
  EXPECT_GT(meanGrey(img), 0.02);
  EXPECT_GT(meanGrey(img), meanGrey(raw) + 0.01);
  EXPECT_NEAR(img.pixel(16, 16)[0], 1.0f, 1e-6);  // the brightest ray crosses the bone
  // [0, 200] counts soft tissue at 40 and bone at 200 (above: 1064 and 2224): a ray through soft
  // tissue only is darker relative to the bone.
  o.value_lo = 0;
  o.value_hi = 200;
  const Image w = render(v, TransferFunction{}, cam, o);
  EXPECT_NEAR(w.pixel(16, 16)[0], 1.0f, 1e-6);
  int darker = 0;
  for (int x = 0; x < 32; ++x) darker += img.pixel(x, 16)[0] > 0 && w.pixel(x, 16)[0] < img.pixel(x, 16)[0];
  EXPECT_GT(darker, 4);
}

TEST(DataUnits, MipWindowMapsItsRangeToBlackAndWhite) {
  const AnyVolume v = ctHead();
  const Camera cam = frontView(v);
  RenderOptions o;
  o.model = Model::mip;
  o.value_lo = -100;
  o.value_hi = 100;  // soft-tissue window: 40 HU at 0.7, bone saturates
  const Image img = render(v, TransferFunction{}, cam, o);
  int bone = 0, soft = 0;
  for (int y = 0; y < 32; ++y)
    for (int x = 0; x < 32; ++x) {
      const float g = img.pixel(x, y)[0];
      bone += std::fabs(g - 1.0f) < 1e-6f;
      soft += std::fabs(g - 0.7f) < 1e-6f;  // (40 + 100) / 200
    }
  EXPECT_GT(bone, 0);
  EXPECT_GT(soft, 0);
  EXPECT_EQ(img.pixel(0, 0)[0], 0.0f);
}

TEST(DataUnits, PresetInOtherUnitsWarns) {
  const auto dir = testutil::freshDir("units", "ct");
  const Volume<int16_t> v = ctHead();
  {
    std::ofstream f(dir / "ct.raw", std::ios::binary);
    f.write(reinterpret_cast<const char*>(v.data()), std::streamsize(v.size() * sizeof(int16_t)));
  }
  const std::string yaml =
      "experiment: tests/units\ndatasets:\n  ct: {stage: source.raw, params: {path: " + (dir / "ct.raw").string() +
      ", dims: [24, 24, 24], type: int16, spacing: [0.96, 0.96, 1.5]}}\nsteps:\n"
      "  - {stage: vr.levoy, label: thesis, params: {transfer: cthead, width: 16, height: 16, reference: false}}\n"
      "  - {stage: vr.levoy, label: hu, params: {transfer: ct_hu, width: 16, height: 16, reference: false}}\n"
      "  - {stage: vr.mip, label: mip, params: {window: [3000, 4000], width: 16, height: 16, reference: false}}\n"
      "  - {stage: vr.xray, label: xray, params: {width: 16, height: 16, reference: false}}\n"
      "  - {stage: vr.xray, label: xhu, params: {window: [-1024, 3071], width: 16, height: 16, reference: false}}\n";
  const auto runs = testutil::runYaml(yaml, "units", "warn", "runs.csv");
  ASSERT_EQ(runs.rows.size(), 1u);
  const std::string msg = runs.cell(0, "message");
  EXPECT_NE(msg.find("thesis: the data range [-1024, 1200] is not within transfer: cthead's units (CThead data units, "
                     "0..3272): for CT in Hounsfield units use transfer: ct_hu"),
            std::string::npos)
      << msg;
  EXPECT_EQ(msg.find("hu:"), std::string::npos) << msg;
  EXPECT_NE(msg.find("mip: window [3000, 4000] misses the data range [-1024, 1200]"), std::string::npos) << msg;
  EXPECT_NE(msg.find("xray: the data has negative values (minimum -1024)"), std::string::npos) << msg;
  EXPECT_EQ(msg.find("xhu:"), std::string::npos) << msg;
}

TEST(DataUnits, LevelWidthIsTheSameWindowAndSoftTissuePresetSeesSoftTissue) {
  const auto dir = testutil::freshDir("units", "lwdata");
  const Volume<int16_t> v = ctHead();
  {
    std::ofstream f(dir / "ct.raw", std::ios::binary);
    f.write(reinterpret_cast<const char*>(v.data()), std::streamsize(v.size() * sizeof(int16_t)));
  }
  const std::string head =
      "experiment: tests/units\ndatasets:\n  ct: {stage: source.raw, params: {path: " + (dir / "ct.raw").string() +
      ", dims: [24, 24, 24], type: int16, spacing: [0.96, 0.96, 1.5]}}\nsteps:\n";
  const std::string yaml =
      head +
      "  - {stage: vr.mip, label: range, params: {window: [-160, 240], width: 16, height: 16, reference: false}}\n"
      "  - {stage: vr.mip, label: lw, params: {level_width: [40, 400], width: 16, height: 16, reference: false}}\n"
      "  - {stage: vr.levoy, label: soft, params: {transfer: ct_hu_soft_tissue, view: [0, 0, 0], width: 16, height: "
      "16, reference: false}}\n";
  const auto runs = testutil::runYaml(yaml, "units", "lw", "runs.csv");
  ASSERT_EQ(runs.rows.size(), 1u);
  EXPECT_EQ(runs.cell(0, "message"), "") << "no preset or window warning on HU data";
  const auto images =
      std::filesystem::temp_directory_path() / ("voxlab_units_" + std::to_string(::getpid())) / "lw" / "out" / "images";
  const std::string range = testutil::fileBytes(images / "p0000_ct_range.png");
  EXPECT_FALSE(range.empty());
  EXPECT_EQ(range, testutil::fileBytes(images / "p0000_ct_lw.png"));
  // Both windows given: a clear error on the point, not a silent choice.
  int rc = 0;
  const auto both = testutil::runYaml(
      head + "  - {stage: vr.mip, label: m, params: {window: [0, 1], level_width: [40, 400], width: 8, height: 8}}\n",
      "units", "both", "runs.csv", &rc);
  ASSERT_EQ(both.rows.size(), 1u);
  EXPECT_EQ(both.cell(0, "status"), "failed");
  EXPECT_NE(both.cell(0, "message").find("window and level_width: give one of them"), std::string::npos)
      << both.cell(0, "message");
}
