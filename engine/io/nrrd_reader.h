// NRRD (teem "nearly raw raster data") reader and writer for 3D scalar volumes: attached
// (.nrrd) and detached (.nhdr) headers, single / pattern / LIST data files, raw and gzip
// encodings.
#pragma once

#include <string>

#include "core/volume.h"
#include "io/orientation.h"
#include "io/read_options.h"

namespace voxlab::io {

/// @brief Reads a 3D NRRD volume.
///
/// Supported: attached headers (data after the first blank line) and detached headers whose
/// `data file:` is one file name, a pattern `fmt min max step [subdim]` (e.g.
/// `data file: quarter.%d 1 93 1`) or `LIST [subdim]` followed by one file name per line;
/// relative data file names are relative to the header's directory. Fields used: `type`,
/// `dimension` (must be 3), `sizes`, `endian`, `encoding` (raw, gzip/gz; anything else is
/// "<file>: unsupported NRRD encoding 'bzip2' (supported: raw, gzip)"), `space`,
/// `space directions` (else signed `spacings` on the diagonal), `space origin`, `byte skip`
/// (-1 = data at the end, raw only; for gzip it counts decompressed bytes), `line skip`.
/// Comments (`#`) and `key:=value` lines are ignored.
///
/// Orientation (io/orientation.h): the index-to-world matrix is converted from the file's
/// `space` into LPS and the voxels are reordered into the canonical frame (i, j, k along +x, +y,
/// +z, positive spacing, origin = world position of the canonical voxel 0); flips and axis
/// permutations are exact, oblique directions are refused naming the matrix.
///
/// Voxel types: uchar/uint8 → uint8, short/int16 → int16, ushort/uint16 → uint16, float → float.
/// NOTE: int8, int32, uint32, int64, uint64 and double are converted to float (values beyond
/// 2^24 lose precision). Every data file's size (or decompressed size) is checked against the
/// header, e.g. "quarter.7: expected 8192 bytes for 64×64 int16, found 4096". Float results go
/// through handleNonFinite().
/// @param path  the .nrrd or .nhdr file
/// @param opt   non-finite policy for float data
/// @return the volume in the canonical frame, spacing and origin from the header
AnyVolume readNrrd(const std::string& path, const ReadOptions& opt = {});

/// @brief Parses and checks a NRRD header and its data files (existence, sizes; gzip against the
/// largest deflate ratio) and places it in the canonical frame, without reading any sample.
/// @throws InputError exactly as readNrrd() would for the header and the file sizes
VolumeHeader probeNrrd(const std::string& path);

/// @brief Writes a volume as an attached-header NRRD (host byte order) with `space directions`
/// holding the spacing and `space origin` the origin, so readNrrd() restores it exactly.
/// @param vol   the volume
/// @param path  output file (conventionally .nrrd)
/// @param gzip  gzip-compress the data (encoding: gzip) instead of raw
/// @throws InputError when the file cannot be written
void writeNrrd(const AnyVolume& vol, const std::string& path, bool gzip = false);

}  // namespace voxlab::io
