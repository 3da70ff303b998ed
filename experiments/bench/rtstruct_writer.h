// A clinical-size DICOM RT Structure Set written with DCMTK, for the RT Structure Set reader's
// tests and benchmark: ten ROIs, one of them empty (listed in the Structure Set ROI Sequence, an
// ROI Contour item without a Contour Sequence), one of 104 CLOSED_PLANAR contours of 500 points
// (52,000 points), the others 3-12 contours of 40-160 points; x\y\z as DS strings with four
// decimals, as planning systems write them.
#pragma once

#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include <dcmtk/config/osconfig.h>
#include <dcmtk/dcmdata/dctk.h>

namespace voxlab::bench {

struct RtRoiSpec {
  int number;
  std::string name;
  int contours;  ///< 0: the empty ROI
  int points;    ///< per contour
};

/// The ten ROIs of the test structure set (ROI 4 "Empty" has no contours, ROI 7 "Body" 52,000 points).
inline std::vector<RtRoiSpec> testRtRois() {
  return {{1, "PTV", 12, 160},      {2, "CTV", 12, 120},  {3, "GTV", 8, 80},     {4, "Empty", 0, 0},
          {5, "Brainstem", 10, 60}, {6, "Chiasm", 3, 40}, {7, "Body", 104, 500}, {8, "Eye_L", 6, 48},
          {9, "Eye_R", 6, 48},      {10, "Cord", 12, 64}};
}

/// Writes the structure set to `path` (explicit VR little endian, with a file meta header).
/// Returns false with DCMTK's message in `error` when it cannot be written.
inline bool writeTestRtStruct(const std::string& path, std::string* error = nullptr) {
  DcmFileFormat file;
  DcmDataset* ds = file.getDataset();
  ds->putAndInsertString(DCM_SOPClassUID, UID_RTStructureSetStorage);
  ds->putAndInsertString(DCM_SOPInstanceUID, "1.2.826.0.1.3680043.10.1234.1");
  ds->putAndInsertString(DCM_Modality, "RTSTRUCT");
  ds->putAndInsertString(DCM_StructureSetLabel, "voxlab test");
  DcmItem* roi_contours = nullptr;
  for (const RtRoiSpec& r : testRtRois()) {
    DcmItem* item = nullptr;
    ds->findOrCreateSequenceItem(DCM_StructureSetROISequence, item, -2);
    item->putAndInsertString(DCM_ROINumber, std::to_string(r.number).c_str());
    item->putAndInsertString(DCM_ROIName, r.name.c_str());
    ds->findOrCreateSequenceItem(DCM_ROIContourSequence, roi_contours, -2);
    roi_contours->putAndInsertString(DCM_ReferencedROINumber, std::to_string(r.number).c_str());
    for (int c = 0; c < r.contours; ++c) {
      DcmItem* ci = nullptr;
      roi_contours->findOrCreateSequenceItem(DCM_ContourSequence, ci, -2);
      ci->putAndInsertString(DCM_ContourGeometricType, "CLOSED_PLANAR");
      ci->putAndInsertString(DCM_NumberOfContourPoints, std::to_string(r.points).c_str());
      // A wobbly ellipse per slice, 2.5 mm apart; centres and radii vary with the ROI and slice.
      const double z = -130.0 + 2.5 * c + 0.1 * r.number;
      const double rx = 20 + 3 * r.number + 10 * std::sin(0.07 * c), ry = 0.8 * rx;
      const double cx = -40.0 + 9.5 * r.number, cy = 15.25 - 2 * r.number;
      std::string data;
      char buf[64];
      for (int k = 0; k < r.points; ++k) {
        const double a = 2 * M_PI * k / r.points;
        const double w = 1 + 0.05 * std::sin(7 * a + 0.3 * c);
        std::snprintf(buf, sizeof buf, "%s%.4f\\%.4f\\%.4f", k ? "\\" : "", cx + rx * w * std::cos(a),
                      cy + ry * w * std::sin(a), z);
        data += buf;
      }
      ci->putAndInsertString(DCM_ContourData, data.c_str());
    }
  }
  const OFCondition st = file.saveFile(path.c_str(), EXS_LittleEndianExplicit);
  if (st.bad() && error) *error = st.text();
  return st.good();
}

}  // namespace voxlab::bench
