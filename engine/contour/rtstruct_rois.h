// The ROI list of a DICOM RT Structure Set (number and name of each Structure Set ROI), read
// without loading any Contour Data: what `voxlab check` verifies a config's `roi` against.
#pragma once

#include <string>
#include <vector>

namespace voxlab::contour {

struct RtStructRoi {
  std::string number, name;
};

/// @brief Reads the Structure Set ROI Sequence of an RT Structure Set (values longer than a few
/// hundred bytes, i.e. the Contour Data, are left on disk).
/// @throws InputError for a missing or unreadable file, a Modality other than RTSTRUCT, or no ROI
std::vector<RtStructRoi> listRtStructRois(const std::string& path);

/// @brief The ROI a `roi` parameter names (by number, then by name; empty = none asked for).
/// @throws InputError "<file>: no ROI 'x' (by number or name); available: 1 'Body', 2 'PTV'"
void checkRtStructRoi(const std::string& path, const std::string& roi);

}  // namespace voxlab::contour
