// A clinical-size RT Structure Set (experiments/bench/rtstruct_writer.h, written with DCMTK):
// every ROI's contour and point counts, the values exactly as the DS strings say, the empty ROI
// refused clearly (and passed over with a note when the ROI is chosen automatically), and Contour
// Data strings that are not numbers refused with the value's position.
#include <gtest/gtest.h>

#include <cstdio>
#include <cstdlib>
#include <string>

#include "bench/rtstruct_writer.h"
#include "contour/rtstruct.h"
#include "core/error.h"
#include "io/io_test_util.h"

using namespace voxlab;
using namespace voxlab::contour;
using voxlab::iotest::TempDir;

namespace {

/// A one-ROI structure set whose single CLOSED_PLANAR contour has the given Contour Data string.
std::string writeOneContour(const TempDir& tmp, const std::string& data) {
  DcmFileFormat file;
  DcmDataset* ds = file.getDataset();
  ds->putAndInsertString(DCM_Modality, "RTSTRUCT");
  DcmItem* item = nullptr;
  ds->findOrCreateSequenceItem(DCM_StructureSetROISequence, item, -2);
  item->putAndInsertString(DCM_ROINumber, "1");
  item->putAndInsertString(DCM_ROIName, "one");
  DcmItem* rc = nullptr;
  ds->findOrCreateSequenceItem(DCM_ROIContourSequence, rc, -2);
  rc->putAndInsertString(DCM_ReferencedROINumber, "1");
  DcmItem* ci = nullptr;
  rc->findOrCreateSequenceItem(DCM_ContourSequence, ci, -2);
  ci->putAndInsertString(DCM_ContourGeometricType, "CLOSED_PLANAR");
  ci->putAndInsertString(DCM_ContourData, data.c_str());
  const std::string path = tmp.file("one.dcm");
  EXPECT_TRUE(file.saveFile(path.c_str(), EXS_LittleEndianExplicit).good());
  return path;
}

std::string errorOf(const std::string& path) {
  try {
    readRtStruct(path, "one", nullptr);
  } catch (const InputError& e) { return e.what(); }
  return "(no error)";
}

}  // namespace

TEST(RtStructLoad, EveryRoiHasItsContoursAndPoints) {
  TempDir tmp;
  const std::string path = tmp.file("ten_rois.dcm");
  std::string err;
  ASSERT_TRUE(bench::writeTestRtStruct(path, &err)) << err;
  size_t rois = 0;
  for (const auto& r : bench::testRtRois()) {
    SCOPED_TRACE(r.name);
    if (r.contours == 0) continue;
    const ContourStack byName = readRtStruct(path, r.name, nullptr);
    EXPECT_EQ(byName.numContours(), size_t(r.contours));
    EXPECT_EQ(byName.numPoints(), size_t(r.contours) * size_t(r.points));
    EXPECT_EQ(byName.slices.size(), size_t(r.contours));  // one contour per slice
    EXPECT_EQ(readRtStruct(path, std::to_string(r.number), nullptr).numPoints(), byName.numPoints());
    ++rois;
  }
  EXPECT_EQ(rois, 9u);
  EXPECT_EQ(readRtStruct(path, "Body", nullptr).numPoints(), 52000u);
}

TEST(RtStructLoad, ValuesAreTheDecimalStringsExactly) {
  TempDir tmp;
  const std::string path = writeOneContour(tmp, "+1.5\\-2.25\\7.0001\\ 3.125 \\1e1\\7.0001\\-0.5\\.75\\7.0001");
  const ContourStack s = readRtStruct(path, "one", nullptr);
  ASSERT_EQ(s.slices.size(), 1u);
  EXPECT_EQ(s.slices[0].z, std::strtod("7.0001", nullptr));
  const auto& p = s.slices[0].contours.at(0).points;
  ASSERT_EQ(p.size(), 3u);
  // normalise() may rotate or reverse the contour: compare as a set.
  auto has = [&](double x, double y) {
    for (const auto& q : p)
      if (q.x == x && q.y == y) return true;
    return false;
  };
  EXPECT_TRUE(has(1.5, -2.25));
  EXPECT_TRUE(has(3.125, 10.0));
  EXPECT_TRUE(has(-0.5, 0.75));
}

TEST(RtStructLoad, ContourDataThatIsNotNumbersIsRefusedAtItsValue) {
  TempDir tmp;
  EXPECT_NE(errorOf(writeOneContour(tmp, "1\\2\\3\\abc\\5\\3\\0\\1\\3")).find("Contour Data value 4 is not a number"),
            std::string::npos);
  EXPECT_NE(errorOf(writeOneContour(tmp, "1\\2\\3\\4\\5\\3\\0\\1\\")).find("Contour Data value 9 is not a number"),
            std::string::npos);
  EXPECT_NE(errorOf(writeOneContour(tmp, "1\\2\\3\\4\\5\\3\\0\\1\\nan")).find("value 9 is not a number"),
            std::string::npos);
  EXPECT_NE(errorOf(writeOneContour(tmp, "1\\2\\3\\4\\5\\3\\0\\1\\1e999")).find("value 9 is not a number"),
            std::string::npos);
  EXPECT_NE(errorOf(writeOneContour(tmp, "1\\2\\3\\4\\5\\3\\0\\1\\3 4")).find("value 9 is not a number"),
            std::string::npos);
  EXPECT_NE(errorOf(writeOneContour(tmp, "1\\2\\3\\4")).find("x\\y\\z triples, found 4 values"), std::string::npos);
}

TEST(RtStructLoad, TheEmptyRoiIsRefusedByNameAndPassedOverWithANote) {
  TempDir tmp;
  const std::string path = tmp.file("ten_rois.dcm");
  ASSERT_TRUE(bench::writeTestRtStruct(path));
  try {
    readRtStruct(path, "Empty", nullptr);
    ADD_FAILURE() << "the empty ROI was read";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("ROI 4 'Empty' has no CLOSED_PLANAR contours (0 of its 0 contour items"),
              std::string::npos)
        << e.what();
  }
  std::vector<std::string> notes;
  const ContourStack first = readRtStruct(path, "", &notes);
  EXPECT_EQ(first.name, "PTV");
  ASSERT_EQ(notes.size(), 1u);
  EXPECT_NE(notes[0].find("ROI 4 'Empty': skipped, no CLOSED_PLANAR contours"), std::string::npos) << notes[0];
}
