// Tests of the OpenVDB writer/reader: exact sparse round trip, bounding-box cropping with the
// origin following, tolerance, error messages. (No OpenVDB include here: see vdb_io.h.)
#include <gtest/gtest.h>

#include <filesystem>

#include <cmath>

#include "io/io_test_util.h"
#include "driver/config_test_util.h"
#include "io/vdb_io.h"

using namespace voxlab;
using namespace voxlab::io;
using voxlab::iotest::TempDir;
using voxlab::iotest::writeBytes;

namespace {

/// A ball of varying density in a 20×18×16 grid, zero elsewhere, plus the 8 corners set so the
/// active bounding box is the whole grid.
Volume<float> ballVolume(int64_t& nonzero) {
  Volume<float> v(20, 18, 16, {0.5, 0.75, 2}, {1, -2, 3.25});
  nonzero = 0;
  for (int64_t k = 0; k < v.nz(); ++k)
    for (int64_t j = 0; j < v.ny(); ++j)
      for (int64_t i = 0; i < v.nx(); ++i) {
        const double r = std::sqrt(double((i - 10) * (i - 10) + (j - 9) * (j - 9) + (k - 8) * (k - 8)));
        const bool corner = (i == 0 || i == v.nx() - 1) && (j == 0 || j == v.ny() - 1) && (k == 0 || k == v.nz() - 1);
        float val = r < 6 ? float(std::cos(r) * 3.7 + 0.001 * double(i)) : 0.f;
        if (corner) val = -float(i + j + k) - 0.5f;
        v.at(i, j, k) = val;
        if (val != 0.f) ++nonzero;
      }
  return v;
}

}  // namespace

TEST(VdbRoundTrip, ExactAndSparse) {
  TempDir tmp;
  int64_t nonzero = 0;
  const Volume<float> v = ballVolume(nonzero);
  const std::string f = tmp.file("ball.vdb");
  const int64_t active = writeVdb(v, f);
  EXPECT_EQ(active, nonzero);
  EXPECT_LT(active, int64_t(v.size()) / 2);  // sparse: background voxels are not stored
  const auto grids = listVdbGrids(f);
  ASSERT_EQ(grids.size(), 1u);
  EXPECT_EQ(grids[0].name, "density");
  EXPECT_TRUE(grids[0].is_float);
  EXPECT_EQ(grids[0].active_voxels, nonzero);

  const Volume<float> w = readVdb(f);
  EXPECT_EQ(w.dims(), v.dims());
  EXPECT_EQ(w.spacing(), v.spacing());
  EXPECT_EQ(w.origin(), v.origin());
  EXPECT_EQ(w.values(), v.values());  // every voxel bit-for-bit equal
  EXPECT_EQ(readVdb(f, "density").values(), v.values());
}

TEST(VdbRoundTrip, BoundingBoxCropMovesOrigin) {
  TempDir tmp;
  Volume<float> v(16, 12, 10, {2, 2, 2}, {-5, 0, 7});
  for (int64_t k = 2; k <= 4; ++k)
    for (int64_t j = 3; j <= 7; ++j)
      for (int64_t i = 5; i <= 9; ++i) v.at(i, j, k) = float(i * 100 + j * 10 + k);
  const std::string f = tmp.file("crop.vdb");
  EXPECT_EQ(writeVdb(v, f, "block", 0.f, 0.f, true), 5 * 5 * 3);
  const Volume<float> w = readVdb(f, "block");
  EXPECT_EQ(w.dims(), (Index3{5, 5, 3}));
  EXPECT_EQ(w.origin(), v.indexToWorld({5, 3, 2}));
  for (int64_t k = 0; k < 3; ++k)
    for (int64_t j = 0; j < 5; ++j)
      for (int64_t i = 0; i < 5; ++i) ASSERT_EQ(w.at(i, j, k), v.at(i + 5, j + 3, k + 2));
}

TEST(VdbRoundTrip, ToleranceAndBackground) {
  TempDir tmp;
  Volume<float> v(8, 8, 8);
  for (auto& x : v.values()) x = 1.f;
  v.at(0, 0, 0) = 1.05f;  // within tolerance of the background 1: inactive
  v.at(7, 7, 7) = 3.f;
  v.at(2, 3, 4) = 0.5f;
  const std::string f = tmp.file("tol.vdb");
  EXPECT_EQ(writeVdb(v, f, "density", 1.f, 0.1f), 2);
  const Volume<float> w = readVdb(f);
  EXPECT_EQ(w.dims(), (Index3{6, 5, 4}));
  EXPECT_EQ(w.at(0, 0, 0), 0.5f);
  EXPECT_EQ(w.at(5, 4, 3), 3.f);
  EXPECT_EQ(w.at(1, 1, 1), 1.f);
}

TEST(VdbErrors, Messages) {
  TempDir tmp;
  EXPECT_INPUT_ERROR(readVdb(tmp.file("none.vdb")), tmp.file("none.vdb") + ": file not found");
  Volume<float> v(4, 4, 4);
  v.at(1, 2, 3) = 5;
  const std::string f = tmp.file("d.vdb");
  writeVdb(v, f);
  EXPECT_INPUT_ERROR(readVdb(f, "temperature"), f + ": no grid named 'temperature' (grids present: 'density')");
  const std::string e = tmp.file("empty.vdb");
  EXPECT_EQ(writeVdb(Volume<float>(4, 4, 4), e, "fog"), 0);
  EXPECT_INPUT_ERROR(readVdb(e), e + ": grid 'fog' has no active voxels");
  v.at(0, 0, 1) = std::nanf("");
  EXPECT_INPUT_ERROR(writeVdb(v, f),
                     f + ": voxel (0, 0, 1) is NaN; OpenVDB cannot store it (replace non-finite values first)");
  writeBytes(tmp.file("junk.vdb"), std::string(64, 'j'));
  EXPECT_THROW(readVdb(tmp.file("junk.vdb")), InputError);
}

// configs/examples/vdb_level_set.yaml: the committed narrow-band level set of fig_5_7b read back
// through source.vdb tiles into a closed surface.
TEST(VdbExample, CommittedLevelSetReadsBackClosed) {
  if (!std::filesystem::exists("results/thesis/fig_5_7b/bunny_in_cthead.vdb"))
    GTEST_SKIP() << "results/thesis/fig_5_7b/bunny_in_cthead.vdb not found";
  const auto t = voxlab::testutil::runQuick("configs/examples/vdb_level_set.yaml", "vdb_level_set");
  ASSERT_EQ(t.rows.size(), 1u);
  ASSERT_EQ(t.cell(0, "status"), "ok") << t.cell(0, "message");
  EXPECT_EQ(voxlab::testutil::num(t, 0, "topo.watertight"), 1);
  EXPECT_EQ(voxlab::testutil::num(t, 0, "topo.components"), 1);
  EXPECT_GT(voxlab::testutil::num(t, 0, "mc.triangles"), 10000);
}

TEST(VdbHostile, ATruncatedFileIsRefusedQuicklyWithABoundedMessage) {
  TempDir tmp;
  Volume<float> v(40, 40, 40);
  for (int64_t k = 0; k < 40; ++k)
    for (int64_t j = 0; j < 40; ++j)
      for (int64_t i = 0; i < 40; ++i) v.at(i, j, k) = float((i * 7 + j * 3 + k) % 11) + 0.5f;
  const std::string f = tmp.file("t.vdb");
  writeVdb(v, f);
  const auto full = std::filesystem::file_size(f);
  for (double keep : {0.5, 0.9}) {
    std::filesystem::copy_file(f, tmp.file("cut.vdb"), std::filesystem::copy_options::overwrite_existing);
    std::filesystem::resize_file(tmp.file("cut.vdb"), uintmax_t(double(full) * keep));
    try {
      readVdb(tmp.file("cut.vdb"));
      ADD_FAILURE() << "expected InputError";
    } catch (const InputError& e) {
      const std::string m = e.what();
      EXPECT_NE(m.find("(truncated or corrupt)"), std::string::npos) << m;
      EXPECT_LT(m.size(), 500u);
    }
  }
}
