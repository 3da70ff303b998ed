// Reader for headerless binary volumes: one file holding all slices, or one file per z slice
// named by a printf-style pattern (e.g. the CThead stack "CThead.%d", 1…113). Also declares the
// small byte-order and file-size helpers the other readers share.
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>

#include "core/vec.h"
#include "core/volume.h"
#include "io/read_options.h"

namespace voxlab::io {

/// @brief Layout of a raw (headerless) volume.
struct RawOptions {
  /// A single file, OR a printf-style slice pattern like "/data/cthead/CThead.%d" (one integer
  /// conversion such as %d or %03d): then there is one file per z slice.
  std::string path;
  int64_t nx = 0, ny = 0, nz = 0;
  VoxelType type = VoxelType::u8;
  /// Byte order of the file(s); swapped on reading when it differs from the host's.
  bool big_endian = false;
  /// Bytes skipped at the start of each file.
  int64_t header_bytes = 0;
  /// Slice numbering when `path` is a pattern: z slice k is file number slice_first + k*slice_step.
  int slice_first = 1, slice_step = 1;
  Vec3 spacing{1, 1, 1};
  Vec3 origin{0, 0, 0};
  ReadOptions read;
};

/// @brief Reads a raw volume (single file or slice stack).
///
/// Every file's size is checked before any data is read: it must be exactly
/// header_bytes + voxels × bytes-per-voxel, otherwise InputError, e.g.
/// "CThead.7: expected 131072 bytes for 256×256 uint16, found 65536" (slice files) or
/// "head.raw: expected 14811140 bytes for 256×256×113 uint16 (+4 header bytes), found 65536".
/// A missing file gives "<file>: file not found". Float data goes through handleNonFinite().
/// @param opt  file name or pattern, dimensions, voxel type, byte order, header size, geometry
/// @return the volume in the requested voxel type
AnyVolume readRaw(const RawOptions& opt);

/// @brief Every check readRaw() makes before reading (the layout, the slice pattern, each
/// file's existence and size), without reading any voxel.
/// @throws InputError with readRaw()'s messages
void probeRaw(const RawOptions& opt);

/// @brief True when `path` contains a printf-style slice pattern ('%').
/// @param path  file name or pattern
bool isSlicePattern(const std::string& path);

/// @brief Expands a slice pattern with one integer conversion (e.g. "CThead.%d", "img%03d.raw").
/// @param pattern  printf-style pattern; "%%" stands for a literal '%'
/// @param number   the slice file number
/// @throws InputError when the pattern does not hold exactly one integer conversion
std::string expandSlicePattern(const std::string& pattern, int64_t number);

namespace detail {

/// True on big-endian hosts.
bool hostIsBigEndian();
/// Reverses the bytes of each of `count` elements of `elem_bytes` bytes (2, 4 or 8) in place.
void swapBytesInPlace(void* data, size_t count, size_t elem_bytes);
/// Size of a regular file in bytes; throws InputError "<file>: file not found" otherwise.
int64_t fileSizeOrThrow(const std::string& path);
/// "<file>: expected N bytes for <dims> <type>[ (+H header bytes)], found M".
std::string sizeMismatchMessage(const std::string& file, int64_t expected, const std::string& dims,
                                const std::string& type_name, int64_t header_bytes, int64_t found);
/// "256×256" or "256×256×113".
std::string dimsText(int64_t nx, int64_t ny, int64_t nz, bool with_z);
/// Reads exactly `bytes` bytes at `offset` of `path` into `dst`; throws InputError on failure.
void readFileBytes(const std::string& path, int64_t offset, void* dst, size_t bytes);

}  // namespace detail

}  // namespace voxlab::io
