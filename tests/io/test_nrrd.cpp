// Tests of the NRRD reader/writer: attached raw/gzip round trips, hand-written detached headers
// (pattern, LIST, single file with skips), type conversion, exact error messages, real data.
#include <gtest/gtest.h>

#include <zlib.h>

#include <cmath>
#include <limits>

#include "io/io_test_util.h"
#include "io/nrrd_reader.h"

using namespace voxlab;
using namespace voxlab::io;
using voxlab::iotest::gzipBytes;
using voxlab::iotest::putValue;
using voxlab::iotest::readAll;
using voxlab::iotest::TempDir;
using voxlab::iotest::writeBytes;

namespace {

template <class T>
Volume<T> makeVolume(int64_t nx, int64_t ny, int64_t nz) {
  Volume<T> v(nx, ny, nz, {0.5, 1.25, 3.2}, {-10.5, 2, 0.1});
  for (int64_t k = 0; k < nz; ++k)
    for (int64_t j = 0; j < ny; ++j)
      for (int64_t i = 0; i < nx; ++i) {
        if constexpr (std::is_same_v<T, float>) v.at(i, j, k) = float(i) * 0.1f - float(j) / 3.f + float(k * k);
        else v.at(i, j, k) = T(i * 7 + j * 13 + k * 29 - (std::is_signed_v<T> ? 100 : 0));
      }
  return v;
}

template <class T>
void expectSame(const Volume<T>& a, const AnyVolume& any) {
  ASSERT_EQ(typeOf(any), Volume<T>::type());
  const auto& b = std::get<Volume<T>>(any);
  EXPECT_EQ(b.dims(), a.dims());
  EXPECT_EQ(b.spacing(), a.spacing());
  EXPECT_EQ(b.origin(), a.origin());
  EXPECT_EQ(b.values(), a.values());
}

template <class T>
void roundTrip(bool gzip) {
  TempDir tmp;
  const auto v = makeVolume<T>(9, 7, 5);
  const std::string f = tmp.file("rt.nrrd");
  writeNrrd(AnyVolume(v), f, gzip);
  expectSame(v, readNrrd(f));
}

}  // namespace

TEST(NrrdRoundTrip, RawAllTypes) {
  roundTrip<uint8_t>(false);
  roundTrip<int16_t>(false);
  roundTrip<uint16_t>(false);
  roundTrip<float>(false);
}

TEST(NrrdRoundTrip, GzipAllTypes) {
  roundTrip<uint8_t>(true);
  roundTrip<int16_t>(true);
  roundTrip<uint16_t>(true);
  roundTrip<float>(true);
}

TEST(NrrdReader, DetachedPatternBigEndian) {
  TempDir tmp;
  const int64_t nx = 5, ny = 4, nz = 4;
  for (int64_t k = 0; k < nz; ++k) {
    std::string s;
    for (int64_t j = 0; j < ny; ++j)
      for (int64_t i = 0; i < nx; ++i) putValue<int16_t>(s, int16_t(i - 10 * j + 300 * k), true);
    writeBytes(tmp.file("x." + std::to_string(k + 1)), s);
  }
  writeBytes(tmp.file("x.nhdr"),
             "NRRD0004\n# a comment\ntype: signed short\ndimension: 3\nsizes: 5 4 4\n"
             "spacings: 3.2 3.2 1.5\nendian: big\nencoding: raw\nmodality:=CT\n"
             "data file: x.%d 1 4 1\n");
  const AnyVolume any = readNrrd(tmp.file("x.nhdr"));
  ASSERT_EQ(typeOf(any), VoxelType::i16);
  const auto& v = std::get<Volume<int16_t>>(any);
  EXPECT_EQ(v.dims(), (Index3{nx, ny, nz}));
  EXPECT_EQ(v.spacing(), Vec3(3.2, 3.2, 1.5));
  for (int64_t k = 0; k < nz; ++k)
    for (int64_t j = 0; j < ny; ++j)
      for (int64_t i = 0; i < nx; ++i) ASSERT_EQ(v.at(i, j, k), int16_t(i - 10 * j + 300 * k));
}

TEST(NrrdReader, DetachedListOfGzipFilesWithByteSkip) {
  TempDir tmp;
  // 3×2×4 uint16 little endian split into two files of two slices each, each with 3 junk bytes
  // before the samples inside the gzip stream (byte skip counts decompressed bytes).
  std::string halves[2];
  for (int h = 0; h < 2; ++h) {
    halves[h] = "abc";
    for (int n = 0; n < 12; ++n) putValue<uint16_t>(halves[h], uint16_t(h * 1000 + n), false);
  }
  std::filesystem::create_directories(tmp.file("sub"));
  writeBytes(tmp.file("sub/a.gz"), gzipBytes(halves[0]));
  writeBytes(tmp.file("sub/b.gz"), gzipBytes(halves[1]));
  writeBytes(tmp.file("l.nhdr"),
             "NRRD0005\ntype: uint16\ndimension: 3\nsizes: 3 2 4\nendian: little\nencoding: gz\n"
             "byte skip: 3\nspace directions: (0,2,0) (0.5,0,0) (0,0,-4)\nspace origin: (1, 2, 3)\n"
             "data file: LIST\nsub/a.gz\nsub/b.gz\n");
  const auto v = std::get<Volume<uint16_t>>(readNrrd(tmp.file("l.nhdr")));
  // File axis 0 runs along y, axis 1 along x, axis 2 along -z: the canonical volume swaps the
  // first two and reverses the third, so file voxel (i, j, k) is canonical (j, i, 3 - k).
  EXPECT_EQ(v.dims(), (Index3{2, 3, 4}));
  EXPECT_EQ(v.spacing(), Vec3(0.5, 2, 4));
  EXPECT_EQ(v.origin(), Vec3(1, 2, 3 - 3 * 4));
  EXPECT_EQ(v.at(0, 0, 3), 0);
  EXPECT_EQ(v.at(1, 2, 2), 11);
  EXPECT_EQ(v.at(0, 0, 1), 1000);
  EXPECT_EQ(v.at(1, 2, 0), 1011);
}

TEST(NrrdReader, AttachedLineSkipAndConversionToFloat) {
  TempDir tmp;
  std::string data;
  for (int n = 0; n < 8; ++n) putValue<double>(data, n * 0.5 - 1, false);
  writeBytes(tmp.file("d.nrrd"),
             "NRRD0004\ntype: double\ndimension: 3\nsizes: 2 2 2\nendian: little\nencoding: raw\n"
             "line skip: 2\n\njunk line one\nline two\n" +
                 data);
  const auto v = std::get<Volume<float>>(readNrrd(tmp.file("d.nrrd")));
  EXPECT_EQ(v.at(0, 0, 0), -1.f);
  EXPECT_EQ(v.at(1, 1, 1), 2.5f);

  std::string ints;
  for (int n = 0; n < 8; ++n) putValue<int32_t>(ints, -70000 * n, true);
  writeBytes(tmp.file("i.nhdr"),
             "NRRD0004\ntype: int\ndimension: 3\nsizes: 2 2 2\nendian: big\n"
             "encoding: raw\nbyte skip: -1\ndata file: i.raw\n");
  writeBytes(tmp.file("i.raw"), "some header of unknown size" + ints);
  const auto w = std::get<Volume<float>>(readNrrd(tmp.file("i.nhdr")));
  EXPECT_EQ(w.at(1, 1, 1), -490000.f);
}

TEST(NrrdErrors, UnsupportedEncoding) {
  TempDir tmp;
  const std::string f = tmp.file("b.nrrd");
  writeBytes(f, "NRRD0004\ntype: uchar\ndimension: 3\nsizes: 2 2 2\nencoding: bzip2\n\n12345678");
  EXPECT_INPUT_ERROR(readNrrd(f), f + ": unsupported NRRD encoding 'bzip2' (supported: raw, gzip)");
  writeBytes(f, "NRRD0004\ntype: uchar\ndimension: 3\nsizes: 2 2 2\nencoding: ascii\n\n1 2 3 4 5 6 7 8");
  EXPECT_INPUT_ERROR(readNrrd(f), f + ": unsupported NRRD encoding 'ascii' (supported: raw, gzip)");
}

TEST(NrrdErrors, DimensionMustBeThree) {
  TempDir tmp;
  const std::string f = tmp.file("2d.nrrd");
  writeBytes(f, "NRRD0004\ntype: uchar\ndimension: 2\nsizes: 2 2\nencoding: raw\n\n1234");
  EXPECT_INPUT_ERROR(readNrrd(f), f + ": NRRD dimension 2 is not supported (only 3D volumes, dimension: 3)");
}

TEST(NrrdErrors, DataSizeMismatch) {
  TempDir tmp;
  // Attached: header of 78 bytes, 8 samples expected, 5 present.
  const std::string hdr = "NRRD0004\ntype: uchar\ndimension: 3\nsizes: 2 2 2\nencoding: raw\n\n";
  const std::string f = tmp.file("short.nrrd");
  writeBytes(f, hdr + "12345");
  EXPECT_INPUT_ERROR(readNrrd(f), f + ": expected " + std::to_string(hdr.size() + 8) + " bytes for 2×2×2 uint8 (+" +
                                      std::to_string(hdr.size()) + " header bytes), found " +
                                      std::to_string(hdr.size() + 5));
  // Detached pattern: one slice file too short.
  writeBytes(tmp.file("s.nhdr"),
             "NRRD0004\ntype: short\ndimension: 3\nsizes: 5 4 3\nendian: little\n"
             "encoding: raw\ndata file: s.%d 1 3 1\n");
  writeBytes(tmp.file("s.1"), std::string(40, '\0'));
  writeBytes(tmp.file("s.2"), std::string(40, '\0'));
  writeBytes(tmp.file("s.3"), std::string(20, '\0'));
  EXPECT_INPUT_ERROR(readNrrd(tmp.file("s.nhdr")), tmp.file("s.3") + ": expected 40 bytes for 5×4 int16, found 20");
  std::filesystem::remove(tmp.file("s.2"));
  EXPECT_INPUT_ERROR(readNrrd(tmp.file("s.nhdr")), tmp.file("s.2") + ": file not found");
  // Gzip: decompressed size differs from the header's.
  const std::string g = tmp.file("g.nrrd");
  writeNrrd(AnyVolume(Volume<float>(4, 4, 4)), g, true);
  std::string bytes = readAll(g);
  bytes.replace(bytes.find("sizes: 4 4 4"), 12, "sizes: 4 4 5");
  writeBytes(g, bytes);
  EXPECT_INPUT_ERROR(readNrrd(g), g + ": expected 320 bytes for 4×4×5 float after gzip decompression, found 256");
}

TEST(NrrdErrors, MissingFileAndMissingFields) {
  TempDir tmp;
  EXPECT_INPUT_ERROR(readNrrd(tmp.file("none.nrrd")), tmp.file("none.nrrd") + ": file not found");
  const std::string f = tmp.file("m.nrrd");
  writeBytes(f, "NRRD0004\ntype: short\ndimension: 3\nsizes: 2 2 2\nencoding: raw\n\n12345678abcdefgh");
  EXPECT_INPUT_ERROR(readNrrd(f), f + ": missing NRRD field 'endian' (required for int16 data)");
  writeBytes(f, "P5 not a nrrd at all\n");
  EXPECT_INPUT_ERROR(readNrrd(f), f + ": not a NRRD file (expected the magic 'NRRD0004' on the first line)");
}

TEST(NrrdErrors, NaNVoxelRejectedOrReplaced) {
  TempDir tmp;
  Volume<float> v(6, 6, 6);
  v.at(3, 4, 5) = std::numeric_limits<float>::quiet_NaN();
  const std::string f = tmp.file("hydrogen.nrrd");
  writeNrrd(AnyVolume(v), f);
  EXPECT_INPUT_ERROR(readNrrd(f), f + ": voxel (3, 4, 5) is NaN (set non_finite: replace to substitute a value)");
  ReadOptions opt;
  opt.non_finite = ReadOptions::NonFinite::replace;
  opt.replacement = 7;
  const auto w = std::get<Volume<float>>(readNrrd(f, opt));
  EXPECT_EQ(w.at(3, 4, 5), 7.f);
  EXPECT_EQ(w.at(2, 4, 5), 0.f);
}

// Real data; expected voxel values measured independently with Python's struct module.
TEST(NrrdRealData, HeadsqDetachedSlices) {
  REQUIRE_SHARED_VOLUMES(vols);
  const AnyVolume any = readNrrd(vols + "/headsq/quarter.nhdr");
  ASSERT_EQ(typeOf(any), VoxelType::i16);
  const auto& v = std::get<Volume<int16_t>>(any);
  EXPECT_EQ(v.dims(), (Index3{64, 64, 93}));
  EXPECT_EQ(v.spacing(), Vec3(3.2, 3.2, 1.5));
  EXPECT_EQ(v.range(), (std::pair<int16_t, int16_t>(0, 3926)));
  EXPECT_EQ(v.at(32, 32, 46), 122);
  EXPECT_EQ(v.at(10, 20, 30), 861);
  EXPECT_EQ(v.at(40, 50, 60), 1095);
}

TEST(NrrdRealData, HydrogenFloat) {
  REQUIRE_SHARED_VOLUMES(vols);
  const AnyVolume any = readNrrd(vols + "/hydrogen.nrrd");
  ASSERT_EQ(typeOf(any), VoxelType::f32);
  const auto& v = std::get<Volume<float>>(any);
  EXPECT_EQ(v.dims(), (Index3{64, 64, 64}));
  EXPECT_EQ(v.spacing(), Vec3(1, 1, 1));
  EXPECT_EQ(v.range(), (std::pair<float, float>(0.f, 1.f)));
  EXPECT_EQ(v.at(10, 20, 30), 0.015506000258028507f);
  EXPECT_EQ(v.at(40, 50, 60), 0.0005879999953322113f);
}

TEST(NrrdRealData, NeghipAndIronprotUint8) {
  REQUIRE_SHARED_VOLUMES(vols);
  const auto neg = std::get<Volume<uint8_t>>(readNrrd(vols + "/neghip.nrrd"));
  EXPECT_EQ(neg.dims(), (Index3{66, 66, 66}));
  EXPECT_EQ(neg.range(), (std::pair<uint8_t, uint8_t>(0, 255)));
  const auto iron = std::get<Volume<uint8_t>>(readNrrd(vols + "/ironprot.nrrd"));
  EXPECT_EQ(iron.dims(), (Index3{68, 68, 68}));
  EXPECT_EQ(iron.range(), (std::pair<uint8_t, uint8_t>(0, 255)));
  EXPECT_EQ(iron.at(34, 34, 34), 131);
}

// --- hostile headers: sizes are checked without overflow and against the file before any
// allocation; loops over header counts are bounded up front --------------------------------

namespace {
struct MaxBytesGuard {
  ~MaxBytesGuard() { setMaxVolumeBytes(0); }
};
std::string nrrdError(const std::string& path) {
  try {
    readNrrd(path);
  } catch (const InputError& e) { return e.what(); }
  return "(no error)";
}
const std::string kFloatHead = "NRRD0004\ntype: float\ndimension: 3\nendian: little\n";
}  // namespace

TEST(NrrdHostile, OverflowingSizesAreRefused) {
  TempDir tmp;
  const std::string f = tmp.file("ovf.nrrd");
  writeBytes(f, kFloatHead + "sizes: 4294967296 4294967296 16\nencoding: raw\n\n" + std::string(64, '\0'));
  const std::string m = nrrdError(f);
  EXPECT_NE(m.find("a 4294967296×4294967296×16 volume of 4-byte voxels needs"), std::string::npos) << m;
}

TEST(NrrdHostile, ClaimsBeyondTheFileAreRefusedBeforeAllocating) {
  MaxBytesGuard g;
  setMaxVolumeBytes(int64_t(1) << 50);  // the file checks, not the memory ceiling, must refuse these
  TempDir tmp;
  const std::string data(16384, '\0');
  const std::string raw = tmp.file("raw.nrrd"), gz = tmp.file("gz.nrrd");
  // 30000^3 floats = 108 TB: allocating first would end in std::bad_alloc, not an InputError.
  writeBytes(raw, kFloatHead + "sizes: 30000 30000 30000\nencoding: raw\n\n" + data);
  std::string m = nrrdError(raw);
  EXPECT_NE(m.find("expected 1080000000000"), std::string::npos) << m;
  EXPECT_NE(m.find("bytes for 30000×30000×30000 float (+"), std::string::npos) << m;
  writeBytes(gz, kFloatHead + "sizes: 30000 30000 30000\nencoding: gzip\n\n" + gzipBytes(data));
  m = nrrdError(gz);
  EXPECT_NE(m.find("bytes for 30000×30000×30000 float after gzip decompression, but"), std::string::npos) << m;
  EXPECT_NE(m.find("compressed bytes can hold at most"), std::string::npos) << m;
}

TEST(NrrdHostile, NaNOrZeroSpacingIsAnErrorNotOne) {
  TempDir tmp;
  const std::string f = tmp.file("sp.nrrd");
  for (const char* sp : {"1 nan 1", "1 1 0", "inf 1 1"}) {
    writeBytes(
        f, "NRRD0004\ntype: uchar\ndimension: 3\nsizes: 1 1 1\nspacings: " + std::string(sp) + "\nencoding: raw\n\nx");
    const std::string m = nrrdError(f);
    EXPECT_NE(m.find(": line 5: NRRD spacings '"), std::string::npos) << m;
    EXPECT_NE(m.find("expected a finite non-zero number"), std::string::npos) << m;
  }
  writeBytes(f,
             "NRRD0004\ntype: uchar\ndimension: 3\nsizes: 1 1 1\nspace directions: (1,0,0) (0,0,0) (0,0,1)\n"
             "encoding: raw\n\nx");
  const std::string m = nrrdError(f);
  EXPECT_NE(m.find("axis 1 vector (0,0,0) has length 0"), std::string::npos) << m;
}

TEST(NrrdHostile, DataFileRangesAndPatternsAreBounded) {
  TempDir tmp;
  const std::string f = tmp.file("d.nhdr");
  // Two billion file names would take minutes and gigabytes before any check.
  writeBytes(f, "NRRD0004\ntype: uchar\ndimension: 3\nsizes: 1 1 1\nencoding: raw\ndata file: s.%d 1 2000000000 1\n");
  std::string m = nrrdError(f);
  EXPECT_NE(m.find("names 2000000000 files, more than 100000"), std::string::npos) << m;
  // A field width of a billion would make a gigabyte file name.
  writeBytes(f, "NRRD0004\ntype: uchar\ndimension: 3\nsizes: 1 1 3\nencoding: raw\ndata file: s.%0999999999d 1 3 1\n");
  m = nrrdError(f);
  EXPECT_NE(m.find("field width '999999999' is too large (at most 32)"), std::string::npos) << m;
  EXPECT_LT(m.size(), 400u);
}
