// Tests of the NIfTI-1 reader on files written by a minimal header writer (both byte orders,
// plain and gzipped, scaling, conversions, 4D with one volume), error messages, the MNI152 T1.
#include <gtest/gtest.h>

#include <zlib.h>

#include <cmath>
#include <limits>

#include "io/io_test_util.h"
#include "io/nifti_reader.h"

using namespace voxlab;
using namespace voxlab::io;
using voxlab::iotest::putValue;
using voxlab::iotest::TempDir;
using voxlab::iotest::writeBytes;

namespace {

/// Minimal NIfTI-1 header fields for the writer below.
struct NiftiSpec {
  int16_t dim[8] = {3, 1, 1, 1, 1, 1, 1, 1};
  int16_t datatype = 2, bitpix = 8;
  float pixdim[8] = {1, 1, 1, 1, 1, 1, 1, 1};
  float vox_offset = 352;
  float slope = 1, inter = 0;
  int16_t qform_code = 0;
  float qoffset[3] = {0, 0, 0};
  bool big_endian = false;
};

/// A 348-byte header plus 4 zero extension bytes, in the requested byte order.
std::string niftiHeader(const NiftiSpec& s) {
  std::string h;
  const bool be = s.big_endian;
  auto pad = [&](size_t to) { h.resize(to, '\0'); };
  putValue<int32_t>(h, 348, be);
  pad(40);
  for (int16_t d : s.dim) putValue<int16_t>(h, d, be);
  pad(70);
  putValue<int16_t>(h, s.datatype, be);
  putValue<int16_t>(h, s.bitpix, be);
  pad(76);
  for (float p : s.pixdim) putValue<float>(h, p, be);
  putValue<float>(h, s.vox_offset, be);  // 108
  putValue<float>(h, s.slope, be);       // 112
  putValue<float>(h, s.inter, be);       // 116
  pad(252);
  putValue<int16_t>(h, s.qform_code, be);
  putValue<int16_t>(h, 0, be);  // sform_code
  pad(268);
  for (float q : s.qoffset) putValue<float>(h, q, be);
  pad(344);
  h.append("n+1\0", 4);
  h.append(4, '\0');  // extension flag bytes
  pad(size_t(s.vox_offset));
  return h;
}

void writeFile(const std::string& path, const std::string& bytes, bool gz) {
  if (!gz) {
    writeBytes(path, bytes);
    return;
  }
  gzFile f = gzopen(path.c_str(), "wb");
  ASSERT_NE(f, nullptr);
  ASSERT_EQ(gzwrite(f, bytes.data(), unsigned(bytes.size())), int(bytes.size()));
  gzclose(f);
}

int16_t val16(int64_t i, int64_t j, int64_t k) { return int16_t(i * 100 - j * 31 + k * 1000 - 2000); }

}  // namespace

TEST(NiftiReader, Int16BothEndiannessesPlainAndGzipped) {
  TempDir tmp;
  for (bool be : {false, true})
    for (bool gz : {false, true}) {
      NiftiSpec s;
      s.big_endian = be;
      s.dim[1] = 6, s.dim[2] = 5, s.dim[3] = 4;
      s.datatype = 4, s.bitpix = 16;
      s.pixdim[1] = 0.5f, s.pixdim[2] = 0.75f, s.pixdim[3] = 2.5f;
      s.qform_code = 1;
      s.qoffset[0] = -90, s.qoffset[1] = 126, s.qoffset[2] = -72.5f;
      std::string bytes = niftiHeader(s);
      for (int64_t k = 0; k < 4; ++k)
        for (int64_t j = 0; j < 5; ++j)
          for (int64_t i = 0; i < 6; ++i) putValue<int16_t>(bytes, val16(i, j, k), be);
      const std::string f = tmp.file(std::string("t_") + (be ? "be" : "le") + (gz ? ".nii.gz" : ".nii"));
      writeFile(f, bytes, gz);
      const AnyVolume any = readNifti(f);
      ASSERT_EQ(typeOf(any), VoxelType::i16) << f;
      const auto& v = std::get<Volume<int16_t>>(any);
      EXPECT_EQ(v.dims(), (Index3{6, 5, 4}));
      EXPECT_EQ(v.spacing(), Vec3(0.5, 0.75, 2.5));
      // The qform (identity rotation) is RAS: in LPS the i and j axes run toward -x and -y,
      // so the canonical volume reverses them and starts at the file's last voxel on each.
      EXPECT_EQ(v.origin(), Vec3(90 - 0.5 * 5, -126 - 0.75 * 4, -72.5));
      for (int64_t k = 0; k < 4; ++k)
        for (int64_t j = 0; j < 5; ++j)
          for (int64_t i = 0; i < 6; ++i) ASSERT_EQ(v.at(5 - i, 4 - j, k), val16(i, j, k)) << f;
    }
}

TEST(NiftiReader, Uint8Uint16FloatKeepTheirType) {
  TempDir tmp;
  NiftiSpec s;
  s.dim[0] = 4;  // 4D with a single volume is accepted
  s.dim[1] = 3, s.dim[2] = 2, s.dim[3] = 2, s.dim[4] = 1;
  s.qform_code = 0;
  s.qoffset[0] = 5;  // ignored: qform_code is 0

  s.datatype = 2, s.bitpix = 8;
  std::string b8 = niftiHeader(s);
  for (int n = 0; n < 12; ++n) b8 += char(n * 20);
  writeFile(tmp.file("u8.nii"), b8, false);
  const auto v8 = std::get<Volume<uint8_t>>(readNifti(tmp.file("u8.nii")));
  EXPECT_EQ(v8.at(2, 1, 1), 220);
  EXPECT_EQ(v8.origin(), Vec3(0, 0, 0));

  s.datatype = 512, s.bitpix = 16, s.big_endian = true;
  std::string b16 = niftiHeader(s);
  for (int n = 0; n < 12; ++n) putValue<uint16_t>(b16, uint16_t(65535 - n), true);
  writeFile(tmp.file("u16.nii.gz"), b16, true);
  const auto v16 = std::get<Volume<uint16_t>>(readNifti(tmp.file("u16.nii.gz")));
  EXPECT_EQ(v16.at(0, 0, 0), 65535);
  EXPECT_EQ(v16.at(2, 1, 1), 65524);

  s.datatype = 16, s.bitpix = 32;
  std::string bf = niftiHeader(s);
  for (int n = 0; n < 12; ++n) putValue<float>(bf, float(n) / 8.f - 0.3f, true);
  writeFile(tmp.file("f.nii"), bf, false);
  const auto vf = std::get<Volume<float>>(readNifti(tmp.file("f.nii")));
  EXPECT_EQ(vf.at(1, 1, 0), 4.f / 8.f - 0.3f);  // linear index 1 + 1 * 3
}

TEST(NiftiReader, SlopeInterceptAndWideTypesBecomeFloat) {
  TempDir tmp;
  NiftiSpec s;
  s.dim[1] = 2, s.dim[2] = 2, s.dim[3] = 2;
  s.datatype = 4, s.bitpix = 16, s.slope = 0.5f, s.inter = 10;
  std::string b = niftiHeader(s);
  for (int n = 0; n < 8; ++n) putValue<int16_t>(b, int16_t(n * 3 - 4), false);
  writeFile(tmp.file("scaled.nii"), b, false);
  const auto v = std::get<Volume<float>>(readNifti(tmp.file("scaled.nii")));
  EXPECT_EQ(v.at(0, 0, 0), 8.f);
  EXPECT_EQ(v.at(1, 1, 1), 18.5f);

  s.slope = 0;  // slope 0 means "no scaling"
  for (auto [dt, bits] : {std::pair<int16_t, int16_t>{8, 32}, {64, 64}, {256, 8}}) {
    s.datatype = dt, s.bitpix = bits;
    std::string w = niftiHeader(s);
    for (int n = 0; n < 8; ++n) {
      if (dt == 8) putValue<int32_t>(w, -100000 * n, false);
      if (dt == 64) putValue<double>(w, 0.25 * n, false);
      if (dt == 256) putValue<int8_t>(w, int8_t(-n), false);
    }
    writeFile(tmp.file("w.nii"), w, false);
    const auto f = std::get<Volume<float>>(readNifti(tmp.file("w.nii")));
    const float expected = dt == 8 ? -700000.f : dt == 64 ? 1.75f : -7.f;
    EXPECT_EQ(f.at(1, 1, 1), expected) << "datatype " << dt;
  }
}

TEST(NiftiErrors, TruncatedDataExactMessage) {
  TempDir tmp;
  NiftiSpec s;
  s.dim[1] = 197, s.dim[2] = 233, s.dim[3] = 189;
  // Incompressible data, so the gzip stream could hold the claim and the short read reports it.
  std::string data(10000, '\0');
  uint32_t x = 12345;
  for (auto& c : data) c = char((x = x * 1664525u + 1013904223u) >> 24);
  writeFile(tmp.file("short.nii.gz"), niftiHeader(s) + data, true);
  EXPECT_INPUT_ERROR(
      readNifti(tmp.file("short.nii.gz")),
      tmp.file("short.nii.gz") + ": expected 8675641 bytes for 197×233×189 uint8 (+352 header bytes), found 10352");
  // Highly compressible data cannot: the claim is refused before anything is allocated.
  writeFile(tmp.file("short2.nii.gz"), niftiHeader(s) + std::string(1000, '\1'), true);
  try {
    readNifti(tmp.file("short2.nii.gz"));
    ADD_FAILURE() << "expected InputError";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("(8675289 bytes) from vox_offset 352, but the file can hold at most"),
              std::string::npos)
        << e.what();
  }
}

TEST(NiftiErrors, MissingFileNotNiftiAnd4D) {
  TempDir tmp;
  EXPECT_INPUT_ERROR(readNifti(tmp.file("no.nii")), tmp.file("no.nii") + ": file not found");
  writeFile(tmp.file("junk.nii"), std::string(400, 'x'), false);
  EXPECT_INPUT_ERROR(
      readNifti(tmp.file("junk.nii")),
      tmp.file("junk.nii") + ": not a NIfTI-1 file (sizeof_hdr is 2021161080, expected 348, or 540 for NIfTI-2)");
  NiftiSpec s;
  s.dim[0] = 4, s.dim[1] = 2, s.dim[2] = 2, s.dim[3] = 2, s.dim[4] = 3;
  writeFile(tmp.file("4d.nii"), niftiHeader(s) + std::string(24, '\0'), false);
  EXPECT_INPUT_ERROR(readNifti(tmp.file("4d.nii")),
                     tmp.file("4d.nii") + ": NIfTI dim[4] is 3, expected 1 (only 3D volumes are supported)");
}

TEST(NiftiErrors, NaNVoxel) {
  TempDir tmp;
  NiftiSpec s;
  s.dim[1] = 2, s.dim[2] = 2, s.dim[3] = 2;
  s.datatype = 16, s.bitpix = 32;
  std::string b = niftiHeader(s);
  for (int n = 0; n < 8; ++n) putValue<float>(b, n == 6 ? std::numeric_limits<float>::quiet_NaN() : 1.f, false);
  writeFile(tmp.file("nan.nii"), b, false);
  EXPECT_INPUT_ERROR(readNifti(tmp.file("nan.nii")),
                     tmp.file("nan.nii") + ": voxel (0, 1, 1) is NaN (set non_finite: replace to substitute a value)");
  ReadOptions opt;
  opt.non_finite = ReadOptions::NonFinite::replace;
  EXPECT_EQ(std::get<Volume<float>>(readNifti(tmp.file("nan.nii"), opt)).at(0, 1, 1), 0.f);
}

// Real data; voxel values measured independently with Python's gzip + struct modules.
TEST(NiftiRealData, Mni152T1) {
  REQUIRE_SHARED_VOLUMES(vols);
  const AnyVolume any = readNifti(vols + "/mni152_t1.nii.gz");
  ASSERT_EQ(typeOf(any), VoxelType::u8);
  const auto& v = std::get<Volume<uint8_t>>(any);
  EXPECT_EQ(v.dims(), (Index3{197, 233, 189}));
  EXPECT_EQ(v.spacing(), Vec3(1, 1, 1));
  // qform_code 0, sform_code 2: the sform diag(1, 1, 1) with translation (-98, -134, -72) in
  // RAS runs i and j toward -x and -y of LPS, so the canonical volume reverses them: file voxel
  // (i, j, k) is canonical (196 - i, 232 - j, k) and the origin is (98 - 196, 134 - 232, -72).
  EXPECT_EQ(v.origin(), Vec3(-98, -98, -72));
  EXPECT_EQ(v.range(), (std::pair<uint8_t, uint8_t>(0, 255)));
  EXPECT_EQ(v.at(98, 116, 94), 198);   // file (98, 116, 94)
  EXPECT_EQ(v.at(146, 132, 80), 221);  // file (50, 100, 80)
  EXPECT_EQ(v.at(46, 172, 120), 0);    // file (150, 60, 120)
}

// --- hostile headers: every claim is checked against the file before anything is allocated --

namespace {
/// Restores the default memory ceiling when a test ends.
struct MaxBytesGuard {
  ~MaxBytesGuard() { setMaxVolumeBytes(0); }
};
std::string niftiError(const std::string& path) {
  try {
    readNifti(path);
  } catch (const InputError& e) { return e.what(); }
  return "(no error)";
}
}  // namespace

TEST(NiftiHostile, HugeVoxOffsetIsRefused) {
  TempDir tmp;
  std::string bad = niftiHeader(NiftiSpec{});  // a normal 352-byte header...
  std::string off;
  putValue<float>(off, 1e20f, false);
  bad.replace(108, 4, off);  // ...whose vox_offset claims 1e20
  bad.push_back('\0');
  const std::string f = tmp.file("off.nii");
  writeBytes(f, bad);
  const std::string m = niftiError(f);
  EXPECT_NE(m.find("from vox_offset 1e+20"), std::string::npos) << m;
  EXPECT_NE(m.find("the file has 353 bytes"), std::string::npos) << m;
}

TEST(NiftiHostile, DimensionsLargerThanTheFileAreRefusedBeforeAllocating) {
  MaxBytesGuard g;
  setMaxVolumeBytes(int64_t(1) << 50);  // the size check, not the memory ceiling, must refuse it
  TempDir tmp;
  for (bool gz : {false, true}) {
    NiftiSpec s;
    s.dim[1] = s.dim[2] = s.dim[3] = 30000;  // 2.7e13 floats in a 16 KB file
    s.datatype = 16;
    s.bitpix = 32;
    std::string bytes = niftiHeader(s);
    bytes.append(16384, '\0');
    const std::string f = tmp.file(gz ? "big.nii.gz" : "big.nii");
    writeFile(f, bytes, gz);
    const std::string m = niftiError(f);
    EXPECT_NE(m.find("NIfTI header claims 30000×30000×30000 float (108000000000000 bytes)"), std::string::npos) << m;
    EXPECT_NE(m.find(gz ? "can hold at most" : "the file has 16736 bytes"), std::string::npos) << m;
  }
}

TEST(NiftiHostile, NonFiniteOrZeroVoxelSizeIsAnError) {
  TempDir tmp;
  for (float p : {std::nanf(""), 0.f, std::numeric_limits<float>::infinity()}) {
    NiftiSpec s;
    s.pixdim[2] = p;
    std::string bytes = niftiHeader(s);
    bytes.push_back('\0');
    const std::string f = tmp.file("pix.nii");
    writeBytes(f, bytes);
    const std::string m = niftiError(f);
    EXPECT_NE(m.find("NIfTI pixdim[2] (header byte 84)"), std::string::npos) << m;
  }
}
