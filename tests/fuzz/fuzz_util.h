// Shared by the libFuzzer targets: the readers take file names, so each input is written to a
// per-process scratch file first. A reader may refuse an input only with InputError; any other
// exception, a crash, a leak or undefined behaviour is a finding.
#pragma once

#include <unistd.h>

#include <cstdint>
#include <cstdio>
#include <string>

#include "core/error.h"
#include "core/volume.h"

namespace voxlab::fuzz {

/// Writes the input to a scratch file with the given extension; returns its path.
inline std::string scratch(const uint8_t* data, size_t size, const std::string& ext) {
  static const std::string dir = [] {
    const char* shm = "/dev/shm";
    return std::string(access(shm, W_OK) == 0 ? shm : "/tmp");
  }();
  const std::string path = dir + "/voxlab_fuzz_" + std::to_string(getpid()) + ext;
  std::FILE* f = std::fopen(path.c_str(), "wb");
  if (!f) __builtin_trap();
  if (size) std::fwrite(data, 1, size, f);
  std::fclose(f);
  return path;
}

/// Keeps a fuzzed header's claims small: a valid claim of a few GB would otherwise make every
/// execution slow (the limit is what `--max-bytes` sets for a run).
inline void smallMemoryLimit() {
  static const bool once = [] {
    setMaxVolumeBytes(int64_t(64) << 20);
    return true;
  }();
  (void)once;
}

/// Runs `f`, accepting InputError as the reader's refusal.
template <class F>
void refusedOrRead(F&& f) {
  try {
    f();
  } catch (const InputError&) {}
}

}  // namespace voxlab::fuzz
