// Structure Set ROI Sequence of an RT Structure Set via DCMTK, with a small maximum read length
// so the Contour Data (megabytes in clinical files) stays on disk.
#include "contour/rtstruct_rois.h"

#include <cstdlib>

#include <dcmtk/config/osconfig.h>
#include <dcmtk/dcmdata/dctk.h>

#include "core/error.h"
#include "io/raw_reader.h"

namespace voxlab::contour {
namespace {

/// Values longer than this are not loaded (ROI numbers and names are short).
constexpr Uint32 kMaxLoadedValue = 256;

std::string text(DcmItem* item, const DcmTagKey& tag) {
  OFString s;
  return item->findAndGetOFString(tag, s).good() ? std::string(s.c_str()) : std::string();
}

bool sameRoiNumber(const std::string& number, const std::string& wanted) {
  if (number.empty() || wanted.empty() || wanted.find_first_not_of("0123456789") != std::string::npos) return false;
  return std::strtoll(number.c_str(), nullptr, 10) == std::strtoll(wanted.c_str(), nullptr, 10);
}

}  // namespace

std::vector<RtStructRoi> listRtStructRois(const std::string& path) {
  io::detail::fileSizeOrThrow(path);
  DcmFileFormat file;
  const OFCondition st = file.loadFile(path.c_str(), EXS_Unknown, EGL_noChange, kMaxLoadedValue, ERM_autoDetect);
  if (st.bad()) throw InputError(path + ": cannot read DICOM file: " + st.text());
  DcmDataset* ds = file.getDataset();
  const std::string modality = text(ds, DCM_Modality);
  if (!modality.empty() && modality != "RTSTRUCT")
    throw InputError(path + ": expected an RT Structure Set (Modality RTSTRUCT), found Modality " + modality);
  std::vector<RtStructRoi> rois;
  DcmSequenceOfItems* seq = nullptr;
  if (ds->findAndGetSequence(DCM_StructureSetROISequence, seq).good() && seq)
    for (unsigned long i = 0; i < seq->card(); ++i)
      rois.push_back({text(seq->getItem(i), DCM_ROINumber), text(seq->getItem(i), DCM_ROIName)});
  if (rois.empty()) throw InputError(path + ": no Structure Set ROI Sequence (not an RT Structure Set?)");
  return rois;
}

void checkRtStructRoi(const std::string& path, const std::string& roi) {
  const auto rois = listRtStructRois(path);
  if (roi.empty()) return;
  std::string avail;
  for (const auto& r : rois) {
    if (sameRoiNumber(r.number, roi) || r.name == roi) return;
    avail += (avail.empty() ? "" : ", ") + r.number + " '" + r.name + "'";
  }
  throw InputError(path + ": no ROI '" + roi + "' (by number or name); available: " + avail);
}

}  // namespace voxlab::contour
