// libFuzzer target: the NIfTI-1 reader (plain and gzip-compressed .nii).
#include "fuzz_util.h"
#include "io/nifti_reader.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  voxlab::fuzz::smallMemoryLimit();
  const std::string path = voxlab::fuzz::scratch(data, size, ".nii");
  voxlab::fuzz::refusedOrRead([&] { voxlab::io::readNifti(path); });
  return 0;
}
