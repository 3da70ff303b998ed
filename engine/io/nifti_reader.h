// NIfTI-1 and NIfTI-2 reader for single-file 3D volumes (.nii and gzipped .nii.gz), either byte order.
#pragma once

#include <string>

#include "core/volume.h"
#include "io/orientation.h"
#include "io/read_options.h"

namespace voxlab::io {

/// @brief Reads a single-file NIfTI-1 or NIfTI-2 volume (.nii or .nii.gz; gzip is detected from
/// the content, not the name).
///
/// The version and byte order are detected from sizeof_hdr (348 or 540). dim[0] must be 3 (or
/// larger with every extra dimension of size 1, e.g. 4 with dim[4] == 1); sizes come from
/// dim[1..3]; data starts at vox_offset. Orientation: niftilib (libnifti2) validates the
/// header and computes its transforms; the index-to-world is the sform when sform_code > 0,
/// else the qform when qform_code > 0 (both RAS, converted to LPS), else diag(|pixdim[1..3]|)
/// with no anatomical frame. The voxels are reordered into the canonical frame of
/// io/orientation.h (flips and permutations exact; oblique transforms refused naming the matrix).
/// Datatypes: uint8 (2), int16 (4), uint16 (512), float32 (16) keep their type; int8 (256),
/// int32 (8), uint32 (768), int64 (1024), uint64 (1280), float64 (64) are converted to float.
/// When scl_slope != 0 and (scl_slope, scl_inter) != (1, 0) values become float
/// slope * v + inter. Short data gives "<file>: expected N bytes for 197×233×189 uint8
/// (+352 header bytes), found M". Float results go through handleNonFinite().
/// @param path  .nii or .nii.gz file
/// @param opt   non-finite policy for float data
/// @return the volume in the canonical frame
AnyVolume readNifti(const std::string& path, const ReadOptions& opt = {});

/// @brief Checks a NIfTI header against the file (sizes against the file or its largest gzip
/// expansion) and places it in the canonical frame, without reading the samples.
VolumeHeader probeNifti(const std::string& path);

}  // namespace voxlab::io
