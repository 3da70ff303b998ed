// Tests of the raw (headerless) reader: slice stacks and single files in both byte orders,
// header bytes, exact size / missing-file messages, the non-finite policy, the real CThead.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "io/io_test_util.h"
#include "io/raw_reader.h"

using namespace voxlab;
using namespace voxlab::io;
using voxlab::iotest::putValue;
using voxlab::iotest::TempDir;
using voxlab::iotest::writeBytes;

namespace {

int16_t pattern16(int64_t i, int64_t j, int64_t k) { return int16_t(i * 1000 - j * 77 + k * 3001 - 5000); }

}  // namespace

TEST(RawReader, BigEndianUint16SliceStack) {
  TempDir tmp;
  const int64_t nx = 5, ny = 4, nz = 3;
  for (int64_t k = 0; k < nz; ++k) {
    std::string bytes;
    for (int64_t j = 0; j < ny; ++j)
      for (int64_t i = 0; i < nx; ++i) putValue<uint16_t>(bytes, uint16_t(i + 10 * j + 100 * k + 60000), true);
    writeBytes(tmp.file("s." + std::to_string(k + 1)), bytes);
  }
  RawOptions o;
  o.path = tmp.file("s.%d");
  o.nx = nx, o.ny = ny, o.nz = nz;
  o.type = VoxelType::u16;
  o.big_endian = true;
  o.spacing = {1, 1, 2};
  o.origin = {-3, 4, 0.5};
  AnyVolume any = readRaw(o);
  ASSERT_EQ(typeOf(any), VoxelType::u16);
  const auto& v = std::get<Volume<uint16_t>>(any);
  EXPECT_EQ(v.dims(), (Index3{nx, ny, nz}));
  EXPECT_EQ(v.spacing(), Vec3(1, 1, 2));
  EXPECT_EQ(v.origin(), Vec3(-3, 4, 0.5));
  for (int64_t k = 0; k < nz; ++k)
    for (int64_t j = 0; j < ny; ++j)
      for (int64_t i = 0; i < nx; ++i) ASSERT_EQ(v.at(i, j, k), uint16_t(i + 10 * j + 100 * k + 60000));
}

TEST(RawReader, LittleEndianInt16SlicesWithHeaderBytesFirstAndStep) {
  TempDir tmp;
  const int64_t nx = 7, ny = 3, nz = 4;
  // Files img000.raw, img002.raw, img004.raw, img006.raw, each with a 12-byte header.
  for (int64_t k = 0; k < nz; ++k) {
    std::string bytes(12, '\x7f');
    for (int64_t j = 0; j < ny; ++j)
      for (int64_t i = 0; i < nx; ++i) putValue<int16_t>(bytes, pattern16(i, j, k), false);
    writeBytes(tmp.file("img" + std::string(k * 2 < 10 ? "00" : "0") + std::to_string(k * 2) + ".raw"), bytes);
  }
  RawOptions o;
  o.path = tmp.file("img%03d.raw");
  o.nx = nx, o.ny = ny, o.nz = nz;
  o.type = VoxelType::i16;
  o.header_bytes = 12;
  o.slice_first = 0;
  o.slice_step = 2;
  const auto v = std::get<Volume<int16_t>>(readRaw(o));
  for (int64_t k = 0; k < nz; ++k)
    for (int64_t j = 0; j < ny; ++j)
      for (int64_t i = 0; i < nx; ++i) ASSERT_EQ(v.at(i, j, k), pattern16(i, j, k));
}

TEST(RawReader, SingleFileFloatBothEndiannessesWithHeader) {
  TempDir tmp;
  const int64_t nx = 6, ny = 5, nz = 4;
  for (bool big : {false, true}) {
    std::string bytes = "HEADER!!";
    for (int64_t k = 0; k < nz; ++k)
      for (int64_t j = 0; j < ny; ++j)
        for (int64_t i = 0; i < nx; ++i) putValue<float>(bytes, float(i) * 0.25f - float(j * k) + 1e-3f, big);
    const std::string f = tmp.file(big ? "be.raw" : "le.raw");
    writeBytes(f, bytes);
    RawOptions o;
    o.path = f;
    o.nx = nx, o.ny = ny, o.nz = nz;
    o.type = VoxelType::f32;
    o.big_endian = big;
    o.header_bytes = 8;
    const auto v = std::get<Volume<float>>(readRaw(o));
    for (int64_t k = 0; k < nz; ++k)
      for (int64_t j = 0; j < ny; ++j)
        for (int64_t i = 0; i < nx; ++i) ASSERT_EQ(v.at(i, j, k), float(i) * 0.25f - float(j * k) + 1e-3f);
  }
}

TEST(RawReader, SingleFileUint8) {
  TempDir tmp;
  std::string bytes;
  for (int n = 0; n < 4 * 3 * 2; ++n) bytes += char(n * 10);
  writeBytes(tmp.file("u8.raw"), bytes);
  RawOptions o;
  o.path = tmp.file("u8.raw");
  o.nx = 4, o.ny = 3, o.nz = 2;
  o.type = VoxelType::u8;
  const auto v = std::get<Volume<uint8_t>>(readRaw(o));
  EXPECT_EQ(v.at(3, 2, 1), 230);
  EXPECT_EQ(v.at(1, 0, 0), 10);
}

TEST(RawReader, ExpandSlicePattern) {
  EXPECT_EQ(expandSlicePattern("CThead.%d", 7), "CThead.7");
  EXPECT_EQ(expandSlicePattern("/a/b%03d.raw", 7), "/a/b007.raw");
  EXPECT_EQ(expandSlicePattern("100%%_%d", -2), "100%_-2");
  EXPECT_THROW(expandSlicePattern("a%s", 1), InputError);
  EXPECT_THROW(expandSlicePattern("a%d_%d", 1), InputError);
}

TEST(RawErrors, WrongSliceSizeExactMessage) {
  TempDir tmp;
  writeBytes(tmp.file("CT.1"), std::string(131072, '\0'));
  writeBytes(tmp.file("CT.2"), std::string(65536, '\0'));
  RawOptions o;
  o.path = tmp.file("CT.%d");
  o.nx = 256, o.ny = 256, o.nz = 2;
  o.type = VoxelType::u16;
  o.big_endian = true;
  EXPECT_INPUT_ERROR(readRaw(o), tmp.file("CT.2") + ": expected 131072 bytes for 256×256 uint16, found 65536");
}

TEST(RawErrors, WrongSingleFileSizeExactMessage) {
  TempDir tmp;
  writeBytes(tmp.file("head.raw"), std::string(65536, '\0'));
  RawOptions o;
  o.path = tmp.file("head.raw");
  o.nx = 256, o.ny = 256, o.nz = 113;
  o.type = VoxelType::u16;
  o.header_bytes = 4;
  EXPECT_INPUT_ERROR(readRaw(o), tmp.file("head.raw") +
                                     ": expected 14811140 bytes for 256×256×113 uint16 (+4 header bytes), found 65536");
}

TEST(RawErrors, MissingFileAndMissingSlice) {
  TempDir tmp;
  RawOptions o;
  o.path = tmp.file("nothing.raw");
  o.nx = 2, o.ny = 2, o.nz = 2;
  o.type = VoxelType::u8;
  EXPECT_INPUT_ERROR(readRaw(o), tmp.file("nothing.raw") + ": file not found");

  writeBytes(tmp.file("sl.1"), std::string(4, '\0'));
  o.path = tmp.file("sl.%d");
  EXPECT_INPUT_ERROR(readRaw(o), tmp.file("sl.2") + ": file not found");
}

TEST(RawErrors, NonPositiveDimensions) {
  RawOptions o;
  o.path = "x.raw";
  o.nx = 0, o.ny = 2, o.nz = 2;
  EXPECT_INPUT_ERROR(readRaw(o), "x.raw: raw dimensions must be positive, got 0×2×2");
}

TEST(RawErrors, NaNVoxelIsRejectedUnlessReplacementIsAskedFor) {
  TempDir tmp;
  const int64_t n = 6;
  std::string bytes;
  for (int64_t k = 0; k < n; ++k)
    for (int64_t j = 0; j < n; ++j)
      for (int64_t i = 0; i < n; ++i) {
        float v = float(i + j + k);
        if (i == 3 && j == 4 && k == 5) v = std::numeric_limits<float>::quiet_NaN();
        if (i == 5 && j == 5 && k == 5) v = -std::numeric_limits<float>::infinity();
        putValue<float>(bytes, v, false);
      }
  const std::string f = tmp.file("nan.raw");
  writeBytes(f, bytes);
  RawOptions o;
  o.path = f;
  o.nx = n, o.ny = n, o.nz = n;
  o.type = VoxelType::f32;
  EXPECT_INPUT_ERROR(readRaw(o), f + ": voxel (3, 4, 5) is NaN (set non_finite: replace to substitute a value)");

  o.read.non_finite = ReadOptions::NonFinite::replace;
  o.read.replacement = -1.5;
  const auto v = std::get<Volume<float>>(readRaw(o));
  EXPECT_EQ(v.at(3, 4, 5), -1.5f);
  EXPECT_EQ(v.at(5, 5, 5), -1.5f);
  EXPECT_EQ(v.at(2, 4, 5), 11.f);

  // The helper reports how many voxels it replaced.
  Volume<float> w(2, 2, 2);
  w.at(1, 1, 1) = std::numeric_limits<float>::infinity();
  w.at(0, 1, 0) = std::numeric_limits<float>::quiet_NaN();
  EXPECT_EQ(handleNonFinite(w, o.read, "w"), 2);
  EXPECT_EQ(handleNonFinite(w, ReadOptions{}, "w"), 0);
  w.at(1, 1, 1) = std::numeric_limits<float>::infinity();
  EXPECT_INPUT_ERROR(handleNonFinite(w, ReadOptions{}, "w.raw"),
                     "w.raw: voxel (1, 1, 1) is +Inf (set non_finite: replace to substitute a value)");
}

// Real data: CThead, 113 big-endian uint16 slices of 256×256. Expected values measured
// independently with Python's struct module on the slice files.
TEST(RawRealData, CTheadSliceStack) {
  REQUIRE_SHARED_VOLUMES(vols);
  RawOptions o;
  o.path = vols + "/cthead/CThead.%d";
  o.nx = 256, o.ny = 256, o.nz = 113;
  o.type = VoxelType::u16;
  o.big_endian = true;
  o.spacing = {1, 1, 2};
  const AnyVolume any = readRaw(o);
  ASSERT_EQ(typeOf(any), VoxelType::u16);
  const auto& v = std::get<Volume<uint16_t>>(any);
  EXPECT_EQ(v.dims(), (Index3{256, 256, 113}));
  const auto [lo, hi] = v.range();
  EXPECT_EQ(lo, 0);
  EXPECT_EQ(hi, 3272);
  EXPECT_EQ(v.at(0, 0, 0), 25);
  EXPECT_EQ(v.at(128, 128, 56), 2322);
  EXPECT_EQ(v.at(100, 150, 30), 1073);
  EXPECT_EQ(v.at(200, 60, 90), 22);
  EXPECT_EQ(v.at(133, 125, 56), 3272);  // first maximum in memory order
}

TEST(RawHostile, OverflowingDimensionsAndAbsurdPatternsAreRefused) {
  io::RawOptions o;
  o.path = "/nonexistent/none.raw";
  o.nx = o.ny = o.nz = 1000000;  // 1e18 voxels: 4e18 bytes overflow int64 arithmetic
  o.type = VoxelType::f32;
  try {
    io::readRaw(o);
    ADD_FAILURE() << "expected InputError";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("a 1000000×1000000×1000000 volume of 4-byte voxels needs"), std::string::npos)
        << e.what();
  }
  EXPECT_THROW(io::expandSlicePattern("x.%0999999999d", 1), InputError);
  EXPECT_THROW(io::expandSlicePattern("x.%100d", 1), InputError);
  EXPECT_EQ(io::expandSlicePattern("x.%032d", 7).size(), 34u);
  // Found by fuzz_nrrd: a NUL byte after '%' passed for a conversion (strchr finds the
  // terminator) and the expansion ended in std::length_error instead of an InputError.
  EXPECT_THROW(io::expandSlicePattern(std::string("s.%6\0\0d", 7), 1), InputError);
  EXPECT_THROW(io::expandSlicePattern(std::string("s.%\0", 4), 1), InputError);
  EXPECT_THROW(io::expandSlicePattern(std::string("a\0b%d", 6), 1), InputError);
}

TEST(ReadOptions, ANonFiniteReplacementIsRefused) {
  Volume<float> v(2, 1, 1);
  v.at(0, 0, 0) = std::nanf("");
  io::ReadOptions o;
  o.non_finite = io::ReadOptions::NonFinite::replace;
  o.replacement = std::nan("");
  EXPECT_THROW(io::handleNonFinite(v, o, "v"), InputError);
  o.replacement = 3;
  EXPECT_EQ(io::handleNonFinite(v, o, "v"), 1);
  EXPECT_EQ(v.at(0, 0, 0), 3.f);
}
