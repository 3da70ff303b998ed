#include "core/volume.h"

#include <unistd.h>

#include <atomic>
#include <cstdio>

#include "core/error.h"

namespace voxlab {

namespace {

int64_t defaultMaxBytes() {
  const long pages = sysconf(_SC_PHYS_PAGES), page = sysconf(_SC_PAGESIZE);
  if (pages <= 0 || page <= 0) return int64_t(8) << 30;  // unknown: 8 GiB
  return int64_t(pages) * int64_t(page) / 2;
}

std::atomic<int64_t> g_max_bytes{0};

std::string humanBytes(double b) {
  char buf[64];
  const char* units[] = {"bytes", "KiB", "MiB", "GiB", "TiB", "PiB", "EiB"};
  int u = 0;
  while (b >= 1024 && u < 6) b /= 1024, ++u;
  std::snprintf(buf, sizeof buf, u ? "%.3g %s" : "%.0f %s", b, units[u]);
  return buf;
}

}  // namespace

int64_t maxVolumeBytes() {
  const int64_t v = g_max_bytes.load(std::memory_order_relaxed);
  return v > 0 ? v : defaultMaxBytes();
}

void setMaxVolumeBytes(int64_t bytes) { g_max_bytes.store(bytes > 0 ? bytes : 0, std::memory_order_relaxed); }

int64_t checkedVolumeBytes(int64_t nx, int64_t ny, int64_t nz, size_t elem_bytes, const std::string& what) {
  const std::string dims = std::to_string(nx) + "×" + std::to_string(ny) + "×" + std::to_string(nz);
  if (nx <= 0 || ny <= 0 || nz <= 0) throw InputError(what + ": volume dimensions " + dims + " must be positive");
  int64_t xy = 0, n = 0, bytes = 0;
  const bool overflow = __builtin_mul_overflow(nx, ny, &xy) || __builtin_mul_overflow(xy, nz, &n) ||
                        __builtin_mul_overflow(n, int64_t(elem_bytes), &bytes);
  const int64_t limit = maxVolumeBytes();
  if (overflow || bytes > limit) {
    const double need = double(nx) * double(ny) * double(nz) * double(elem_bytes);
    throw InputError(what + ": a " + dims + " volume of " + std::to_string(elem_bytes) + "-byte voxels needs " +
                     humanBytes(need) + ", over the limit of " + humanBytes(double(limit)) +
                     " (--max-bytes; default half the physical memory)");
  }
  return bytes;
}

const char* voxelTypeName(VoxelType t) {
  switch (t) {
    case VoxelType::u8: return "uint8";
    case VoxelType::i16: return "int16";
    case VoxelType::u16: return "uint16";
    case VoxelType::f32: return "float";
  }
  return "?";
}

size_t voxelTypeBytes(VoxelType t) {
  switch (t) {
    case VoxelType::u8: return 1;
    case VoxelType::i16: return 2;
    case VoxelType::u16: return 2;
    case VoxelType::f32: return 4;
  }
  return 0;
}

VoxelType parseVoxelType(const std::string& s) {
  if (s == "uint8" || s == "u8" || s == "uchar") return VoxelType::u8;
  if (s == "int16" || s == "i16" || s == "short") return VoxelType::i16;
  if (s == "uint16" || s == "u16" || s == "ushort") return VoxelType::u16;
  if (s == "float" || s == "float32" || s == "f32") return VoxelType::f32;
  throw InputError("unknown voxel type '" + s + "' (expected uint8, int16, uint16 or float)");
}

Volume<float> toFloat(const AnyVolume& v) {
  return std::visit([](const auto& vol) { return toFloat(vol); }, v);
}

}  // namespace voxlab
