// libFuzzer target: the DICOM RT Structure Set reader (DCMTK).
#include "contour/rtstruct.h"
#include "fuzz_util.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string path = voxlab::fuzz::scratch(data, size, ".dcm");
  voxlab::fuzz::refusedOrRead([&] { voxlab::contour::readRtStruct(path, ""); });
  return 0;
}
