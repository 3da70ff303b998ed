// Shared helpers for the io tests: a self-deleting temp directory, byte-level file writers and a
// check that a call throws InputError with an exact message.
#pragma once

#include <gtest/gtest.h>

#include <atomic>
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include <unistd.h>
#include <zlib.h>

#include "core/error.h"

namespace voxlab::iotest {

/// A fresh directory under the system temp dir, removed (recursively) on destruction.
class TempDir {
 public:
  TempDir() {
    static std::atomic<int> counter{0};
    const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
    std::string name = "voxlab_io_" + std::to_string(::getpid()) + "_" + std::to_string(counter++);
    if (info) name += std::string("_") + info->test_suite_name() + "_" + info->name();
    path_ = std::filesystem::temp_directory_path() / name;
    std::filesystem::remove_all(path_);
    std::filesystem::create_directories(path_);
  }
  ~TempDir() {
    std::error_code ec;
    std::filesystem::remove_all(path_, ec);
  }
  TempDir(const TempDir&) = delete;
  TempDir& operator=(const TempDir&) = delete;
  /// Absolute path of a file inside the directory.
  std::string file(const std::string& name) const { return (path_ / name).string(); }
  std::string dir() const { return path_.string(); }

 private:
  std::filesystem::path path_;
};

inline void writeBytes(const std::string& path, const void* data, size_t n) {
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  out.write(static_cast<const char*>(data), std::streamsize(n));
  ASSERT_TRUE(bool(out)) << "cannot write " << path;
}
inline void writeBytes(const std::string& path, const std::string& bytes) {
  writeBytes(path, bytes.data(), bytes.size());
}
inline std::string readAll(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  return std::string(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
}

/// Appends the bytes of `v` to `out` in little- or big-endian order.
template <class T>
void putValue(std::string& out, T v, bool big_endian) {
  unsigned char b[sizeof(T)];
  std::memcpy(b, &v, sizeof(T));
  const uint16_t probe = 1;
  const bool host_big = *reinterpret_cast<const unsigned char*>(&probe) == 0;
  if (host_big != big_endian)
    for (size_t i = 0; i < sizeof(T) / 2; ++i) std::swap(b[i], b[sizeof(T) - 1 - i]);
  out.append(reinterpret_cast<const char*>(b), sizeof(T));
}

/// The bytes of a gzip stream (one member, fastest level) holding `data`.
inline std::string gzipBytes(const std::string& data) {
  z_stream zs{};
  deflateInit2(&zs, Z_BEST_SPEED, Z_DEFLATED, 16 + MAX_WBITS, 8, Z_DEFAULT_STRATEGY);
  std::string out(deflateBound(&zs, uLong(data.size())) + 64, '\0');
  zs.next_in = reinterpret_cast<Bytef*>(const_cast<char*>(data.data()));
  zs.avail_in = uInt(data.size());
  zs.next_out = reinterpret_cast<Bytef*>(out.data());
  zs.avail_out = uInt(out.size());
  deflate(&zs, Z_FINISH);
  out.resize(zs.total_out);
  deflateEnd(&zs);
  return out;
}

/// The directory of the shared real data (../shared/data/volumes), or "" when absent.
inline std::string sharedVolumes() {
  const std::string d = std::string(VOXLAB_SHARED_DATA) + "/volumes";
  return std::filesystem::is_directory(d) ? d : std::string();
}

}  // namespace voxlab::iotest

/// Expects `stmt` to throw voxlab::InputError whose what() equals `msg` exactly.
#define EXPECT_INPUT_ERROR(stmt, msg)                                                               \
  do {                                                                                              \
    try {                                                                                           \
      stmt;                                                                                         \
      ADD_FAILURE() << "expected InputError: " << (msg);                                            \
    } catch (const voxlab::InputError& e_) { EXPECT_EQ(std::string(e_.what()), std::string(msg)); } \
  } while (0)

/// Skips the test when the shared real-data folder is missing; binds `var` to its volumes dir.
#define REQUIRE_SHARED_VOLUMES(var)                        \
  const std::string var = voxlab::iotest::sharedVolumes(); \
  if (var.empty()) { GTEST_SKIP() << "../shared/data not found: " << VOXLAB_SHARED_DATA << "/volumes"; }
