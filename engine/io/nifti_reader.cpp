// NIfTI-1 and NIfTI-2 single-file reader (.nii / .nii.gz via zlib's transparent gzread), both byte
// orders; niftilib validates the header and derives the sform/qform orientation.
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
#include "io/orientation.h"
#include "io/raw_reader.h"

#include <nifti2_io.h>

namespace voxlab::io {

namespace {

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
    case 2:
    case 256: return 1;
    case 4:
    case 512: return 2;
    case 8:
    case 16:
    case 768: return 4;
    case 64:
    case 1024:
    case 1280: return 8;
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

/// Byte offsets of the fields this reader checks itself, per header version (nifti1.h, nifti2.h).
struct Layout {
  int version, header_bytes, dim, datatype, pixdim, vox_offset;
  size_t dim_bytes, real_bytes;  // int16 / int64 dims; float / double reals
};
constexpr Layout kNifti1{1, 348, 40, 70, 76, 108, 2, 4};
constexpr Layout kNifti2{2, 540, 16, 12, 104, 168, 8, 8};

/// A header checked against the file, with the orientation niftilib derives from it.
struct NiftiHeader {
  Index3 dims{0, 0, 0};
  int16_t datatype = 0;
  size_t bpv = 0;
  int64_t vox_offset = 0;
  size_t data_bytes = 0;
  double slope = 1, inter = 0;
  bool swap = false, compressed = false;
  Affine lps;  ///< index-to-world in LPS
};

double realAt(const HeaderView& h, const Layout& l, int offset) {
  return l.real_bytes == 4 ? double(h.get<float>(size_t(offset))) : h.get<double>(size_t(offset));
}

/// Version and byte order from sizeof_hdr (the first 348 bytes are read).
const Layout& sniffVersion(const std::string& path, const unsigned char* raw, size_t got, bool& swap) {
  if (got < 348)
    throw InputError(path + ": not a NIfTI-1 file (" + std::to_string(got) +
                     " bytes, shorter than the 348-byte header)");
  int32_t sizeof_hdr = 0;
  std::memcpy(&sizeof_hdr, raw, 4);
  int32_t swapped = sizeof_hdr;
  detail::swapBytesInPlace(&swapped, 1, 4);
  const Layout* l = nullptr;
  if (sizeof_hdr == 348 || swapped == 348) l = &kNifti1;
  else if (sizeof_hdr == 540 || swapped == 540) l = &kNifti2;
  else
    throw InputError(path + ": not a NIfTI-1 file (sizeof_hdr is " + std::to_string(sizeof_hdr) +
                     ", expected 348, or 540 for NIfTI-2)");
  swap = sizeof_hdr != l->header_bytes;
  return *l;
}

/// The magic of a single-file .nii; pairs and ANALYZE are refused by name.
void checkMagic(const std::string& path, const unsigned char* raw, const Layout& l) {
  const unsigned char* magic = l.version == 1 ? raw + 344 : raw + 4;
  const char* single = l.version == 1 ? "n+1" : "n+2";
  const char* pair = l.version == 1 ? "ni1" : "ni2";
  if (std::memcmp(magic, pair, 4) == 0)
    throw InputError(path + ": is the header of a NIfTI .hdr/.img pair; only single-file .nii (magic " + single +
                     ") is supported");
  if (std::memcmp(magic, single, 4) != 0)
    throw InputError(path + ": not a NIfTI-" + std::to_string(l.version) + " file (magic is not '" + single +
                     "'; ANALYZE 7.5 is not supported)");
}

struct NimFree {
  void operator()(nifti_image* n) const { nifti_image_free(n); }
};

/// niftilib's reading of the header (it validates it and computes the qform from the
/// quaternion); the transform follows the NIfTI rule: sform when sform_code > 0, else qform
/// when qform_code > 0, else the voxel sizes alone (no anatomical frame).
Affine niftiAffine(const std::string& path, const unsigned char* raw, const Layout& l, const Vec3& spacing) {
  nifti_set_debug_level(0);  // its messages would go to stderr; the error below names the file
  std::unique_ptr<nifti_image, NimFree> nim;
  if (l.version == 1) {
    nifti_1_header h1;
    std::memcpy(&h1, raw, sizeof h1);
    nim.reset(nifti_convert_n1hdr2nim(h1, path.c_str()));
  } else {
    nifti_2_header h2;
    std::memcpy(&h2, raw, sizeof h2);
    nim.reset(nifti_convert_n2hdr2nim(h2, path.c_str()));
  }
  if (!nim) throw InputError(path + ": niftilib refused the NIfTI-" + std::to_string(l.version) + " header");
  const nifti_dmat44* m = nim->sform_code > 0 ? &nim->sto_xyz : nim->qform_code > 0 ? &nim->qto_xyz : nullptr;
  Affine a;
  if (!m) {
    for (int r = 0; r < 3; ++r) a.m[size_t(r)][size_t(r)] = spacing[r];
    return a;
  }
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 4; ++c) a.m[size_t(r)][size_t(c)] = m->m[r][c];
  return toLps(a, WorldSpace::RAS);
}

NiftiHeader parseHeader(const std::string& path, GzPtr& gz) {
  NiftiHeader n;
  const int64_t file_bytes = detail::fileSizeOrThrow(path);
  n.compressed = isGzip(path);
  gz.reset(gzopen(path.c_str(), "rb"));
  if (!gz) throw InputError(path + ": cannot open");
  gzbuffer(gz.get(), 1 << 18);

  unsigned char raw[540] = {};
  const Layout& l = sniffVersion(path, raw, gzReadAll(gz.get(), path, raw, 348), n.swap);
  if (l.version == 2 && gzReadAll(gz.get(), path, raw + 348, 540 - 348) < 540 - 348)
    throw InputError(path + ": not a NIfTI-2 file (shorter than the 540-byte header)");
  checkMagic(path, raw, l);
  const HeaderView h{raw, n.swap};

  int64_t dim[8];
  for (int i = 0; i < 8; ++i)
    dim[i] = l.dim_bytes == 2 ? h.get<int16_t>(size_t(l.dim) + 2 * size_t(i))
                              : h.get<int64_t>(size_t(l.dim) + 8 * size_t(i));
  if (dim[0] < 3 || dim[0] > 7)
    throw InputError(path + ": NIfTI dim[0] is " + std::to_string(dim[0]) + ", expected 3 (a 3D volume)");
  for (int i = 4; i <= dim[0]; ++i)
    if (dim[i] != 1)
      throw InputError(path + ": NIfTI dim[" + std::to_string(i) + "] is " + std::to_string(dim[i]) +
                       ", expected 1 (only 3D volumes are supported)");
  for (int i = 1; i <= 3; ++i)
    if (dim[i] <= 0)
      throw InputError(path + ": NIfTI dim[" + std::to_string(i) + "] is " + std::to_string(dim[i]) + ", expected > 0");
  n.dims = {dim[1], dim[2], dim[3]};

  n.datatype = h.get<int16_t>(size_t(l.datatype));
  const char* tname = niftiTypeName(n.datatype);
  if (!tname)
    throw InputError(path + ": unsupported NIfTI datatype " + std::to_string(n.datatype) +
                     " (supported: uint8 2, int16 4, uint16 512, float32 16, int8 256, int32 8, uint32 768, "
                     "int64 1024, uint64 1280, float64 64)");
  n.bpv = niftiTypeBytes(n.datatype);

  Vec3 spacing{1, 1, 1};
  for (int i = 1; i <= 3; ++i) {
    const int at = l.pixdim + int(l.real_bytes) * i;
    const double p = realAt(h, l, at);
    if (!std::isfinite(p) || p == 0)
      throw InputError(path + ": NIfTI pixdim[" + std::to_string(i) + "] (header byte " + std::to_string(at) + ") is " +
                       std::to_string(p) + ", expected a finite non-zero voxel size");
    spacing[i - 1] = std::fabs(p);
  }
  const double vox_offset =
      l.version == 1 ? double(h.get<float>(size_t(l.vox_offset))) : double(h.get<int64_t>(size_t(l.vox_offset)));
  n.slope = realAt(h, l, l.vox_offset + (l.version == 1 ? 4 : 8));
  n.inter = realAt(h, l, l.vox_offset + (l.version == 1 ? 8 : 16));

  if (!std::isfinite(vox_offset) || vox_offset < double(l.header_bytes))
    throw InputError(path + ": NIfTI vox_offset (header byte " + std::to_string(l.vox_offset) + ") is " +
                     std::to_string(vox_offset) + ", expected >= " + std::to_string(l.header_bytes));
  // The header's claims are checked against the file (or the most its gzip stream can hold)
  // before anything is allocated.
  const size_t nvox = size_t(checkedVolumeBytes(dim[1], dim[2], dim[3], 1, path));
  checkedVolumeBytes(dim[1], dim[2], dim[3], n.bpv, path);
  checkedVolumeBytes(dim[1], dim[2], dim[3], sizeof(float), path);
  n.data_bytes = nvox * n.bpv;
  const double capacity = n.compressed ? double(file_bytes) * kMaxDeflateRatio : double(file_bytes);
  if (vox_offset + double(n.data_bytes) > capacity) {
    std::ostringstream os;
    os << path << ": NIfTI header claims " << detail::dimsText(dim[1], dim[2], dim[3], true) << ' ' << tname << " ("
       << n.data_bytes << " bytes) from vox_offset " << vox_offset << ", but the file "
       << (n.compressed ? "can hold at most " : "has ") << std::fixed << std::setprecision(0) << capacity << " bytes"
       << (n.compressed ? " after gzip decompression" : "");
    throw InputError(os.str());
  }
  n.vox_offset = int64_t(vox_offset);
  // niftilib sees the header only once its sizes are known to fit the file.
  n.lps = niftiAffine(path, raw, l, spacing);
  return n;
}

/// Whether scl_slope / scl_inter change the values (then the volume becomes float).
bool scaledData(const NiftiHeader& n) {
  return std::isfinite(n.slope) && n.slope != 0 && !(n.slope == 1 && n.inter == 0);
}

/// The types kept as stored; everything else (and scaled data) is converted to float.
VoxelType loadedType(const NiftiHeader& n) {
  if (scaledData(n)) return VoxelType::f32;
  switch (n.datatype) {
    case 2: return VoxelType::u8;
    case 4: return VoxelType::i16;
    case 512: return VoxelType::u16;
    default: return VoxelType::f32;
  }
}

}  // namespace

VolumeHeader probeNifti(const std::string& path) {
  GzPtr gz(nullptr);
  const NiftiHeader n = parseHeader(path, gz);
  return {n.dims, niftiTypeName(n.datatype), loadedType(n), canonicalOrientation(n.lps, n.dims, path)};
}

AnyVolume readNifti(const std::string& path, const ReadOptions& opt) {
  GzPtr gz(nullptr);
  const NiftiHeader n = parseHeader(path, gz);
  const Orientation o = canonicalOrientation(n.lps, n.dims, path);
  const int64_t nx = n.dims[0], ny = n.dims[1], nz = n.dims[2];
  const char* tname = niftiTypeName(n.datatype);
  const int64_t vox_offset = n.vox_offset;
  const size_t data_bytes = n.data_bytes, nvox = data_bytes / n.bpv, bpv = n.bpv;
  const int16_t datatype = n.datatype;
  const double slope = n.slope, inter = n.inter;
  const bool swap = n.swap;

  // Skip the rest of the header and the extensions before the data (in bounded chunks).
  int64_t consumed = int64_t(gztell(gz.get()));
  if (vox_offset > consumed) {
    std::vector<unsigned char> skip(size_t(std::min<int64_t>(vox_offset - consumed, int64_t(1) << 20)));
    while (consumed < vox_offset) {
      const size_t want = size_t(std::min<int64_t>(vox_offset - consumed, int64_t(skip.size())));
      const size_t got = gzReadAll(gz.get(), path, skip.data(), want);
      consumed += int64_t(got);
      if (got < want) break;
    }
  }

  const bool scaled = scaledData(n);
  const bool keep_type = loadedType(n) != VoxelType::f32 || (datatype == 16 && !scaled);

  auto checkShort = [&](size_t got) {
    if (consumed < vox_offset || got < data_bytes) {
      throw InputError(detail::sizeMismatchMessage(path, vox_offset + int64_t(data_bytes),
                                                   detail::dimsText(nx, ny, nz, true), tname, vox_offset,
                                                   consumed + int64_t(got)));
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
      Volume<T> vol(nx, ny, nz);
      readInto(vol.data());
      return AnyVolume(std::move(vol));
    };
    switch (loadedType(n)) {
      case VoxelType::u8: out = load(uint8_t{}); break;
      case VoxelType::i16: out = load(int16_t{}); break;
      case VoxelType::u16: out = load(uint16_t{}); break;
      default: out = load(float{}); break;
    }
  } else {
    std::vector<unsigned char> buf(data_bytes);
    readInto(buf.data());
    Volume<float> vol(nx, ny, nz);
    convertBuf(datatype, buf.data(), vol.data(), nvox, scaled ? slope : 1.0, scaled ? inter : 0.0);
    out = std::move(vol);
  }
  handleNonFinite(out, opt, path);  // before reordering: the message names the voxel as the file stores it
  return reorient(std::move(out), o);
}

}  // namespace voxlab::io
