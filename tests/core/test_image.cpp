// Tests for voxlab::Image (pixel layout, PNG/EXR round trips, errors) and image metrics.
#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <limits>
#include <random>
#include <string>

#include "core/error.h"
#include "core/image_oiio.h"
#include "metrics/image_error.h"

using namespace voxlab;

// What this file takes from the metrics (voxlab::metrics).
using voxlab::metrics::compareImages;
using voxlab::metrics::contactSheet;
using voxlab::metrics::ImageError;
namespace fs = std::filesystem;

namespace {

fs::path scratchDir(const std::string& name) {
  fs::path d = fs::temp_directory_path() / ("voxlab_test_image_" + std::to_string(::getpid())) / name;
  fs::remove_all(d);
  return d;
}

/// Removes a scratch directory and its per-process parent once that is empty.
void cleanup(const fs::path& dir) {
  std::error_code ec;
  fs::remove_all(dir, ec);
  fs::remove(dir.parent_path(), ec);  // fails harmlessly while other scratch dirs remain
}

std::string fileBytes(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  return std::string(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
}

}  // namespace

TEST(Image, LayoutAndAccessors) {
  Image im(7, 3, true);
  EXPECT_EQ(im.width(), 7);
  EXPECT_EQ(im.height(), 3);
  EXPECT_TRUE(im.hasDepth());
  EXPECT_EQ(im.channels(), 5);
  EXPECT_EQ(im.pixel(1, 0) - im.pixel(0, 0), 5);
  EXPECT_EQ(im.pixel(0, 1) - im.pixel(0, 0), 35);
  EXPECT_EQ(im.pixel(0, 0)[0], 0.0f);  // transparent black
  im.setRGBA(2, 1, 0.1f, 0.2f, 0.3f, 0.4f);
  im.setDepth(2, 1, 7.5f);
  float rgba[4];
  im.getRGBA(2, 1, rgba);
  EXPECT_EQ(rgba[0], 0.1f);
  EXPECT_EQ(rgba[3], 0.4f);
  EXPECT_EQ(im.depth(2, 1), 7.5f);
  EXPECT_EQ(im.pixel(2, 1)[4], 7.5f);
  // The pointer is the ImageBuf's own memory.
  EXPECT_EQ(static_cast<const float*>(imageBuf(im).localpixels()), im.pixel(0, 0));
  EXPECT_EQ(imageBuf(im).spec().nchannels, 5);
  EXPECT_EQ(imageBuf(im).spec().channelnames[4], "Z");

  im.fill(1, 0.5f, 0.25f, 1, 3);
  EXPECT_EQ(im.pixel(6, 2)[1], 0.5f);
  EXPECT_EQ(im.depth(6, 2), 3.0f);

  Image plain(4, 4);
  EXPECT_FALSE(plain.hasDepth());
  EXPECT_EQ(plain.channels(), 4);
  EXPECT_EQ(plain.depth(1, 1), 0.0f);
  EXPECT_THROW(plain.setDepth(0, 0, 1), InputError);
  EXPECT_THROW(Image(-1, 3), InputError);
  EXPECT_TRUE(Image().empty());
}

TEST(Image, CopyIsDeepAndMoveEmptiesSource) {
  Image a(3, 2, true);
  a.fill(0.2f, 0.3f, 0.4f, 1, 9);
  Image b = a;
  b.setRGBA(0, 0, 1, 1, 1, 1);
  EXPECT_EQ(a.pixel(0, 0)[0], 0.2f);
  EXPECT_EQ(b.pixel(1, 1)[4], 9.0f);
  Image c = std::move(b);
  EXPECT_EQ(c.pixel(0, 0)[0], 1.0f);
  EXPECT_EQ(b.width(), 0);  // NOLINT(bugprone-use-after-move): documented moved-from state
  b = a;
  EXPECT_EQ(b.width(), 3);
  EXPECT_TRUE(b.hasDepth());
  c = a;
  EXPECT_EQ(c.pixel(0, 0)[0], 0.2f);
}

TEST(Image, PngRoundTripIsExact8Bit) {
  const int w = 17, h = 5;
  Image im(w, h);
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      int k = (x * 37 + y * 101) % 256;
      // Straight alpha, including alpha 0 and 0.5 under bright colours: no premultiplication.
      im.setRGBA(x, y, float(k) / 255.0f, float(255 - k) / 255.0f, float((k * 7) % 256) / 255.0f,
                 float((x * 51) % 256) / 255.0f);
    }
  const fs::path dir = scratchDir("png");
  const fs::path file = dir / "nested" / "deeper" / "a.png";  // parents do not exist yet
  im.write(file.string());
  ASSERT_TRUE(fs::exists(file));
  Image back = Image::read(file.string());
  ASSERT_EQ(back.width(), w);
  ASSERT_EQ(back.height(), h);
  EXPECT_FALSE(back.hasDepth());
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x)
      for (int c = 0; c < 4; ++c) ASSERT_EQ(back.pixel(x, y)[c], im.pixel(x, y)[c]) << x << "," << y << " c" << c;

  // Deterministic bytes, and no temporary files left behind.
  const fs::path file2 = dir / "nested" / "deeper" / "b.png";
  im.write(file2.string());
  EXPECT_EQ(fileBytes(file), fileBytes(file2));
  int entries = 0;
  for (const auto& e : fs::directory_iterator(file.parent_path())) {
    (void)e;
    ++entries;
  }
  EXPECT_EQ(entries, 2);
  cleanup(dir);
}

TEST(Image, PngClampsAndRounds) {
  Image im(4, 1);
  im.setRGBA(0, 0, -0.2f, 1.7f, 0.5f, 1.0f);             // 0.5*255 = 127.5 rounds up to 128
  im.setRGBA(1, 0, std::nanf(""), 0.25f, 0.003f, 1.0f);  // NaN -> 0; 63.75 -> 64; 0.765 -> 1
  im.setRGBA(2, 0, 0.0f, 1.0f, 0.999f, 0.0f);
  im.setRGBA(3, 0, 0.002f, 0.0019f, 0.998f, 1.0f);  // 0.51 -> 1; 0.4845 -> 0; 254.49 -> 254
  const fs::path dir = scratchDir("pngclamp");
  im.write((dir / "c.png").string());
  Image back = Image::read((dir / "c.png").string());
  auto byte = [&](int x, int c) { return int(std::lround(back.pixel(x, 0)[c] * 255.0f)); };
  EXPECT_EQ(byte(0, 0), 0);
  EXPECT_EQ(byte(0, 1), 255);
  EXPECT_EQ(byte(0, 2), 128);
  EXPECT_EQ(byte(1, 0), 0);
  EXPECT_EQ(byte(1, 1), 64);
  EXPECT_EQ(byte(1, 2), 1);
  EXPECT_EQ(byte(2, 2), 255);
  EXPECT_EQ(byte(2, 3), 0);
  EXPECT_EQ(byte(3, 0), 1);
  EXPECT_EQ(byte(3, 1), 0);
  EXPECT_EQ(byte(3, 2), 254);
  cleanup(dir);
}

TEST(Image, ExrRoundTripIsExactIncludingDepth) {
  const int w = 9, h = 6;
  Image im(w, h, true);
  std::mt19937 rng(7);
  std::uniform_real_distribution<float> U(-3.0f, 5.0f);
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      float* p = im.pixel(x, y);
      for (int c = 0; c < 5; ++c) p[c] = U(rng);
    }
  im.setDepth(0, 0, std::numeric_limits<float>::infinity());
  im.setDepth(1, 0, 1e-30f);
  const fs::path dir = scratchDir("exr");
  const fs::path file = dir / "d.EXR";  // extension is case-insensitive
  im.write(file.string());
  Image back = Image::read(file.string());
  ASSERT_EQ(back.width(), w);
  ASSERT_EQ(back.height(), h);
  ASSERT_TRUE(back.hasDepth());
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x)
      for (int c = 0; c < 5; ++c) ASSERT_EQ(back.pixel(x, y)[c], im.pixel(x, y)[c]) << x << "," << y << " c" << c;

  Image nodepth(3, 2);
  nodepth.fill(0.1f, 0.2f, 0.3f, 0.4f);
  nodepth.write((dir / "n.exr").string());
  Image back2 = Image::read((dir / "n.exr").string());
  EXPECT_FALSE(back2.hasDepth());
  EXPECT_EQ(back2.pixel(2, 1)[3], 0.4f);
  cleanup(dir);
}

TEST(Image, ErrorsNameTheFile) {
  Image im(2, 2);
  const fs::path dir = scratchDir("err");
  try {
    im.write((dir / "x.bmpx").string());
    FAIL() << "expected InputError";
  } catch (const InputError& e) { EXPECT_NE(std::string(e.what()).find("x.bmpx"), std::string::npos) << e.what(); }
  try {
    Image::read((dir / "missing.png").string());
    FAIL() << "expected InputError";
  } catch (const InputError& e) { EXPECT_NE(std::string(e.what()).find("missing.png"), std::string::npos) << e.what(); }
  EXPECT_THROW(im.write("/proc/voxlab-no-such-dir/x.png"), InputError);
  EXPECT_THROW(Image().write((dir / "empty.png").string()), InputError);
  cleanup(dir);
}

TEST(Image, FromImageBufMapsChannels) {
  OIIO::ImageSpec spec(2, 1, 3, OIIO::TypeDesc::FLOAT);  // RGB, no alpha
  OIIO::ImageBuf buf(spec);
  float px[3] = {0.25f, 0.5f, 0.75f};
  buf.setpixel(1, 0, px);
  Image im = imageFromBuf(buf);
  EXPECT_EQ(im.pixel(1, 0)[2], 0.75f);
  EXPECT_EQ(im.pixel(1, 0)[3], 1.0f);
  EXPECT_FALSE(im.hasDepth());
}

TEST(ImageError, KnownValues) {
  Image a(10, 10), ref(10, 10);
  a.fill(0.5f, 0.5f, 0.5f, 1);
  ref.fill(0.5f, 0.5f, 0.5f, 1);
  ImageError same = compareImages(a, ref);
  EXPECT_EQ(same.rmse, 0);
  EXPECT_TRUE(std::isinf(same.psnr_db));
  EXPECT_EQ(same.pixels, 100u);

  // One channel of one pixel off by 0.25: MSE = 0.0625 / 300.
  a.pixel(3, 4)[1] = 0.75f;
  ImageError e = compareImages(a, ref);
  EXPECT_NEAR(e.rmse, std::sqrt(0.0625 / 300), 1e-12);
  EXPECT_NEAR(e.psnr_db, 10 * std::log10(300 / 0.0625), 1e-9);
  EXPECT_DOUBLE_EQ(e.max_abs, 0.25);

  // A uniform offset of 0.1 on every RGB channel: RMSE 0.1, PSNR 20 dB.
  Image b = ref;
  for (int y = 0; y < 10; ++y)
    for (int x = 0; x < 10; ++x)
      for (int c = 0; c < 3; ++c) b.pixel(x, y)[c] = 0.625f;  // +0.125 exactly
  ImageError u = compareImages(b, ref);
  EXPECT_DOUBLE_EQ(u.rmse, 0.125);
  EXPECT_NEAR(u.psnr_db, 20 * std::log10(8.0), 1e-12);

  // Alpha only counts when asked.
  Image c = ref;
  c.pixel(0, 0)[3] = 0.0f;
  EXPECT_EQ(compareImages(c, ref).rmse, 0);
  EXPECT_NEAR(compareImages(c, ref, true).rmse, std::sqrt(1.0 / 400), 1e-12);

  EXPECT_THROW(compareImages(Image(3, 3), Image(3, 4)), InputError);
}

TEST(ImageError, ContactSheetTiles) {
  Image a(2, 2), b(3, 1), c(1, 1);
  a.fill(1, 0, 0, 1);
  b.fill(0, 1, 0, 1);
  c.fill(0, 0, 1, 1);
  Image s = contactSheet({&a, &b, nullptr, &c}, 2);
  ASSERT_EQ(s.width(), 6);
  ASSERT_EQ(s.height(), 4);
  EXPECT_EQ(s.pixel(1, 1)[0], 1.0f);  // a at (0,0)
  EXPECT_EQ(s.pixel(5, 0)[1], 1.0f);  // b at (3,0)
  EXPECT_EQ(s.pixel(5, 1)[3], 0.0f);  // below b: empty
  EXPECT_EQ(s.pixel(0, 2)[3], 0.0f);  // null cell
  EXPECT_EQ(s.pixel(3, 2)[2], 1.0f);  // c at (3,2)
  EXPECT_THROW(contactSheet({&a}, 0), InputError);
  EXPECT_TRUE(contactSheet({}, 3).empty());
}
