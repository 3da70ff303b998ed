// libFuzzer target: the raw reader. The first 8 bytes choose the layout (dims, type, byte order,
// header bytes), the rest is the file.
#include "fuzz_util.h"
#include <limits>

#include "io/raw_reader.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  voxlab::fuzz::smallMemoryLimit();
  if (size < 8) return 0;
  voxlab::io::RawOptions o;
  o.nx = int64_t(data[0]) - 8;  // non-positive sizes too
  o.ny = int64_t(data[1]) * 3;
  o.nz = int64_t(data[2]) << (data[3] & 31);
  o.type = voxlab::VoxelType(data[4] % 4);
  o.big_endian = data[5] & 1;
  o.header_bytes = int64_t(data[6]) - 4;
  o.read.non_finite =
      (data[7] & 1) ? voxlab::io::ReadOptions::NonFinite::replace : voxlab::io::ReadOptions::NonFinite::error;
  o.read.replacement = (data[7] & 2) ? 0.0 : std::numeric_limits<double>::quiet_NaN();
  o.path = voxlab::fuzz::scratch(data + 8, size - 8, ".raw");
  voxlab::fuzz::refusedOrRead([&] { voxlab::io::readRaw(o); });
  return 0;
}
