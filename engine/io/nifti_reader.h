// NIfTI-1 reader for single-file 3D volumes (.nii and gzipped .nii.gz), either byte order.
#pragma once

#include <string>

#include "core/volume.h"
#include "io/read_options.h"

namespace voxlab::io {

/// @brief Reads a single-file NIfTI-1 volume (.nii or .nii.gz; gzip is detected from the
/// content, not the name).
///
/// The byte order is detected from sizeof_hdr (348). dim[0] must be 3 (or larger with every
/// extra dimension of size 1, e.g. 4 with dim[4] == 1); sizes come from dim[1..3], spacing from
/// |pixdim[1..3]|, origin from qoffset_x/y/z when qform_code > 0 (else 0; sform and the
/// orientation are not used); data starts at vox_offset.
/// Datatypes: uint8 (2), int16 (4), uint16 (512), float32 (16) keep their type; int8 (256),
/// int32 (8), uint32 (768), int64 (1024), uint64 (1280), float64 (64) are converted to float.
/// When scl_slope != 0 and (scl_slope, scl_inter) != (1, 0) values become float
/// slope * v + inter. Short data gives "<file>: expected N bytes for 197×233×189 uint8
/// (+352 header bytes), found M". Float results go through handleNonFinite().
/// @param path  .nii or .nii.gz file
/// @param opt   non-finite policy for float data
/// @return the volume
AnyVolume readNifti(const std::string& path, const ReadOptions& opt = {});

}  // namespace voxlab::io
