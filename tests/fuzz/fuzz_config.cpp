// libFuzzer target: the YAML config loader and validator (what `voxlab check` runs).
#include "config.h"
#include "fuzz_util.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  voxlab::driver::Diagnostics d;
  voxlab::fuzz::refusedOrRead([&] { voxlab::driver::loadConfigText(text, "fuzz.yaml", {}, d); });
  return 0;
}
