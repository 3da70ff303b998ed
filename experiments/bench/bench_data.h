// Data the benchmark binaries share: where ../shared/data is, and the CThead slice stack.
#pragma once

#include <cstdlib>
#include <string>
#include <variant>

#include "core/volume.h"
#include "io/raw_reader.h"

namespace voxlab::bench {

/// VOXLAB_SHARED_DATA, else ../shared/data (run the benchmarks from the repository root).
inline std::string sharedData() {
  const char* env = std::getenv("VOXLAB_SHARED_DATA");
  return env && *env ? std::string(env) : std::string("../shared/data");
}

/// The 113 big-endian uint16 CThead slices (256 x 256, spacing 1, 1, 2); throws if absent.
inline Volume<uint16_t> readCthead() {
  io::RawOptions o;
  o.path = sharedData() + "/volumes/cthead/CThead.%d";
  o.nx = 256;
  o.ny = 256;
  o.nz = 113;
  o.type = VoxelType::u16;
  o.big_endian = true;
  o.spacing = {1, 1, 2};
  return std::get<Volume<uint16_t>>(io::readRaw(o));
}

}  // namespace voxlab::bench
