// The fast levoy_f2b renderer (prepared volume, float interpolation, empty-space skipping). See
// fast.h. Ray set-up and clipping are raycast_impl.h's, so sample positions equal render()'s.
#include "volren/fast.h"

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>

#include <algorithm>
#include <chrono>
#include <cstring>
#include <string>
#include <unordered_map>
#include <cmath>
#include <limits>
#include <vector>

#if defined(__SSE2__)
#include <emmintrin.h>
#endif

#include "core/cancel.h"
#include "core/cpu.h"
#include "core/progress.h"
#include "core/error.h"
#include "volren/fast_internal.h"
#include "volren/raycast_impl.h"

namespace voxlab::volren {

Vec3 FastVolume::worldMax() const {
  return origin_ + cmul(Vec3(double(dims_[0] - 1), double(dims_[1] - 1), double(dims_[2] - 1)), spacing_);
}

namespace {

/// An RGBA by its bits (as classifyVoxels gives it: -0 and +0, and NaN patterns, are distinct).
struct ColourKey {
  uint64_t lo = 0, hi = 0;
  explicit ColourKey(const RGBA& c) {
    static_assert(sizeof(RGBA) == 16, "RGBA is four floats");
    std::memcpy(&lo, &c, 8);
    std::memcpy(&hi, reinterpret_cast<const char*>(&c) + 8, 8);
  }
  bool operator==(const ColourKey& o) const { return lo == o.lo && hi == o.hi; }
};
struct ColourKeyHash {
  size_t operator()(const ColourKey& k) const { return std::hash<uint64_t>()(k.lo * 0x9e3779b97f4a7c15ull ^ k.hi); }
};

/// Distinct colours in order of first appearance, with their indices.
struct Palette {
  std::vector<RGBA> colours;
  std::unordered_map<ColourKey, uint16_t, ColourKeyHash> index;
  uint16_t add(const RGBA& c) {
    const ColourKey key(c);
    auto it = index.find(key);
    if (it != index.end()) return it->second;
    if (index.size() >= 65536)
      throw InputError(
          "vr.fast: more than 65536 distinct classified colours (e.g. gradient opacity scaling or ramps on float "
          "data); use vr.levoy");
    colours.push_back(c);
    return index.emplace(key, uint16_t(index.size())).first->second;
  }
};

/// classifyVoxels without its volume of RGBA (16 bytes a voxel): each slab's rows are classified
/// into a palette of the slab (runs of equal colours cost one comparison), the slabs' palettes
/// are merged in slab order, so the palette lists the colours in the order of their first voxel,
/// and every voxel's colour index (colour[idx]) is renumbered to it. Returns the palette as
/// 4 floats per colour.
std::vector<float> classifyIntoPalette(const AnyVolume& vol, const TransferFunction& tf, uint16_t* colour) {
  const Index3 n = dimsOf(vol);
  std::vector<Palette> slabs(static_cast<size_t>(n[2]));
  classifyRows(vol, tf, [&](int64_t j, int64_t k, const RGBA* row) {
    Palette& p = slabs[size_t(k)];
    uint16_t* out = colour + (k * n[1] + j) * n[0];
    uint16_t id = 0;
    for (int64_t i = 0; i < n[0]; ++i) {
      if (i == 0 || std::memcmp(&row[i], &row[i - 1], sizeof(RGBA)) != 0) id = p.add(row[i]);
      out[i] = id;
    }
  });
  Palette all;
  std::vector<std::vector<uint16_t>> renumber(slabs.size());
  for (size_t k = 0; k < slabs.size(); ++k) {
    for (const RGBA& c : slabs[k].colours) renumber[k].push_back(all.add(c));
    Palette().index.swap(slabs[k].index);
  }
  const size_t plane = size_t(n[0] * n[1]);
  tbb::parallel_for(size_t(0), slabs.size(), [&](size_t k) {
    for (size_t q = k * plane; q < (k + 1) * plane; ++q) colour[q] = renumber[k][colour[q]];
  });
  std::vector<float> palette;
  palette.reserve(all.colours.size() * 4);
  for (const RGBA& c : all.colours) palette.insert(palette.end(), {c.r, c.g, c.b, c.a});
  return palette;
}

/// Per block (x fastest): 1 iff every voxel touching its cells [b*B, min((b+1)*B, n-1)) has a
/// transparent colour.
std::vector<uint8_t> emptyBlocks(const Index3& dims, int B, const Index3& nb, const uint16_t* colour,
                                 const std::vector<uint8_t>& visible) {
  std::vector<uint8_t> empty(size_t(nb[0] * nb[1] * nb[2]), 0);
  const size_t sy = size_t(dims[0]), plane = size_t(dims[0] * dims[1]);
  tbb::parallel_for(tbb::blocked_range<int64_t>(0, nb[2]), [&](const tbb::blocked_range<int64_t>& br) {
    for (int64_t bz = br.begin(); bz != br.end(); ++bz)
      for (int64_t by = 0; by < nb[1]; ++by)
        for (int64_t bx = 0; bx < nb[0]; ++bx) {
          const int64_t b[3] = {bx, by, bz};
          int64_t lo[3], hi[3];
          for (int a = 0; a < 3; ++a) {
            lo[a] = b[a] * B;
            hi[a] = std::min<int64_t>((b[a] + 1) * B, dims[size_t(a)] - 1);
          }
          bool is_empty = true;
          for (int64_t k = lo[2]; k <= hi[2] && is_empty; ++k)
            for (int64_t j = lo[1]; j <= hi[1] && is_empty; ++j) {
              const uint16_t* row = colour + size_t(k) * plane + size_t(j) * sy;
              for (int64_t i = lo[0]; i <= hi[0]; ++i)
                if (visible[row[i]]) {
                  is_empty = false;
                  break;
                }
            }
          empty[size_t((bz * nb[1] + by) * nb[0] + bx)] = is_empty ? 1 : 0;
        }
  });
  return empty;
}

/// Occupancy bit per cell (linear index of its base voxel): 1 iff a corner has a visible colour.
/// Written word by word as the rows go; a word shared by two slabs' tasks is or-ed atomically.
std::vector<uint64_t> occupancyBits(const Index3& dims, const uint16_t* colour, const std::vector<uint8_t>& visible) {
  const size_t sy = size_t(dims[0]), plane = size_t(dims[0] * dims[1]);
  std::vector<uint64_t> occ((plane * size_t(dims[2]) + 63) / 64, 0);
  constexpr size_t kNone = std::numeric_limits<size_t>::max();
  tbb::parallel_for(tbb::blocked_range<int64_t>(0, dims[2] - 1), [&](const tbb::blocked_range<int64_t>& zr) {
    auto vis = [&](size_t q) { return visible[colour[q]] != 0; };
    for (int64_t k = zr.begin(); k != zr.end(); ++k) {
      size_t word = kNone;
      uint64_t bits = 0;
      auto flush = [&] {
        if (bits) __atomic_fetch_or(&occ[word], bits, __ATOMIC_RELAXED);
        bits = 0;
      };
      for (int64_t j = 0; j + 1 < dims[1]; ++j)
        for (int64_t i = 0; i + 1 < dims[0]; ++i) {
          const size_t b = size_t(k) * plane + size_t(j) * sy + size_t(i);
          if (!(vis(b) || vis(b + 1) || vis(b + sy) || vis(b + sy + 1) || vis(b + plane) || vis(b + plane + 1) ||
                vis(b + plane + sy) || vis(b + plane + sy + 1)))
            continue;
          if ((b >> 6) != word) {
            if (word != kNone) flush();
            word = b >> 6;
          }
          bits |= uint64_t(1) << (b & 63);
        }
      if (word != kNone) flush();
    }
  });
  return occ;
}

/// Chebyshev distance (in blocks) to the nearest non-empty block: 0 for a non-empty block, d
/// when every block within d - 1 of it is empty; outside the grid counts as empty. Two chamfer
/// sweeps over the 26-neighbourhood (exact for the Chebyshev metric), capped at 255.
std::vector<uint8_t> blockDistances(const Index3& nb, const std::vector<uint8_t>& empty) {
  const int64_t NX = nb[0], NY = nb[1], NZ = nb[2];
  std::vector<uint8_t> dist(empty.size(), 0);
  for (size_t k = 0; k < empty.size(); ++k) dist[k] = empty[k] ? 255 : 0;
  auto at = [&](int64_t x, int64_t y, int64_t z) -> int {
    if (x < 0 || y < 0 || z < 0 || x >= NX || y >= NY || z >= NZ) return 255;
    return dist[size_t((z * NY + y) * NX + x)];
  };
  for (int pass = 0; pass < 2; ++pass) {
    const int64_t sg = pass == 0 ? 1 : -1;  // pass 0: z, y, x ascending; pass 1: descending
    for (int64_t zz = 0; zz < NZ; ++zz)
      for (int64_t yy = 0; yy < NY; ++yy)
        for (int64_t xx = 0; xx < NX; ++xx) {
          const int64_t x = pass == 0 ? xx : NX - 1 - xx, y = pass == 0 ? yy : NY - 1 - yy,
                        z = pass == 0 ? zz : NZ - 1 - zz;
          uint8_t& d = dist[size_t((z * NY + y) * NX + x)];
          if (d == 0) continue;
          int best = d;
          // the 13 neighbours visited before (x, y, z) in this sweep: offsets o < 0 in (z, y, x)
          // lexicographic order, times the sweep's sign
          for (int64_t oz = -1; oz <= 0; ++oz)
            for (int64_t oy = -1; oy <= 1; ++oy)
              for (int64_t ox = -1; ox <= 1; ++ox) {
                if (oz == 0 && (oy > 0 || (oy == 0 && ox >= 0))) continue;
                best = std::min(best, at(x + sg * ox, y + sg * oy, z + sg * oz) + 1);
              }
          d = uint8_t(std::min(best, 255));
        }
  }
  // 4 bytes past the last block: once read by 32-bit gathers, now by one byte per lane; kept so
  // that the prepared data's byte count (structure_bytes) stays as published
  dist.resize(dist.size() + 4, 0);
  return dist;
}

/// The record of voxel idx: its palette colour and its normal (raycast.h's, in 1/32767 units).
inline FastVolume::Voxel makeRecord(const Ctx& c, const uint16_t* colour, size_t idx) {
  // every voxel's normal: a transparent corner still enters a sample's interpolation
  const Vec3 N = voxelNormal(c, idx);
  return {
      colour[idx],
      {int16_t(std::lround(N.x * 32767.0)), int16_t(std::lround(N.y * 32767.0)), int16_t(std::lround(N.z * 32767.0))}};
}

}  // namespace

FastVolume::Voxel const* FastVolume::record(int64_t i, int64_t j, int64_t k) const {
  const int64_t v[3] = {i, j, k};
  int64_t b[3], l[3];
  for (int a = 0; a < 3; ++a) {
    if (v[a] < 0 || v[a] >= dims_[size_t(a)]) return nullptr;
    b[a] = std::min(v[a], dims_[size_t(a)] - 2) / block_;
    l[a] = v[a] - b[a] * block_;
  }
  const size_t bl = size_t((b[2] * nb_[1] + b[1]) * nb_[0] + b[0]);
  if (layout_ == RecordLayout::bricked && empty_[bl]) return nullptr;
  return vox_.data() + rec_base_[bl] + l[0] + l[1] * rsy_ + l[2] * rsz_;
}

namespace {

/// The voxel records in the smaller layout (or the one asked for), with their block table.
struct Records {
  std::vector<FastVolume::Voxel> vox;
  RecordLayout layout = RecordLayout::dense;
  std::vector<int64_t> base;  // per block: record offset of its first voxel
  int64_t rsy = 0, rsz = 0;
  uint64_t filled = 0;  // records made (a normal each): the others lie past the volume
};

Records makeRecords(const Ctx& c, const uint16_t* colour, int B, const Index3& nb, const std::vector<uint8_t>& empty,
                    RecordLayout layout) {
  const Index3 dims{c.n[0], c.n[1], c.n[2]};
  const int64_t P = B + 1, P3 = P * P * P;
  const uint64_t nonempty = uint64_t(std::count(empty.begin(), empty.end(), uint8_t(0)));
  auto blockOf = [&](int64_t q) { return Index3{q % nb[0], (q / nb[0]) % nb[1], q / (nb[0] * nb[1])}; };
  const uint64_t voxels = uint64_t(dims[0] * dims[1] * dims[2]);
  const bool bricked =
      layout == RecordLayout::bricked || (layout == RecordLayout::automatic && nonempty * uint64_t(P3) < voxels);
  Records r;
  r.layout = bricked ? RecordLayout::bricked : RecordLayout::dense;
  r.rsy = bricked ? P : dims[0];
  r.rsz = bricked ? P * P : dims[0] * dims[1];
  r.base.assign(empty.size(), 0);
  std::vector<int64_t> filled;  // bricked: the non-empty blocks
  for (int64_t bz = 0, q = 0; bz < nb[2]; ++bz)
    for (int64_t by = 0; by < nb[1]; ++by)
      for (int64_t bx = 0; bx < nb[0]; ++bx, ++q) {
        if (!bricked) {
          r.base[size_t(q)] = bx * B + (by * B) * r.rsy + (bz * B) * r.rsz;
        } else if (!empty[size_t(q)]) {
          r.base[size_t(q)] = int64_t(filled.size()) * P3;
          filled.push_back(q);
        }
      }
  const size_t plane = c.stride[2];
  if (!bricked) {
    r.vox.resize(size_t(voxels));
    r.filled = voxels;
    tbb::parallel_for(tbb::blocked_range<int64_t>(0, dims[2]), [&](const tbb::blocked_range<int64_t>& zr) {
      for (size_t idx = size_t(zr.begin()) * plane; idx < size_t(zr.end()) * plane; ++idx)
        r.vox[idx] = makeRecord(c, colour, idx);
    });
    return r;
  }
  r.vox.assign(filled.size() * size_t(P3), FastVolume::Voxel{0, {0, 0, 0}});  // slots past the volume: never read
  for (int64_t q : filled) {
    const Index3 b = blockOf(q);
    uint64_t m = 1;
    for (int a = 0; a < 3; ++a) m *= uint64_t(std::min<int64_t>(P, dims[size_t(a)] - b[a] * B));
    r.filled += m;
  }
  tbb::parallel_for(size_t(0), filled.size(), [&](size_t f) {
    const int64_t q = filled[f];
    const Index3 b = blockOf(q);
    FastVolume::Voxel* brick = r.vox.data() + r.base[size_t(q)];
    for (int64_t lk = 0; lk < P && b[2] * B + lk < dims[2]; ++lk)
      for (int64_t lj = 0; lj < P && b[1] * B + lj < dims[1]; ++lj)
        for (int64_t li = 0; li < P && b[0] * B + li < dims[0]; ++li) {
          const size_t idx = size_t(b[2] * B + lk) * plane + size_t((b[1] * B + lj) * dims[0] + b[0] * B + li);
          brick[li + lj * P + lk * P * P] = makeRecord(c, colour, idx);
        }
  });
  return r;
}

}  // namespace

FastVolume FastVolume::build(const AnyVolume& vol, const TransferFunction& tf, int block, RecordLayout layout) {
  if (block < 1) throw InputError("volren: fast renderer block must be >= 1");
  const Index3 dims = dimsOf(vol);
  if (dims[0] < 2 || dims[1] < 2 || dims[2] < 2) throw InputError("volren: every volume dimension must be >= 2");
  FastVolume f;
  f.dims_ = dims;
  f.block_ = block;
  // The samples as float for the normals: a float volume is read in place, others converted.
  Volume<float> converted;
  const Volume<float>* fv = std::get_if<Volume<float>>(&vol);
  if (!fv) {
    converted = toFloat(vol);
    fv = &converted;
  }
  f.spacing_ = fv->spacing();
  f.origin_ = fv->worldMin();
  Ctx c;
  c.val = fv->data();
  for (int a = 0; a < 3; ++a) {
    c.n[a] = dims[size_t(a)];
    c.inv2h[a][0] = 1.0 / (2.0 * f.spacing_[a]);
    c.inv2h[a][1] = 1.0 / f.spacing_[a];
  }
  c.stride[0] = 1;
  c.stride[1] = size_t(dims[0]);
  c.stride[2] = size_t(dims[0] * dims[1]);
  // 2 bytes of palette index per voxel until the records are made (freed on return)
  std::vector<uint16_t> colour(size_t(f.numVoxels()));
  f.palette_ = classifyIntoPalette(vol, tf, colour.data());
  std::vector<uint8_t> visible(f.paletteSize());  // per palette colour: alpha > 0
  for (size_t q = 0; q < visible.size(); ++q) visible[q] = f.palette_[4 * q + 3] > 0;
  for (int a = 0; a < 3; ++a) f.nb_[size_t(a)] = (dims[size_t(a)] - 1 + block - 1) / block;
  f.empty_ = emptyBlocks(dims, block, f.nb_, colour.data(), visible);
  for (uint8_t e : f.empty_) f.empty_count_ += e;
  {  // box of the non-empty blocks (voxel coordinates)
    int64_t lo[3] = {f.nb_[0], f.nb_[1], f.nb_[2]}, hi[3] = {-1, -1, -1};
    for (int64_t bz = 0; bz < f.nb_[2]; ++bz)
      for (int64_t by = 0; by < f.nb_[1]; ++by)
        for (int64_t bx = 0; bx < f.nb_[0]; ++bx)
          if (!f.empty_[size_t((bz * f.nb_[1] + by) * f.nb_[0] + bx)]) {
            const int64_t b[3] = {bx, by, bz};
            for (int a = 0; a < 3; ++a) {
              lo[a] = std::min(lo[a], b[a]);
              hi[a] = std::max(hi[a], b[a]);
            }
          }
    if (hi[0] >= 0)
      for (int a = 0; a < 3; ++a) {
        f.occ_lo_[a] = double(lo[a] * block);
        f.occ_hi_[a] = double(std::min<int64_t>((hi[a] + 1) * block, dims[size_t(a)] - 1));
      }
  }
  f.occ_ = occupancyBits(dims, colour.data(), visible);
  f.dist_ = blockDistances(f.nb_, f.empty_);
  Records rec = makeRecords(c, colour.data(), block, f.nb_, f.empty_, layout);
  f.vox_ = std::move(rec.vox);
  f.layout_ = rec.layout;
  f.rec_base_ = std::move(rec.base);
  f.rsy_ = rec.rsy;
  f.rsz_ = rec.rsz;
  f.normals_ = rec.filled;
  if (f.vox_.size() < (size_t(1) << 31)) f.rec_base32_.assign(f.rec_base_.begin(), f.rec_base_.end());
  return f;
}

FastStats& FastStats::operator+=(const FastStats& o) {
  rays += o.rays;
  rays_hit += o.rays_hit;
  samples += o.samples;
  samples_skipped += o.samples_skipped;
  block_skips += o.block_skips;
  shaded_samples += o.shaded_samples;
  terminated_rays += o.terminated_rays;
  return *this;
}

RenderOptions fastAsRenderOptions(const FastOptions& o) {
  RenderOptions r;
  r.model = Model::levoy_f2b;
  r.sampling = Sampling::trilinear;
  r.step = o.step;
  r.epsilon = o.epsilon;
  r.opacity_correction = o.opacity_correction;
  r.opacity_reference = o.opacity_reference;
  r.depth_cue = o.depth_cue;
  r.light = o.light;
  r.background = o.background;
  r.tile = o.tile;
  return r;
}

namespace fast_internal {

/// x^n for the specular term: repeated squaring for integer exponents 0..64, else pow.
inline double specPow(double x, double n, int n_int) {
  if (n_int < 0) return std::pow(x, n);
  double r = 1, b = x;
  for (int e = n_int; e > 0; e >>= 1) {
    if (e & 1) r *= b;
    b *= b;
  }
  return r;
}

/// One render of renderFast: its constants (the prepared volume's arrays, the camera, the
/// shading coefficients) and its phases, one member function each: ray set-up, the march along
/// one ray, the shading of one sample, the ray's finish, and a tile. Not copyable: cb points
/// into cell_block.
struct Frame {
  Frame(const FastVolume& fv, const Camera& cam, const FastOptions& opt);
  Frame(const Frame&) = delete;
  Frame& operator=(const Frame&) = delete;

  /// Per-ray set-up (render()'s rays and clipping, then the box of the non-empty blocks); false
  /// when the ray misses the volume (the pixel is the background).
  bool setupRay(int px, int py, float* out, FastStats& st, FastRay& r) const;
  /// Sample n of ray r in the occupied cell whose base corner is record rec, with fractions rr:
  /// interpolation, shading, compositing. Returns true when the ray terminates.
  bool shadeSample(FastRay& r, int64_t n, int64_t rec, const float* rr, FastStats& st) const;
  /// The ray's pixel and its counters.
  void finishRay(FastRay& r, FastStats& st) const;
  /// One ray at a time (the reference path; also used without AVX2 or with packets = false).
  void marchRay(FastRay& r, FastStats& st) const;
  /// The pixels [x0, x1) x [y0, y1): one ray at a time, or packets of 4x2 (pc non-null).
  void renderTile(int x0, int y0, int x1, int y1, const PacketConst* pc, Image& img, FastStats& st) const;
#if VOXLAB_FAST_PACKETS
  /// Whether packets apply (AVX2 CPU, 32-bit indices) and, then, their constants in pc.
  bool packetConst(const FastOptions& opt, PacketConst& pc) const;
#endif

  const FastVolume& fv;
  const Camera& cam;
  RenderOptions ropt;
  Index3 dims;
  Ctx c;  // only n[] is used by clipRay
  size_t sy, sz;
  Vec3 sp;
  double Z = 0;  // as Caster: the largest depth of the box corners
  int B;
  std::vector<int32_t> cell_block[3];
  std::vector<int64_t> cell_record[3];  // per axis: (i - block start) times the record stride
  double amb, flat;
  int n_int;
  double corr;
  const FastVolume::Voxel* V;
  const float* pal;
  RGBA bg;
  bool cue;
  double eps;
  const int32_t* cb[3];
  const int64_t* cr[3];
  const int64_t* rb;  // per block: its first record
  int64_t rsy, rsz;
  const uint8_t* dist;
  const uint64_t* occ;
  int64_t nbx, nbxy;
  double nmax[3];
  int64_t cmax[3];
  bool skip, ocorr;
  int min_jump;
  double olo[3], ohi[3];
  double Ip, kd, ks, Ln;
};

void checkOptions(const FastVolume& fv, const FastOptions& opt) {
  if (!(opt.step > 0) || !std::isfinite(opt.step)) throw InputError("volren: step must be > 0");
  if (opt.opacity_correction && !(opt.opacity_reference > 0)) throw InputError("volren: opacity_reference must be > 0");
  if (opt.tile < 1) throw InputError("volren: tile must be >= 1");
  if (opt.min_jump < 1) throw InputError("volren: min_jump must be >= 1");
  if (opt.packet_lanes != 0 && opt.packet_lanes != 8 && opt.packet_lanes != 16)
    throw InputError("volren: packet_lanes must be 0, 8 or 16");
  if (fv.numVoxels() == 0) throw InputError("volren: fast renderer needs a built volume");
}

/// The largest depth of the volume box's corners (as Caster), 1 when none lies in front.
double boxDepth(const FastVolume& fv, const Camera& cam) {
  double Z = 0;
  const Vec3 bmin = fv.worldMin(), bmax = fv.worldMax();
  for (int corner = 0; corner < 8; ++corner) {
    const Vec3 p((corner & 1) ? bmax.x : bmin.x, (corner & 2) ? bmax.y : bmin.y, (corner & 4) ? bmax.z : bmin.z);
    const double z =
        cam.projection() == Projection::Orthographic ? dot(p - cam.eye(), cam.forward()) : length(p - cam.eye());
    Z = std::max(Z, z);
  }
  return Z > 0 ? Z : 1;
}

Frame::Frame(const FastVolume& fv_, const Camera& cam_, const FastOptions& opt) : fv(fv_), cam(cam_) {
  ropt = fastAsRenderOptions(opt);
  dims = fv.dims();
  for (int a = 0; a < 3; ++a) c.n[a] = dims[size_t(a)];
  sy = size_t(dims[0]);
  sz = size_t(dims[0] * dims[1]);
  sp = fv.spacing();
  Z = boxDepth(fv, cam);
  B = fv.block();
  rsy = fv.recordStrideY();
  rsz = fv.recordStrideZ();
  rb = fv.blockRecords();
  for (int a = 0; a < 3; ++a) {
    const int64_t stride = a == 0 ? 1 : a == 1 ? rsy : rsz;
    cell_block[a].resize(size_t(dims[size_t(a)]));
    cell_record[a].resize(size_t(dims[size_t(a)]));
    for (int64_t i = 0; i < dims[size_t(a)]; ++i) {
      cell_block[a][size_t(i)] = int32_t(i / B);
      cell_record[a][size_t(i)] = (i - (i / B) * B) * stride;
    }
    cb[a] = cell_block[a].data();
    cr[a] = cell_record[a].data();
  }
  const Lighting& L = opt.light;
  amb = L.Ia * L.ka;
  flat = std::clamp(L.Ia * L.ka + L.Ip * L.kd, 0.0, 1.0);
  n_int = (L.n >= 0 && L.n <= 64 && L.n == std::floor(L.n)) ? int(L.n) : -1;
  corr = opt.opacity_correction ? 1.0 / opt.opacity_reference : 0.0;
  V = fv.records();
  pal = fv.palette();
  bg = opt.background;
  cue = opt.depth_cue;
  eps = opt.epsilon;
  dist = fv.distances();
  occ = fv.occupancy();
  nbx = fv.blocks()[0];
  nbxy = fv.blocks()[0] * fv.blocks()[1];
  for (int a = 0; a < 3; ++a) {
    nmax[a] = double(dims[size_t(a)] - 1);
    cmax[a] = dims[size_t(a)] - 2;
  }
  skip = opt.skip_empty;
  ocorr = opt.opacity_correction;
  min_jump = opt.min_jump;
  const Vec3 lo = fv.occupiedLo(), hi = fv.occupiedHi();
  olo[0] = lo.x;
  olo[1] = lo.y;
  olo[2] = lo.z;
  ohi[0] = hi.x;
  ohi[1] = hi.y;
  ohi[2] = hi.z;
  Ip = L.Ip;
  kd = L.kd;
  ks = L.ks;
  Ln = L.n;
}

bool Frame::setupRay(int px, int py, float* out, FastStats& st, FastRay& r) const {
  ++st.rays;
  const Ray ray = cam.ray(px, py);
  const Vec3 P0 = fv.worldToIndex(ray.origin), D = cdiv(ray.dir, sp);
  const Seg s = clipRay(c, ropt, ray, P0, D);
  out[0] = bg.r;
  out[1] = bg.g;
  out[2] = bg.b;
  out[3] = bg.a;
  if (!s.hit) return false;
  ++st.rays_hit;
  r.out = out;
  r.expo = ocorr ? s.d_vox * corr : 1.0;
  const Vec3 Ld = -ray.dir;
  r.lx = float(Ld.x);
  r.ly = float(Ld.y);
  r.lz = float(Ld.z);
  const double p0[3] = {P0.x, P0.y, P0.z}, dd[3] = {D.x, D.y, D.z};
  for (int a = 0; a < 3; ++a) {
    r.p0[a] = p0[a];
    r.dd[a] = dd[a];
    r.invd[a] = dd[a] != 0 ? 1.0 / dd[a] : 0.0;
  }
  r.t0 = s.t0;
  r.dt = s.dt;
  r.inv_dt = 1.0 / s.dt;
  r.K = s.K;
  r.C0 = r.C1 = r.C2 = 0;
  r.o = 1;
  r.n_eval = r.n_skip = r.n_jumps = r.n_shaded = 0;
  r.n_begin = 0;
  r.n_end = r.K;
  if (skip) {  // only the samples inside the box of the non-empty blocks (with margins)
    const int64_t K = r.K;
    double ta = -kInf, tb = kInf;
    bool miss = !(olo[0] <= ohi[0]);
    for (int a = 0; a < 3 && !miss; ++a) {
      if (dd[a] == 0) {
        miss = p0[a] < olo[a] || p0[a] > ohi[a];
        continue;
      }
      double t1 = (olo[a] - p0[a]) * r.invd[a], t2 = (ohi[a] - p0[a]) * r.invd[a];
      if (t1 > t2) std::swap(t1, t2);
      ta = std::max(ta, t1);
      tb = std::min(tb, t2);
    }
    if (miss || !(ta <= tb)) {
      r.n_end = 0;
    } else {
      const double mb = (ta - r.t0) * r.inv_dt - 1e-6, me = (tb - r.t0) * r.inv_dt + 1e-6;
      if (mb > 0) {
        r.n_begin = mb < double(K) ? int64_t(mb) : K;
        if (r.n_begin < K && double(r.n_begin) < mb) ++r.n_begin;  // ceil
      }
      if (me < double(K) - 1) r.n_end = me < 0 ? 0 : int64_t(me) + 1;  // floor + 1
      if (r.n_end < r.n_begin) r.n_end = r.n_begin;
    }
    r.n_skip += uint64_t(r.n_begin);  // the samples after n_end count in finish(), unless the ray terminated
  }
  return true;
}

bool Frame::shadeSample(FastRay& r, int64_t n, int64_t rec, const float* rr, FastStats& st) const {
  const FastVolume::Voxel* q0 = V + rec;
  const FastVolume::Voxel* q2 = q0 + rsy;
  const FastVolume::Voxel* q4 = q0 + rsz;
  const FastVolume::Voxel* q6 = q4 + rsy;
  // corner k: r, g, b, a (palette) and the normal in its stored 16-bit units: only its
  // direction matters (ct below divides by its length), so it is not rescaled.
  const float rx = rr[0], ry = rr[1], rz = rr[2];
  alignas(16) float res[8];
#if defined(__SSE2__)
  {  // 4-wide lerps straight from the records (no stack round trip: avoids failed store forwarding)
    const __m128 vrx = _mm_set1_ps(rx), vry = _mm_set1_ps(ry), vrz = _mm_set1_ps(rz);
    auto lerp = [](__m128 lo, __m128 hi, __m128 t) { return _mm_add_ps(_mm_mul_ps(_mm_sub_ps(hi, lo), t), lo); };
    auto colOf = [pal = pal](const FastVolume::Voxel* q) { return _mm_loadu_ps(pal + 4 * size_t(q->colour)); };
    const __m128 nmask = _mm_castsi128_ps(_mm_set_epi32(-1, -1, -1, 0));
    auto nrmOf = [nmask](const FastVolume::Voxel* q) {  // lanes: 0, nx, ny, nz
      const __m128i x = _mm_loadl_epi64(reinterpret_cast<const __m128i*>(q));
      return _mm_and_ps(_mm_cvtepi32_ps(_mm_srai_epi32(_mm_unpacklo_epi16(x, x), 16)), nmask);
    };
    auto tri = [&](auto get) {  // interp()'s order: t0..t5, 7 lerps
      const __m128 t0 = lerp(get(q0), get(q0 + 1), vrx);
      const __m128 t1 = lerp(get(q2), get(q2 + 1), vrx);
      const __m128 t2 = lerp(t0, t1, vry);
      const __m128 t3 = lerp(get(q4), get(q4 + 1), vrx);
      const __m128 t4 = lerp(get(q6), get(q6 + 1), vrx);
      const __m128 t5 = lerp(t3, t4, vry);
      return lerp(t2, t5, vrz);
    };
    _mm_store_ps(res, tri(colOf));
    _mm_store_ps(res + 4, tri(nrmOf));
    res[4] = res[5];
    res[5] = res[6];
    res[6] = res[7];
  }
#else
  {
    const FastVolume::Voxel* cq[8] = {q0, q0 + 1, q2, q2 + 1, q4, q4 + 1, q6, q6 + 1};
    float col[8][4], nrm[8][4];
    for (int k = 0; k < 8; ++k) {
      std::memcpy(col[k], pal + 4 * size_t(cq[k]->colour), 4 * sizeof(float));
      nrm[k][0] = float(cq[k]->n[0]);
      nrm[k][1] = float(cq[k]->n[1]);
      nrm[k][2] = float(cq[k]->n[2]);
      nrm[k][3] = 0;
    }
    auto lerp8 = [&](float(*v)[4], float* out) {  // interp()'s order: t0..t5, 7 lerps
      for (int k = 0; k < 4; ++k) {
        const float a0 = (v[1][k] - v[0][k]) * rx + v[0][k];
        const float a1 = (v[3][k] - v[2][k]) * rx + v[2][k];
        const float a2 = (a1 - a0) * ry + a0;
        const float a3 = (v[5][k] - v[4][k]) * rx + v[4][k];
        const float a4 = (v[7][k] - v[6][k]) * rx + v[6][k];
        const float a5 = (a4 - a3) * ry + a3;
        out[k] = (a5 - a2) * rz + a2;
      }
    };
    lerp8(col, res);
    lerp8(nrm, res + 4);
  }
#endif
  double a = std::clamp(double(res[3]), 0.0, 1.0);
  if (ocorr && a > 0 && a < 1) a = 1.0 - std::pow(1.0 - a, r.expo);
  if (a <= 0) return false;
  ++r.n_shaded;
  double sh;
  const float nn = res[4] * res[4] + res[5] * res[5] + res[6] * res[6];
  if (nn > 0) {
    const float ct = std::fabs(res[4] * r.lx + res[5] * r.ly + res[6] * r.lz) / std::sqrt(nn);
    const double ca = std::max(0.0, 2.0 * double(ct) * double(ct) - 1.0);
    sh = std::clamp(amb + Ip * (kd * double(ct) + ks * specPow(ca, Ln, n_int)), 0.0, 1.0);
  } else {
    sh = flat;
  }
  if (cue) sh *= std::max(0.0, 1.0 - (r.t0 + double(n) * r.dt) / Z);
  const double w = r.o * a * sh;
  r.C0 += w * double(res[0]);
  r.C1 += w * double(res[1]);
  r.C2 += w * double(res[2]);
  r.o *= 1 - a;
  if (eps > 0 && r.o < eps) {
    if (n + 1 < r.K) ++st.terminated_rays;
    return true;
  }
  return false;
}

void Frame::finishRay(FastRay& r, FastStats& st) const {
  // A ray stopped by adaptive termination never reaches the samples past the occupied box,
  // so vr.levoy does not take them either: samples + samples_skipped = vr.levoy's samples.
  if (!(eps > 0 && r.o < eps)) r.n_skip += uint64_t(r.K - r.n_end);
  st.samples += r.n_eval;
  st.samples_skipped += r.n_skip;
  st.block_skips += r.n_jumps;
  st.shaded_samples += r.n_shaded;
  r.out[0] = float(r.C0 + r.o * bg.r);
  r.out[1] = float(r.C1 + r.o * bg.g);
  r.out[2] = float(r.C2 + r.o * bg.b);
  r.out[3] = float(1 - r.o + r.o * bg.a);
}

void Frame::marchRay(FastRay& r, FastStats& st) const {
  const double* p0 = r.p0;
  const double* dd = r.dd;
  const double* invd = r.invd;
  const double t0 = r.t0, dt = r.dt, inv_dt = r.inv_dt;
  const int64_t n_end = r.n_end;
  for (int64_t n = r.n_begin; n < n_end;) {
    const double t = t0 + double(n) * dt;
    int64_t ii[3];
    float rr[3];
    for (int a = 0; a < 3; ++a) {  // locateTri of P0 + D t
      const double f = std::clamp(p0[a] + dd[a] * t, 0.0, nmax[a]);
      const int64_t i = std::min<int64_t>(int64_t(f), cmax[a]);
      ii[a] = i;
      rr[a] = float(f - double(i));
    }
    const int64_t b[3] = {cb[0][ii[0]], cb[1][ii[1]], cb[2][ii[2]]};
    const size_t bl = size_t(b[2] * nbxy + b[1] * nbx + b[0]);
    if (skip) {
      const int d = dist[bl];
      if (d >= min_jump) {
        // every cell of blocks b - (d-1) .. b + (d-1) has transparent corners: leave that cube
        double texit = kInf;
        for (int a = 0; a < 3; ++a) {
          if (dd[a] == 0) continue;
          const double bound = dd[a] > 0 ? double(std::min<int64_t>((b[a] + d) * B, int64_t(nmax[a])))
                                         : double(std::max<int64_t>((b[a] - d + 1) * B, 0));
          texit = std::min(texit, (bound - p0[a]) * invd[a]);
        }
        // the first sample at the exit, less a margin far above rounding: samples within
        // 1e-6 intervals before the exit face are evaluated normally (never wrongly skipped)
        int64_t next = n_end;
        if (texit < kInf) {
          const double m = std::max((texit - t0) * inv_dt - 1e-6, 0.0);
          if (m < double(n_end)) {
            next = int64_t(m);  // ceil without SSE4.1's roundsd: m >= 0
            if (double(next) < m) ++next;
          }
        }
        next = std::max(next, n + 1);
        r.n_skip += uint64_t(next - n);
        ++r.n_jumps;
        n = next;
        continue;
      }
    }
    ++r.n_eval;
    const size_t base = size_t(ii[0]) + size_t(ii[1]) * sy + size_t(ii[2]) * sz;
    if (!((occ[base >> 6] >> (base & 63)) & 1)) {  // all 8 corners transparent: alpha exactly 0
      ++n;
      continue;
    }
    if (shadeSample(r, n, rb[bl] + cr[0][ii[0]] + cr[1][ii[1]] + cr[2][ii[2]], rr, st)) break;
    ++n;
  }
}

#if VOXLAB_FAST_PACKETS

bool Frame::packetConst(const FastOptions& opt, PacketConst& pc) const {
  const bool packets = opt.packets && cpuHasAvx2() && fv.numVoxels() < (uint64_t(1) << 31) &&
                       !fv.blockRecords32().empty() && B < (1 << 20) && dims[0] < (int64_t(1) << 20) &&
                       dims[1] < (int64_t(1) << 20) && dims[2] < (int64_t(1) << 20);
  if (!packets) return false;
  pc.lanes = opt.packet_lanes != kPacket && cpuHasAvx512() ? kWidePacket : kPacket;  // 0: the widest
  for (int a = 0; a < 3; ++a) {
    pc.nmax[a] = nmax[a];
    pc.cmax[a] = int32_t(cmax[a]);
  }
  pc.sy = int32_t(sy);
  pc.sz = int32_t(sz);
  pc.nbx = int32_t(nbx);
  pc.nbxy = int32_t(nbxy);
  pc.B = B;
  pc.min_jump = min_jump;
  pc.skip = skip;
  pc.invB = 1.0f / float(B);
  pc.dist = dist;
  pc.occ32 = reinterpret_cast<const uint32_t*>(occ);
  // lane shading for the common case: integer specular exponent, no opacity correction
  pc.simd = opt.simd_shading && n_int >= 0 && !ocorr && fv.numRecords() < (uint64_t(1) << 30);
  pc.vox32 = reinterpret_cast<const int*>(V);
  pc.rbase = fv.blockRecords32().data();
  pc.rsy = int32_t(rsy);
  pc.rsz = int32_t(rsz);
  pc.pal = pal;
  pc.pal_size = fv.paletteSize();
  pc.amb = amb;
  pc.flat = flat;
  pc.Ip = Ip;
  pc.kd = kd;
  pc.ks = ks;
  pc.eps = eps;
  pc.Z = Z;
  pc.n_int = n_int;
  pc.cue = cue;
  return true;
}

/// A lane's sample shaded by Frame::shadeSample (the packet path without lane shading).
struct LaneContext {
  const Frame* frame;
  FastStats* st;
};
bool shadeLane(void* ctx, FastRay& r, int64_t n, int64_t rec, const float* rr) {
  const LaneContext& lc = *static_cast<const LaneContext*>(ctx);
  return lc.frame->shadeSample(r, n, rec, rr, *lc.st);
}
#endif

void Frame::renderTile(int x0, int y0, int x1, int y1, const PacketConst* pc, Image& img, FastStats& st) const {
  if (!pc) {
    FastRay r;
    for (int y = y0; y < y1; ++y)
      for (int x = x0; x < x1; ++x)
        if (setupRay(x, y, img.pixel(x, y), st, r)) {
          marchRay(r, st);
          finishRay(r, st);
        }
    return;
  }
#if VOXLAB_FAST_PACKETS
  // packets of up to 4x2 neighbouring pixels (8 rays in the AVX2 lanes) or 4x4 (16 in AVX-512)
  LaneContext lc{this, &st};
  FastRay lanes[kWidePacket];
  const int ph = pc->lanes / 4;
  for (int y = y0; y < y1; y += ph)
    for (int x = x0; x < x1; x += 4) {
      int nl = 0;
      for (int yy = y; yy < std::min(y1, y + ph); ++yy)
        for (int xx = x; xx < std::min(x1, x + 4); ++xx)
          if (setupRay(xx, yy, img.pixel(xx, yy), st, lanes[nl])) ++nl;
      if (nl == 0) continue;
      if (pc->lanes == kWidePacket) marchPacketAvx512(*pc, lanes, nl, st.terminated_rays, &shadeLane, &lc);
      else marchPacketAvx2(*pc, lanes, nl, st.terminated_rays, &shadeLane, &lc);
      for (int l = 0; l < nl; ++l) finishRay(lanes[l], st);
    }
#endif
}

}  // namespace fast_internal

Image renderFast(const FastVolume& fv, const Camera& cam, const FastOptions& opt, FastStats* stats) {
  using namespace fast_internal;
  const auto t_start = std::chrono::steady_clock::now();
  checkOptions(fv, opt);
  const Frame frame(fv, cam, opt);
  PacketConst pc;
  const PacketConst* packets = nullptr;
#if VOXLAB_FAST_PACKETS
  if (frame.packetConst(opt, pc)) packets = &pc;
#endif
  const int W = cam.width(), H = cam.height();
  Image img(W, H, false);
  const int T = opt.tile;
  const int tx = (W + T - 1) / T, ty = (H + T - 1) / T;
  std::vector<FastStats> tile_stats(size_t(tx) * size_t(ty));
  ProgressTask progress("tiles", uint64_t(tx) * uint64_t(ty));
  tbb::parallel_for(tbb::blocked_range<int>(0, tx * ty), [&](const tbb::blocked_range<int>& rg) {
    for (int ti = rg.begin(); ti != rg.end(); ++ti) {
      checkCancelled();
      progress.tick();
      const int x0 = (ti % tx) * T, y0 = (ti / tx) * T;
      frame.renderTile(x0, y0, std::min(W, x0 + T), std::min(H, y0 + T), packets, img, tile_stats[size_t(ti)]);
    }
  });
  if (stats) {
    FastStats total;
    for (const FastStats& st : tile_stats) total += st;
    total.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t_start).count();
    *stats = total;
  }
  return img;
}

}  // namespace voxlab::volren
