// Tests of readVolume(): extension dispatch (case-insensitive), the unknown-extension message,
// and dispatch on the real data files.
#include <gtest/gtest.h>

#include "io/io_test_util.h"
#include "io/nrrd_reader.h"
#include "io/vdb_io.h"
#include "io/volume_io.h"

using namespace voxlab;
using namespace voxlab::io;
using voxlab::iotest::TempDir;

TEST(ReaderDispatch, ByExtension) {
  TempDir tmp;
  Volume<uint16_t> v(3, 4, 5, {1, 2, 3});
  v.at(1, 2, 3) = 4242;
  writeNrrd(AnyVolume(v), tmp.file("A.NRRD"));
  const AnyVolume a = readVolume(tmp.file("A.NRRD"));
  ASSERT_EQ(typeOf(a), VoxelType::u16);
  EXPECT_EQ(std::get<Volume<uint16_t>>(a).at(1, 2, 3), 4242);

  Volume<float> f(4, 4, 4);
  f.at(1, 1, 1) = 2.5f;
  f.at(2, 3, 2) = -1.f;
  writeVdb(f, tmp.file("b.vdb"));
  const AnyVolume b = readVolume(tmp.file("b.vdb"));
  ASSERT_EQ(typeOf(b), VoxelType::f32);
  EXPECT_EQ(dimsOf(b), (Index3{2, 3, 2}));
  EXPECT_EQ(std::get<Volume<float>>(b).at(0, 0, 0), 2.5f);
}

TEST(ReaderDispatch, UnknownExtension) {
  EXPECT_INPUT_ERROR(readVolume("/data/head.mha"),
                     "/data/head.mha: unknown volume format '.mha' (supported: .nrrd, .nhdr, .nii, .nii.gz, .vdb; "
                     "raw data needs readRaw with dimensions and type)");
  EXPECT_INPUT_ERROR(readVolume("/data/head"),
                     "/data/head: unknown volume format (no file extension) (supported: .nrrd, .nhdr, .nii, .nii.gz, "
                     ".vdb; raw data needs readRaw with dimensions and type)");
}

TEST(ReaderDispatch, MissingFileFromTheChosenReader) {
  TempDir tmp;
  EXPECT_INPUT_ERROR(readVolume(tmp.file("x.nii.gz")), tmp.file("x.nii.gz") + ": file not found");
  EXPECT_INPUT_ERROR(readVolume(tmp.file("x.nhdr")), tmp.file("x.nhdr") + ": file not found");
}

TEST(ReaderRealData, AllSharedVolumes) {
  REQUIRE_SHARED_VOLUMES(vols);
  EXPECT_EQ(dimsOf(readVolume(vols + "/headsq/quarter.nhdr")), (Index3{64, 64, 93}));
  EXPECT_EQ(typeOf(readVolume(vols + "/hydrogen.nrrd")), VoxelType::f32);
  EXPECT_EQ(dimsOf(readVolume(vols + "/neghip.nrrd")), (Index3{66, 66, 66}));
  EXPECT_EQ(dimsOf(readVolume(vols + "/ironprot.nrrd")), (Index3{68, 68, 68}));
  const AnyVolume mni = readVolume(vols + "/mni152_t1.nii.gz");
  EXPECT_EQ(typeOf(mni), VoxelType::u8);
  EXPECT_EQ(dimsOf(mni), (Index3{197, 233, 189}));
}
