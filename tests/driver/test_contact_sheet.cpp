// Contact sheets (experiments/driver/report.cpp writeContactSheet): one PNG per table tiling the images
// of its rows with their labels, written by every run that writes images.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <unistd.h>

#include "cli.h"
#include "core/image.h"

using namespace voxlab;
namespace fs = std::filesystem;

namespace {

int runVoxlab(std::vector<std::string> args, std::string* err_text = nullptr) {
  args.insert(args.begin(), "voxlab");
  std::vector<char*> argv;
  for (auto& a : args) argv.push_back(a.data());
  std::ostringstream out, err;
  const int rc = driver::cliMain(int(argv.size()), argv.data(), out, err);
  if (err_text) *err_text = err.str();
  return rc;
}

const char* kConfig = R"(experiment: test/contact_sheet
datasets:
  ball: {stage: source.sphere, params: {dims: [24, 24, 24]}}
steps:
  - {stage: vr.mip, label: m, params: {width: 40, height: 30, reference: false}}
sweep:
  grid:
    m.view: [[0, 0, 0], [45, 45, 45], [0, 90, 0]]
outputs: {images: IMAGES}
tables:
  - name: views
    title: "MIP of a ball at three views"
    rows:
      - {label: "front · 0,0,0", where: {m.view: "[0, 0, 0]"}, column: m.render_ms}
      - {label: "oblique · 45,45,45", where: {m.view: "[45, 45, 45]"}, column: m.render_ms}
      - {label: "side · 0,90,0", where: {m.view: "[0, 90, 0]"}, column: m.render_ms}
  - name: counts
    title: "matrix tables have no row images"
    columns:
      - {header: rays, column: $.rays}
    rows:
      - {label: "front", where: {m.view: "[0, 0, 0]"}, step: m}
)";

fs::path writeConfig(const fs::path& dir, bool images) {
  std::string text = kConfig;
  text.replace(text.find("IMAGES"), 6, images ? "true" : "false");
  fs::create_directories(dir);
  const fs::path p = dir / "sheet.yaml";
  std::ofstream(p) << text;
  return p;
}

}  // namespace

TEST(ContactSheet, OnePngPerTableTilingItsRows) {
  const fs::path dir = fs::temp_directory_path() / ("voxlab_sheet_" + std::to_string(::getpid()));
  fs::remove_all(dir);
  std::string err;
  ASSERT_EQ(runVoxlab({"run", writeConfig(dir, true).string(), "--no-progress", "--out", (dir / "out").string()}, &err),
            0)
      << err;
  const fs::path sheet = dir / "out" / "views_sheet.png";
  ASSERT_TRUE(fs::exists(sheet));
  EXPECT_FALSE(fs::exists(dir / "out" / "counts_sheet.png"));
  const Image img = Image::read(sheet.string());
  // three 200-pixel thumbnails in one row (6-pixel padding), a 38-pixel title band, labels
  EXPECT_EQ(img.width(), 3 * (200 + 12));
  EXPECT_GT(img.height(), 200 + 38);
  // the thumbnails hold the images: the ball's MIP is bright at each tile's centre
  for (int k = 0; k < 3; ++k) {
    float px[4];
    img.getRGBA(k * 212 + 6 + 100, 38 + 6 + 100, px);
    EXPECT_GT(px[0], 0.3f) << k;
  }
  // deterministic: a second run gives the same bytes
  ASSERT_EQ(
      runVoxlab({"run", writeConfig(dir, true).string(), "--no-progress", "--out", (dir / "out2").string()}, &err), 0);
  std::ifstream a(sheet, std::ios::binary), b(dir / "out2" / "views_sheet.png", std::ios::binary);
  std::stringstream sa, sb;
  sa << a.rdbuf();
  sb << b.rdbuf();
  EXPECT_EQ(sa.str(), sb.str());
  // no images written: no sheet
  ASSERT_EQ(
      runVoxlab({"run", writeConfig(dir, false).string(), "--no-progress", "--out", (dir / "out3").string()}, &err), 0);
  EXPECT_FALSE(fs::exists(dir / "out3" / "views_sheet.png"));
  fs::remove_all(dir);
}
