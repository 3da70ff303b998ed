// libFuzzer target: the contour-file parser and the stack validation that follows it.
#include "contour/contour_io.h"
#include "fuzz_util.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  voxlab::fuzz::refusedOrRead(
      [&] { voxlab::contour::validateContours(voxlab::contour::parseContours(text, "fuzz.contours")); });
  return 0;
}
