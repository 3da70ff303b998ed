// DICOM RT Structure Set reader (DCMTK): the CLOSED_PLANAR contours of one ROI as a contour stack.
#pragma once

#include <string>
#include <vector>

#include "core/contours.h"

namespace voxlab::contour {

/// @brief Reads the CLOSED_PLANAR contours of one ROI of an RT Structure Set: Structure Set ROI
/// Sequence (number, name) → ROI Contour Sequence (referenced ROI) → Contour Sequence (Contour
/// Geometric Type, Contour Data x\y\z in mm). Each contour's slice z is that of its points,
/// which must agree within 1e-3 mm (planar, z = const); a repeated closing point is dropped.
/// @param roi ROI number or name; empty = the first ROI (in Structure Set ROI order) with a
///        CLOSED_PLANAR contour. An unknown ROI is an InputError listing the available ones.
/// @param notes if given, receives one line per skipped item (POINT, OPEN_PLANAR, …) of the chosen
///        ROI and per ROI passed over when choosing automatically.
/// Files with or without a DICOM file meta header are accepted.
ContourStack readRtStruct(const std::string& path, const std::string& roi, std::vector<std::string>* notes = nullptr);

/// As above; `skipped_items` (if given) receives the number of contour items of the chosen ROI
/// that were skipped (not CLOSED_PLANAR).
ContourStack readRtStruct(const std::string& path, const std::string& roi, std::vector<std::string>* notes,
                          size_t* skipped_items);

}  // namespace voxlab::contour
