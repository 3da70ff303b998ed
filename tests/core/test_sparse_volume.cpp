// Sparse volumes (core/sparse_volume.h): exact dense <-> sparse round trips, memory that follows
// the active voxels, refusals; and in the driver, a sparse source flowing to a dense-only stage
// through one recorded conversion, with the same result as the dense path.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>

#include "core/error.h"
#include "core/sparse_volume.h"
#include "driver/config_test_util.h"
#include "io/nrrd_reader.h"
#include "io/vdb_io.h"

using namespace voxlab;

namespace {

/// A spherical shell of signed distances (|d| < 2 active, background 3 outside the band) in a
/// 40^3 grid with anisotropic spacing and an origin: what a narrow band stores.
Volume<float> shell(int64_t& band) {
  Volume<float> v(40, 40, 40, {0.5, 0.5, 1}, {-3, 2, 1.5});
  band = 0;
  for (int64_t k = 0; k < 40; ++k)
    for (int64_t j = 0; j < 40; ++j)
      for (int64_t i = 0; i < 40; ++i) {
        const double d = std::sqrt(double((i - 20) * (i - 20) + (j - 19) * (j - 19) + (k - 18) * (k - 18))) - 12;
        const bool in_band = std::fabs(d) < 2;
        v.at(i, j, k) = in_band ? float(d) : (d < 0 ? -3.f : 3.f);
        band += in_band;
      }
  return v;
}

}  // namespace

TEST(SparseVolume, RoundTripIsExactOverTheActiveBox) {
  int64_t band = 0;
  const Volume<float> v = shell(band);
  const SparseVolume s = sparsify(AnyVolume(v), 3.0, 0.0, true);
  EXPECT_EQ(s.type(), VoxelType::f32);
  EXPECT_TRUE(s.isLevelSet());
  // The inside (-3) differs from the background: active too.
  int64_t inside = 0;
  for (size_t n = 0; n < v.size(); ++n) inside += v.data()[n] == -3.f;
  EXPECT_EQ(s.activeVoxels(), band + inside);
  EXPECT_EQ(s.spacing(), Vec3(0.5, 0.5, 1));
  EXPECT_EQ(s.origin(), Vec3(-3, 2, 1.5));
  Index3 lo, hi;
  s.activeBounds(lo, hi);
  ConversionStats st;
  const AnyVolume d = densify(s, &st);
  const auto& f = std::get<Volume<float>>(d);
  EXPECT_EQ(f.nx(), hi[0] - lo[0] + 1);
  EXPECT_EQ(st.bytes, int64_t(f.bytes()));
  EXPECT_EQ(f.origin(), Vec3(-3 + 0.5 * double(lo[0]), 2 + 0.5 * double(lo[1]), 1.5 + double(lo[2])));
  for (int64_t k = 0; k < f.nz(); ++k)
    for (int64_t j = 0; j < f.ny(); ++j)
      for (int64_t i = 0; i < f.nx(); ++i)
        ASSERT_EQ(f.at(i, j, k), v.at(i + lo[0], j + lo[1], k + lo[2])) << i << " " << j << " " << k;
  const auto [vlo, vhi] = s.range();
  EXPECT_EQ(vlo, -3);
  EXPECT_EQ(vhi, 3);
}

TEST(SparseVolume, MemoryFollowsTheBandNotTheBox) {
  // A plane in a 256^3 box: the dense volume is 16 MiB, the tree the plane's leaves (8 voxels
  // deep) and OpenVDB's fixed internal nodes.
  Volume<uint8_t> v(256, 256, 256);
  for (int64_t j = 0; j < 256; ++j)
    for (int64_t i = 0; i < 256; ++i) v.at(i, j, 100) = 200;
  const SparseVolume s = sparsify(AnyVolume(v), 0, 0);
  EXPECT_EQ(s.type(), VoxelType::u8);
  EXPECT_EQ(s.activeVoxels(), 256 * 256);
  EXPECT_LT(s.bytes(), int64_t(v.bytes()) / 10);
  const auto d = std::get<Volume<uint8_t>>(densify(s));
  EXPECT_EQ(d.nz(), 1);  // the active box is the plane
  EXPECT_EQ(d.at(7, 9, 0), 200);
}

TEST(SparseVolume, NanVoxelsAreRefusedWithTheirIndex) {
  Volume<float> v(4, 4, 4);
  v.at(1, 2, 3) = NAN;
  try {
    sparsify(AnyVolume(v), 0, 0);
    ADD_FAILURE() << "accepted";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("voxel (1, 2, 3) is NaN"), std::string::npos) << e.what();
  }
}

TEST(SparseVolume, EmptyGridDoesNotDensify) {
  const SparseVolume s = sparsify(AnyVolume(Volume<float>(8, 8, 8)), 0, 0);
  EXPECT_EQ(s.activeVoxels(), 0);
  EXPECT_THROW(densify(s), InputError);
}

// source.vdb hands its grid on sparse; iso.mc33 reads dense, so the driver densifies the active
// box once and reports it; iso.marching_cubes reads the grid itself (no conversion); both
// surfaces are the dense path's, triangle for triangle.
TEST(SparseVolume, SparseSourceFlowsToADenseStageThroughOneRecordedConversion) {
  namespace fs = std::filesystem;
  const fs::path dir = testutil::freshDir("sparse", "data");
  int64_t band = 0;
  const Volume<float> v = shell(band);
  io::writeVdb(v, (dir / "shell.vdb").string(), "shell", 3.f, 0.f, true);
  // The dense twin: the same active box, as source.vdb's densified box.
  const auto dense = std::get<Volume<float>>(densify(sparsify(AnyVolume(v), 3, 0)));
  io::writeNrrd(AnyVolume(dense), (dir / "shell.nrrd").string(), false);
  const std::string steps =
      "steps:\n  - {stage: iso.marching_cubes, label: mc, params: {threshold: 0}}\n"
      "  - {stage: iso.mc33, label: m33, params: {threshold: 0}}\n"
      "outputs: {volumes: vdb, images: false}\n";
  const auto s = testutil::runYaml("experiment: tests/sparse\ndatasets:\n  shell: {stage: source.vdb, params: {path: " +
                                       (dir / "shell.vdb").string() + "}}\n" + steps,
                                   "sparse", "vdb");
  const auto d =
      testutil::runYaml("experiment: tests/sparse\ndatasets:\n  shell: {stage: source.nrrd, params: {path: " +
                            (dir / "shell.nrrd").string() + "}}\n" + steps,
                        "sparse", "nrrd");
  ASSERT_EQ(s.rows.size(), 1u);
  ASSERT_EQ(s.cell(0, "status"), "ok") << s.cell(0, "message");
  EXPECT_EQ(testutil::num(s, 0, "source.voxels"), double(sparsify(AnyVolume(v), 3, 0).activeVoxels()));
  EXPECT_LT(testutil::num(s, 0, "source.voxels"), double(dense.size()));
  // A sparse volume is written as its grid (no dense detour) and reads back the same.
  const SparseVolume back = io::readSparseVdb((dir / "shell.vdb").string());
  io::writeSparseVdb(back, (dir / "again.vdb").string(), "again");
  const SparseVolume again = io::readSparseVdb((dir / "again.vdb").string(), "again");
  EXPECT_EQ(again.activeVoxels(), back.activeVoxels());
  EXPECT_EQ(again.bytes(), back.bytes());
  EXPECT_EQ(testutil::num(s, 0, "m33.densify_bytes"), double(dense.bytes()));
  EXPECT_EQ(s.cell(0, "mc.densify_bytes"), "") << "iso.marching_cubes reads the sparse volume itself";
  EXPECT_GT(testutil::num(s, 0, "mc.sparse_bricks_visited"), 0);
  EXPECT_EQ(s.cell(0, "m33.triangles"), d.cell(0, "m33.triangles"));
  EXPECT_GT(testutil::num(s, 0, "mc.triangles"), 1000);
  EXPECT_EQ(s.cell(0, "mc.triangles"), d.cell(0, "mc.triangles"));
  EXPECT_EQ(s.cell(0, "mc.vertices"), d.cell(0, "mc.vertices"));
  EXPECT_EQ(d.cell(0, "m33.densify_bytes"), "") << "no sparse producer, no conversion column";
}
