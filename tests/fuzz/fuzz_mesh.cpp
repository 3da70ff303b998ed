// libFuzzer target: mesh import through OpenMesh (the first byte picks PLY, OFF, OBJ or STL).
#include "core/mesh.h"
#include "fuzz_util.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  if (size < 1) return 0;
  static const char* exts[] = {".ply", ".off", ".obj", ".stl"};
  const std::string path = voxlab::fuzz::scratch(data + 1, size - 1, exts[data[0] % 4]);
  voxlab::fuzz::refusedOrRead([&] { voxlab::readMesh(path); });
  return 0;
}
