// libFuzzer target: the NRRD reader (attached and detached headers, raw and gzip data).
#include "fuzz_util.h"
#include "io/nrrd_reader.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  voxlab::fuzz::smallMemoryLimit();
  const std::string path = voxlab::fuzz::scratch(data, size, ".nrrd");
  voxlab::fuzz::refusedOrRead([&] { voxlab::io::readNrrd(path); });
  return 0;
}
