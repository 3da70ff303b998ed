// Image outputs of a run: outputs.images png | exr | both | none and png_bits 8 | 16. EXR keeps
// what PNG cannot (signed normal components, depth); every file is byte-identical whatever the
// thread count.
#include <gtest/gtest.h>

#include <OpenImageIO/imageio.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <iterator>

#include "config_test_util.h"
#include "core/error.h"
#include "core/image.h"

using namespace voxlab;
namespace fs = std::filesystem;

namespace {

// A sphere of radius 20 in the 64^3 world box, seen along z: the geometry image holds its unit
// normals (components from -1 to 1) and the depth of every hit.
std::string sphereConfig(const std::string& outputs) {
  return "experiment: tests/image_outputs\n"
         "datasets:\n  ball: {stage: source.sphere, params: {radius: 20}}\n"
         "steps:\n  - {stage: dsr.render, label: dsr, params: {threshold: 0, width: 48, height: 48, view: [0, 0, 0]}}\n"
         "outputs: " +
         outputs + "\n";
}

/// Runs the sphere config with `outputs` into a fresh folder; returns the run folder.
fs::path runSphere(const std::string& outputs, const std::string& name, const std::string& threads = "1") {
  const fs::path dir = testutil::freshDir("image_outputs", name);
  std::ofstream(dir / "c.yaml") << sphereConfig(outputs);
  std::string err;
  EXPECT_EQ(testutil::runCli({"run", (dir / "c.yaml").string(), "--no-progress", "--threads", threads, "--out",
                              (dir / "out").string()},
                             &err),
            0)
      << err;
  return dir / "out";
}

std::string bytes(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  return std::string(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
}

std::vector<std::string> imageFiles(const fs::path& run) {
  std::vector<std::string> v;
  for (const auto& e : fs::directory_iterator(run / "images")) v.push_back(e.path().filename().string());
  std::sort(v.begin(), v.end());
  return v;
}

}  // namespace

TEST(ImageOutputs, ExrKeepsSignedNormalsAndDepthOfTheGeometryImage) {
  const fs::path run = runSphere("{images: exr}", "exr");
  const fs::path exr = run / "images" / "p0000_ball_dsr_geometry.exr";
  ASSERT_TRUE(fs::exists(exr));
  EXPECT_FALSE(fs::exists(run / "images" / "p0000_ball_dsr_geometry.png"));  // exr only

  // Read back with OIIO itself, not through voxlab's reader.
  auto in = OIIO::ImageInput::open(exr.string());
  ASSERT_TRUE(in) << OIIO::geterror();
  const OIIO::ImageSpec spec = in->spec();
  ASSERT_EQ(spec.nchannels, 5);
  EXPECT_EQ(spec.format, OIIO::TypeDesc::FLOAT);
  EXPECT_EQ(spec.channelnames[4], "Z");
  std::vector<float> px(size_t(spec.width) * size_t(spec.height) * 5);
  ASSERT_TRUE(in->read_image(0, 0, 0, 5, OIIO::TypeDesc::FLOAT, px.data()));
  float min_n = 1, zmin = 1e30f, zmax = -1e30f;
  int hits = 0;
  for (size_t i = 0; i < px.size(); i += 5) {
    if (px[i + 3] < 0.5f) continue;  // A = hit
    ++hits;
    min_n = std::min({min_n, px[i], px[i + 1], px[i + 2]});
    const float len = std::sqrt(px[i] * px[i] + px[i + 1] * px[i + 1] + px[i + 2] * px[i + 2]);
    EXPECT_NEAR(len, 1.0f, 1e-3f);  // unit normals, not colours clamped to [0, 1]
    zmin = std::min(zmin, px[i + 4]);
    zmax = std::max(zmax, px[i + 4]);
  }
  ASSERT_GT(hits, 100);
  EXPECT_LT(min_n, -0.9f);  // the half of the sphere facing left / down has negative components
  // Orthographic depth runs from the pole facing the camera to the silhouette: about R = 20.
  EXPECT_GT(zmax - zmin, 16.0f);
  EXPECT_LT(zmax - zmin, 20.5f);
  EXPECT_GT(zmin, 1.0f);  // a real distance, not a value clamped to [0, 1]
}

TEST(ImageOutputs, BothWritesPngAndExrAndSixteenBitPngsHaveSixteenBits) {
  const fs::path run = runSphere("{images: both, png_bits: 16}", "both16");
  for (const char* f : {"p0000_ball_dsr_image.png", "p0000_ball_dsr_image.exr", "p0000_ball_dsr_geometry.png",
                        "p0000_ball_dsr_geometry.exr"})
    EXPECT_TRUE(fs::exists(run / "images" / f)) << f;
  auto in = OIIO::ImageInput::open((run / "images" / "p0000_ball_dsr_image.png").string());
  ASSERT_TRUE(in);
  EXPECT_EQ(in->spec().format, OIIO::TypeDesc::UINT16);
  // The PNG holds the float image to 1/65535: no step of 1/255 between neighbouring levels.
  const Image png = Image::read((run / "images" / "p0000_ball_dsr_image.png").string());
  const Image exr = Image::read((run / "images" / "p0000_ball_dsr_image.exr").string());
  float worst = 0;
  for (int y = 0; y < exr.height(); ++y)
    for (int x = 0; x < exr.width(); ++x)
      for (int c = 0; c < 4; ++c)
        worst = std::max(worst, std::fabs(std::clamp(exr.pixel(x, y)[c], 0.0f, 1.0f) - png.pixel(x, y)[c]));
  EXPECT_LE(worst, 0.5f / 65535.0f + 1e-7f);
  // resolved.yaml records what was written
  const std::string resolved = bytes(run / "resolved.yaml");
  EXPECT_NE(resolved.find("images: both"), std::string::npos);
  EXPECT_NE(resolved.find("png_bits: 16"), std::string::npos);
}

TEST(ImageOutputs, NoneAndFalseWriteNoImagesAndTrueIsPng) {
  EXPECT_FALSE(fs::exists(runSphere("{images: none}", "none") / "images"));
  EXPECT_FALSE(fs::exists(runSphere("{images: false}", "false") / "images"));
  const fs::path run = runSphere("{images: true}", "true");
  EXPECT_EQ(imageFiles(run), (std::vector<std::string>{"p0000_ball_dsr_geometry.png", "p0000_ball_dsr_image.png"}));
  auto in = OIIO::ImageInput::open((run / "images" / "p0000_ball_dsr_image.png").string());
  ASSERT_TRUE(in);
  EXPECT_EQ(in->spec().format, OIIO::TypeDesc::UINT8);
}

TEST(ImageOutputs, EveryImageFileIsByteIdenticalWhateverTheThreadCount) {
  const fs::path one = runSphere("{images: both, png_bits: 16}", "threads1", "1");
  const fs::path two = runSphere("{images: both, png_bits: 16}", "threads2", "2");
  const auto files = imageFiles(one);
  ASSERT_EQ(files.size(), 4u);
  EXPECT_EQ(files, imageFiles(two));
  for (const auto& f : files) EXPECT_TRUE(bytes(one / "images" / f) == bytes(two / "images" / f)) << f;
}

TEST(ImageOutputs, ExrBytesDoNotDependOnOpenExrThreadsOrTime) {
  Image im(37, 29, true);  // not a multiple of OpenEXR's 16-line zip blocks
  for (int y = 0; y < im.height(); ++y)
    for (int x = 0; x < im.width(); ++x) {
      im.setRGBA(x, y, std::sin(0.3f * float(x)), -std::cos(0.2f * float(y)), 0.01f * float(x * y), 1);
      im.setDepth(x, y, 100.0f + float(x) - 0.5f * float(y));
    }
  const fs::path dir = testutil::freshDir("image_outputs", "exr_threads");
  int saved = 0;
  OIIO::getattribute("exr_threads", saved);
  OIIO::attribute("exr_threads", 1);
  im.write((dir / "a.exr").string());
  OIIO::attribute("exr_threads", 4);
  im.write((dir / "b.exr").string());
  OIIO::attribute("exr_threads", saved);
  EXPECT_TRUE(bytes(dir / "a.exr") == bytes(dir / "b.exr"));
  // No time or host in the header: the attributes are the image's own.
  auto in = OIIO::ImageInput::open((dir / "a.exr").string());
  ASSERT_TRUE(in);
  for (const auto& a : in->spec().extra_attribs) {
    const std::string n = a.name().string();
    EXPECT_TRUE(n.find("Date") == std::string::npos && n.find("Time") == std::string::npos &&
                n.find("capDate") == std::string::npos && n.find("Host") == std::string::npos)
        << n << " = " << in->spec().get_string_attribute(n);
  }
}

TEST(ImageOutputs, SixteenBitPngRoundTripIsExactTo65535Levels) {
  Image im(3, 1);
  im.setRGBA(0, 0, 0.5f, 1.0f / 65535.0f, 0.25f, 1);
  im.setRGBA(1, 0, -1, 2, 0.999f, 0);
  im.setRGBA(2, 0, 0.1f, 0.2f, 0.3f, 0.4f);
  const fs::path dir = testutil::freshDir("image_outputs", "png16");
  im.write((dir / "a.png").string(), 16);
  const Image back = Image::read((dir / "a.png").string());
  for (int x = 0; x < 3; ++x)
    for (int c = 0; c < 4; ++c) {
      const float v = std::clamp(im.pixel(x, 0)[c], 0.0f, 1.0f);
      EXPECT_EQ(back.pixel(x, 0)[c], std::floor(v * 65535.0f + 0.5f) / 65535.0f) << x << " " << c;
    }
  EXPECT_EQ(back.pixel(0, 0)[1], 1.0f / 65535.0f);  // below an 8-bit level: kept
  EXPECT_THROW(im.write((dir / "b.png").string(), 12), InputError);
}
