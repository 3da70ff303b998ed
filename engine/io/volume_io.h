// Format-agnostic volume loading: picks the reader from the file extension.
#pragma once

#include <string>

#include "core/volume.h"
#include "io/read_options.h"

namespace voxlab::io {

/// @brief Reads a volume, choosing the reader from the (case-insensitive) extension:
/// .nrrd / .nhdr → readNrrd(), .nii / .nii.gz → readNifti(), .vdb → readVdb() (first FloatGrid,
/// then the non-finite policy of @p opt is applied). Raw files need dimensions: use readRaw().
/// @param path  volume file
/// @param opt   reader options (non-finite policy)
/// @throws InputError for an unknown extension, naming the supported ones, and for any error of
///         the chosen reader
AnyVolume readVolume(const std::string& path, const ReadOptions& opt = {});

}  // namespace voxlab::io
