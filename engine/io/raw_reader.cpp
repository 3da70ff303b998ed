// Raw volume reader (single file or printf-pattern slice stack) and the byte-order / file-size
// helpers shared with the NRRD reader.
#include "io/raw_reader.h"

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <memory>
#include <sstream>
#include <system_error>
#include <vector>

#include "core/error.h"

namespace voxlab::io {

namespace detail {

bool hostIsBigEndian() {
#if defined(__BYTE_ORDER__) && defined(__ORDER_BIG_ENDIAN__)
  return __BYTE_ORDER__ == __ORDER_BIG_ENDIAN__;
#else
  const uint16_t probe = 1;
  unsigned char first = 0;
  std::memcpy(&first, &probe, 1);
  return first == 0;
#endif
}

void swapBytesInPlace(void* data, size_t count, size_t elem_bytes) {
  auto* p = static_cast<unsigned char*>(data);
  switch (elem_bytes) {
    case 1: return;
    case 2:
      for (size_t i = 0; i < count; ++i) {
        uint16_t v;
        std::memcpy(&v, p + 2 * i, 2);
        v = __builtin_bswap16(v);
        std::memcpy(p + 2 * i, &v, 2);
      }
      return;
    case 4:
      for (size_t i = 0; i < count; ++i) {
        uint32_t v;
        std::memcpy(&v, p + 4 * i, 4);
        v = __builtin_bswap32(v);
        std::memcpy(p + 4 * i, &v, 4);
      }
      return;
    case 8:
      for (size_t i = 0; i < count; ++i) {
        uint64_t v;
        std::memcpy(&v, p + 8 * i, 8);
        v = __builtin_bswap64(v);
        std::memcpy(p + 8 * i, &v, 8);
      }
      return;
    default:
      for (size_t i = 0; i < count; ++i) {
        unsigned char* e = p + elem_bytes * i;
        for (size_t a = 0, b = elem_bytes - 1; a < b; ++a, --b) std::swap(e[a], e[b]);
      }
  }
}

int64_t fileSizeOrThrow(const std::string& path) {
  std::error_code ec;
  const auto st = std::filesystem::status(path, ec);
  if (ec || !std::filesystem::exists(st)) throw InputError(path + ": file not found");
  if (std::filesystem::is_directory(st)) throw InputError(path + ": is a directory, expected a file");
  const auto size = std::filesystem::file_size(path, ec);
  if (ec) throw InputError(path + ": cannot determine file size (" + ec.message() + ")");
  return int64_t(size);
}

std::string sizeMismatchMessage(const std::string& file, int64_t expected, const std::string& dims,
                                const std::string& type_name, int64_t header_bytes, int64_t found) {
  std::ostringstream os;
  os << file << ": expected " << expected << " bytes for " << dims << ' ' << type_name;
  if (header_bytes > 0) os << " (+" << header_bytes << " header bytes)";
  os << ", found " << found;
  return os.str();
}

std::string dimsText(int64_t nx, int64_t ny, int64_t nz, bool with_z) {
  std::ostringstream os;
  os << nx << "×" << ny;
  if (with_z) os << "×" << nz;
  return os.str();
}

void readFileBytes(const std::string& path, int64_t offset, void* dst, size_t bytes) {
  std::unique_ptr<std::FILE, int (*)(std::FILE*)> f(std::fopen(path.c_str(), "rb"), &std::fclose);
  if (!f) throw InputError(path + ": cannot open (" + std::strerror(errno) + ")");
  if (offset > 0 && std::fseek(f.get(), long(offset), SEEK_SET) != 0)
    throw InputError(path + ": cannot seek to byte " + std::to_string(offset));
  const size_t got = std::fread(dst, 1, bytes, f.get());
  if (got != bytes) {
    throw InputError(path + ": read " + std::to_string(got) + " of " + std::to_string(bytes) +
                     " bytes starting at byte " + std::to_string(offset));
  }
}

}  // namespace detail

namespace {
/// Widest zero-padded slice number a pattern may ask for ("%032d").
constexpr int kMaxSliceWidth = 32;
}  // namespace

bool isSlicePattern(const std::string& path) { return path.find('%') != std::string::npos; }

std::string expandSlicePattern(const std::string& pattern, int64_t number) {
  // Validate: exactly one conversion of the form %[flags][width]{d,i,u} besides "%%".
  int conversions = 0;
  std::string fmt;  // pattern rewritten with the conversion widened to long long
  for (size_t i = 0; i < pattern.size(); ++i) {
    if (pattern[i] != '%') {
      fmt += pattern[i];
      continue;
    }
    if (i + 1 < pattern.size() && pattern[i + 1] == '%') {
      fmt += "%%";
      ++i;
      continue;
    }
    size_t j = i + 1;
    // (std::strchr would also "find" a NUL byte: its terminator.)
    auto oneOf = [&](size_t at, const char* set) {
      return at < pattern.size() && pattern[at] != '\0' && std::strchr(set, pattern[at]);
    };
    while (oneOf(j, "-+ 0#")) ++j;
    const size_t width_at = j;
    while (j < pattern.size() && pattern[j] >= '0' && pattern[j] <= '9') ++j;
    // A field width beyond a file-name component's length can only be a mistake (and would
    // make every file name, message and CSV cell that large).
    if (j - width_at > 2 || (j > width_at && std::stoi(pattern.substr(width_at, j - width_at)) > kMaxSliceWidth))
      throw InputError(pattern.substr(0, 200) + ": slice pattern field width '" +
                       pattern.substr(width_at, std::min<size_t>(j - width_at, 20)) + "' is too large (at most " +
                       std::to_string(kMaxSliceWidth) + ")");
    if (!oneOf(j, "diu")) {
      throw InputError(pattern + ": slice pattern must hold one integer conversion such as %d or %03d");
    }
    fmt += pattern.substr(i, j - i) + "ll" + pattern[j];
    ++conversions;
    i = j;
  }
  if (conversions != 1)
    throw InputError(pattern + ": slice pattern must hold exactly one integer conversion such as %d or %03d");
  if (pattern.find('\0') != std::string::npos) throw InputError("slice pattern holds a NUL byte");
  const int n = std::snprintf(nullptr, 0, fmt.c_str(), static_cast<long long>(number));
  if (n < 0) throw InputError(pattern.substr(0, 200) + ": cannot expand the slice pattern");
  std::string out(size_t(n) + 1, '\0');
  std::snprintf(out.data(), out.size(), fmt.c_str(), static_cast<long long>(number));
  out.resize(size_t(n));
  return out;
}

namespace {

/// The files of a raw volume, every size checked against the layout before anything is read.
struct RawPlan {
  std::vector<std::string> files;
  int64_t data_bytes = 0;  ///< per file, after the header
};

RawPlan planRaw(const RawOptions& opt) {
  if (opt.path.empty()) throw InputError("raw volume: no file name given");
  if (opt.nx <= 0 || opt.ny <= 0 || opt.nz <= 0) {
    std::ostringstream os;
    os << opt.path << ": raw dimensions must be positive, got " << opt.nx << "×" << opt.ny << "×" << opt.nz;
    throw InputError(os.str());
  }
  if (opt.header_bytes < 0)
    throw InputError(opt.path + ": header_bytes must be >= 0, got " + std::to_string(opt.header_bytes));
  const bool pattern = isSlicePattern(opt.path);
  if (pattern && opt.slice_step == 0) throw InputError(opt.path + ": slice_step must not be 0");
  const size_t voxel_bytes = voxelTypeBytes(opt.type);
  checkedVolumeBytes(opt.nx, opt.ny, opt.nz, voxel_bytes, opt.path);
  const int64_t slice_voxels = opt.nx * opt.ny;
  const char* tname = voxelTypeName(opt.type);

  RawPlan plan;
  if (pattern) {
    plan.files.reserve(size_t(opt.nz));
    for (int64_t k = 0; k < opt.nz; ++k)
      plan.files.push_back(expandSlicePattern(opt.path, int64_t(opt.slice_first) + k * int64_t(opt.slice_step)));
  } else {
    plan.files.push_back(opt.path);
  }
  const int64_t voxels_per_file = pattern ? slice_voxels : slice_voxels * opt.nz;
  plan.data_bytes = voxels_per_file * int64_t(voxel_bytes);
  const int64_t expected = opt.header_bytes + plan.data_bytes;
  const std::string dims = detail::dimsText(opt.nx, opt.ny, opt.nz, !pattern && opt.nz > 1);
  for (const auto& f : plan.files) {
    const int64_t found = detail::fileSizeOrThrow(f);
    if (found != expected)
      throw InputError(detail::sizeMismatchMessage(f, expected, dims, tname, opt.header_bytes, found));
  }
  return plan;
}

template <class T>
AnyVolume readRawTyped(const RawOptions& opt, const RawPlan& plan) {
  Volume<T> vol(opt.nx, opt.ny, opt.nz, opt.spacing, opt.origin);
  auto* dst = reinterpret_cast<unsigned char*>(vol.data());
  for (size_t f = 0; f < plan.files.size(); ++f)
    detail::readFileBytes(plan.files[f], opt.header_bytes, dst + f * size_t(plan.data_bytes), size_t(plan.data_bytes));
  if (sizeof(T) > 1 && opt.big_endian != detail::hostIsBigEndian())
    detail::swapBytesInPlace(vol.data(), vol.size(), sizeof(T));

  AnyVolume out(std::move(vol));
  handleNonFinite(out, opt.read, opt.path);
  return out;
}

}  // namespace

void probeRaw(const RawOptions& opt) { planRaw(opt); }

AnyVolume readRaw(const RawOptions& opt) {
  const RawPlan plan = planRaw(opt);
  switch (opt.type) {
    case VoxelType::u8: return readRawTyped<uint8_t>(opt, plan);
    case VoxelType::i16: return readRawTyped<int16_t>(opt, plan);
    case VoxelType::u16: return readRawTyped<uint16_t>(opt, plan);
    case VoxelType::f32: return readRawTyped<float>(opt, plan);
  }
  throw InputError(opt.path + ": unknown voxel type");
}

}  // namespace voxlab::io
