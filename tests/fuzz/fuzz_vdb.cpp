// libFuzzer target: the OpenVDB reader (first FloatGrid, densified over its active box).
#include "fuzz_util.h"
#include "io/vdb_io.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  voxlab::fuzz::smallMemoryLimit();
  const std::string path = voxlab::fuzz::scratch(data, size, ".vdb");
  voxlab::fuzz::refusedOrRead([&] { voxlab::io::readVdb(path); });
  return 0;
}
