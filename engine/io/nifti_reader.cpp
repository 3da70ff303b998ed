// NIfTI-1 single-file reader (.nii / .nii.gz via zlib's transparent gzread), both byte orders.
#include "io/nifti_reader.h"

#include <zlib.h>

#include <cmath>
#include <cstdio>
#include <cstring>
#include <iomanip>
#include <memory>
#include <sstream>
#include <vector>

#include "core/error.h"
#include "io/raw_reader.h"

namespace voxlab::io {

namespace {

constexpr int kHeaderBytes = 348;

/// Field access into the raw 348-byte header with optional byte swapping.
struct HeaderView {
  const unsigned char* p;
  bool swap;
  template <class T>
  T get(size_t offset) const {
    T v;
    std::memcpy(&v, p + offset, sizeof(T));
    if (swap) detail::swapBytesInPlace(&v, 1, sizeof(T));
    return v;
  }
};

struct GzCloser {
  void operator()(gzFile_s* f) const { gzclose(f); }
};
using GzPtr = std::unique_ptr<gzFile_s, GzCloser>;

/// Reads up to n bytes; returns the count (less than n only at the end of the data).
size_t gzReadAll(gzFile f, const std::string& path, void* dst, size_t n) {
  auto* out = static_cast<unsigned char*>(dst);
  size_t done = 0;
  while (done < n) {
    const unsigned chunk = unsigned(std::min<size_t>(n - done, size_t(1) << 30));
    const int got = gzread(f, out + done, chunk);
    if (got < 0) {
      int err = 0;
      const char* msg = gzerror(f, &err);
      throw InputError(path + ": cannot read (" + (msg ? msg : "zlib error") + ")");
    }
    if (got == 0) break;
    done += size_t(got);
  }
  return done;
}

const char* niftiTypeName(int16_t dt) {
  switch (dt) {
    case 2: return "uint8";
    case 4: return "int16";
    case 8: return "int32";
    case 16: return "float";
    case 64: return "double";
    case 256: return "int8";
    case 512: return "uint16";
    case 768: return "uint32";
    case 1024: return "int64";
    case 1280: return "uint64";
    default: return nullptr;
  }
}

size_t niftiTypeBytes(int16_t dt) {
  switch (dt) {
    case 2: case 256: return 1;
    case 4: case 512: return 2;
    case 8: case 16: case 768: return 4;
    case 64: case 1024: case 1280: return 8;
    default: return 0;
  }
}

template <class S>
void toFloatBuf(const unsigned char* src, float* dst, size_t n, double slope, double inter) {
  for (size_t i = 0; i < n; ++i) {
    S v;
    std::memcpy(&v, src + i * sizeof(S), sizeof(S));
    dst[i] = float(double(v) * slope + inter);
  }
}

void convertBuf(int16_t dt, const unsigned char* src, float* dst, size_t n, double slope, double inter) {
  switch (dt) {
    case 2: toFloatBuf<uint8_t>(src, dst, n, slope, inter); break;
    case 4: toFloatBuf<int16_t>(src, dst, n, slope, inter); break;
    case 8: toFloatBuf<int32_t>(src, dst, n, slope, inter); break;
    case 16: toFloatBuf<float>(src, dst, n, slope, inter); break;
    case 64: toFloatBuf<double>(src, dst, n, slope, inter); break;
    case 256: toFloatBuf<int8_t>(src, dst, n, slope, inter); break;
    case 512: toFloatBuf<uint16_t>(src, dst, n, slope, inter); break;
    case 768: toFloatBuf<uint32_t>(src, dst, n, slope, inter); break;
    case 1024: toFloatBuf<int64_t>(src, dst, n, slope, inter); break;
    case 1280: toFloatBuf<uint64_t>(src, dst, n, slope, inter); break;
    default: break;
  }
}

/// True when the file starts with the gzip magic bytes.
bool isGzip(const std::string& path) {
  unsigned char m[2] = {0, 0};
  std::unique_ptr<std::FILE, int (*)(std::FILE*)> f(std::fopen(path.c_str(), "rb"), &std::fclose);
  return f && std::fread(m, 1, 2, f.get()) == 2 && m[0] == 0x1f && m[1] == 0x8b;
}

/// Largest expansion of a deflate stream (RFC 1951), plus slack for the gzip header and trailer.
constexpr double kMaxDeflateRatio = 1032;

}  // namespace

AnyVolume readNifti(const std::string& path, const ReadOptions& opt) {
  const int64_t file_bytes = detail::fileSizeOrThrow(path);
  const bool compressed = isGzip(path);
  GzPtr gz(gzopen(path.c_str(), "rb"));
  if (!gz) throw InputError(path + ": cannot open");
  gzbuffer(gz.get(), 1 << 18);

  unsigned char raw[kHeaderBytes];
  const size_t got_hdr = gzReadAll(gz.get(), path, raw, kHeaderBytes);
  if (got_hdr < size_t(kHeaderBytes))
    throw InputError(path + ": not a NIfTI-1 file (" + std::to_string(got_hdr) +
                     " bytes, shorter than the 348-byte header)");
  int32_t sizeof_hdr = 0;
  std::memcpy(&sizeof_hdr, raw, 4);
  int32_t swapped = sizeof_hdr;
  detail::swapBytesInPlace(&swapped, 1, 4);
  bool swap = false;
  if (sizeof_hdr == kHeaderBytes) swap = false;
  else if (swapped == kHeaderBytes) swap = true;
  else if (sizeof_hdr == 540 || swapped == 540)
    throw InputError(path + ": NIfTI-2 files are not supported (only NIfTI-1)");
  else
    throw InputError(path + ": not a NIfTI-1 file (sizeof_hdr is " + std::to_string(sizeof_hdr) + ", expected 348)");
  const HeaderView h{raw, swap};

  if (std::memcmp(raw + 344, "ni1", 4) == 0)
    throw InputError(path + ": is the header of a NIfTI .hdr/.img pair; only single-file .nii (magic n+1) is supported");
  if (std::memcmp(raw + 344, "n+1", 4) != 0)
    throw InputError(path + ": not a NIfTI-1 file (magic is not 'n+1'; ANALYZE 7.5 is not supported)");

  int16_t dim[8];
  for (int i = 0; i < 8; ++i) dim[i] = h.get<int16_t>(40 + 2 * size_t(i));
  if (dim[0] < 3 || dim[0] > 7)
    throw InputError(path + ": NIfTI dim[0] is " + std::to_string(dim[0]) + ", expected 3 (a 3D volume)");
  for (int i = 4; i <= dim[0]; ++i)
    if (dim[i] != 1)
      throw InputError(path + ": NIfTI dim[" + std::to_string(i) + "] is " + std::to_string(dim[i]) +
                       ", expected 1 (only 3D volumes are supported)");
  for (int i = 1; i <= 3; ++i)
    if (dim[i] <= 0)
      throw InputError(path + ": NIfTI dim[" + std::to_string(i) + "] is " + std::to_string(dim[i]) + ", expected > 0");
  const int64_t nx = dim[1], ny = dim[2], nz = dim[3];

  const int16_t datatype = h.get<int16_t>(70);
  const char* tname = niftiTypeName(datatype);
  if (!tname)
    throw InputError(path + ": unsupported NIfTI datatype " + std::to_string(datatype) +
                     " (supported: uint8 2, int16 4, uint16 512, float32 16, int8 256, int32 8, uint32 768, "
                     "int64 1024, uint64 1280, float64 64)");
  const size_t bpv = niftiTypeBytes(datatype);

  Vec3 spacing{1, 1, 1};
  for (int i = 1; i <= 3; ++i) {
    const float p = h.get<float>(76 + 4 * size_t(i));
    if (!std::isfinite(p) || p == 0)
      throw InputError(path + ": NIfTI pixdim[" + std::to_string(i) + "] (header byte " + std::to_string(76 + 4 * i) +
                       ") is " + std::to_string(p) + ", expected a finite non-zero voxel size");
    spacing[i - 1] = std::fabs(double(p));
  }
  const float vox_offset_f = h.get<float>(108);
  const double slope = h.get<float>(112), inter = h.get<float>(116);
  const int16_t qform_code = h.get<int16_t>(252);
  Vec3 origin{0, 0, 0};
  const int16_t sform_code = h.get<int16_t>(254);
  // Origin from the qform offset, else from the sform's translation column (srow_x/y/z[3]),
  // as in templates such as MNI152 that carry only an sform. Rotations and axis flips of
  // either transform are not applied: volumes here are axis-aligned with positive spacing.
  if (qform_code > 0) origin = Vec3(h.get<float>(268), h.get<float>(272), h.get<float>(276));
  else if (sform_code > 0) origin = Vec3(h.get<float>(292), h.get<float>(308), h.get<float>(324));

  if (!std::isfinite(vox_offset_f) || vox_offset_f < float(kHeaderBytes))
    throw InputError(path + ": NIfTI vox_offset (header byte 108) is " + std::to_string(vox_offset_f) +
                     ", expected >= 348");
  // The header's claims are checked against the file (or the most its gzip stream can hold)
  // before anything is allocated.
  const size_t nvox = size_t(checkedVolumeBytes(nx, ny, nz, 1, path));
  checkedVolumeBytes(nx, ny, nz, bpv, path);
  checkedVolumeBytes(nx, ny, nz, sizeof(float), path);
  const size_t data_bytes = nvox * bpv;
  const double capacity = compressed ? double(file_bytes) * kMaxDeflateRatio : double(file_bytes);
  if (double(vox_offset_f) + double(data_bytes) > capacity) {
    std::ostringstream os;
    os << path << ": NIfTI header claims " << detail::dimsText(nx, ny, nz, true) << ' ' << tname << " (" << data_bytes
       << " bytes) from vox_offset " << double(vox_offset_f) << ", but the file "
       << (compressed ? "can hold at most " : "has ") << std::fixed << std::setprecision(0) << capacity << " bytes"
       << (compressed ? " after gzip decompression" : "");
    throw InputError(os.str());
  }
  const int64_t vox_offset = int64_t(vox_offset_f);

  // Skip the extensions between the header and the data (in bounded chunks).
  int64_t consumed = kHeaderBytes;
  if (vox_offset > consumed) {
    std::vector<unsigned char> skip(size_t(std::min<int64_t>(vox_offset - consumed, int64_t(1) << 20)));
    while (consumed < vox_offset) {
      const size_t want = size_t(std::min<int64_t>(vox_offset - consumed, int64_t(skip.size())));
      const size_t got = gzReadAll(gz.get(), path, skip.data(), want);
      consumed += int64_t(got);
      if (got < want) break;
    }
  }

  const bool scaled = std::isfinite(slope) && slope != 0 && !(slope == 1 && inter == 0);
  const bool keep_type = !scaled && (datatype == 2 || datatype == 4 || datatype == 512 || datatype == 16);

  auto checkShort = [&](size_t got) {
    if (consumed < vox_offset || got < data_bytes) {
      throw InputError(detail::sizeMismatchMessage(path, vox_offset + int64_t(data_bytes), detail::dimsText(nx, ny, nz, true),
                                                   tname, vox_offset, consumed + int64_t(got)));
    }
  };
  auto readInto = [&](void* dst) {
    const size_t got = consumed < vox_offset ? 0 : gzReadAll(gz.get(), path, dst, data_bytes);
    checkShort(got);
    if (swap && bpv > 1) detail::swapBytesInPlace(dst, nvox, bpv);
  };

  AnyVolume out;
  if (keep_type) {
    auto load = [&](auto tag) {
      using T = decltype(tag);
      Volume<T> vol(nx, ny, nz, spacing, origin);
      readInto(vol.data());
      return AnyVolume(std::move(vol));
    };
    switch (datatype) {
      case 2: out = load(uint8_t{}); break;
      case 4: out = load(int16_t{}); break;
      case 512: out = load(uint16_t{}); break;
      default: out = load(float{}); break;
    }
  } else {
    std::vector<unsigned char> buf(data_bytes);
    readInto(buf.data());
    Volume<float> vol(nx, ny, nz, spacing, origin);
    convertBuf(datatype, buf.data(), vol.data(), nvox, scaled ? slope : 1.0, scaled ? inter : 0.0);
    out = std::move(vol);
  }
  handleNonFinite(out, opt, path);
  return out;
}

}  // namespace voxlab::io
