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
// Packets of 8 rays in AVX2 lanes (x86-64 with GCC/Clang: compiled for AVX2 through a target
// attribute, chosen at run time; the build itself has no -march flags).
#if defined(__GNUC__) && defined(__x86_64__)
#define VOXLAB_FAST_PACKETS 1
#include <immintrin.h>
#else
#define VOXLAB_FAST_PACKETS 0
#endif

#include "core/cancel.h"
#include "core/progress.h"
#include "core/error.h"
#include "volren/raycast_impl.h"

namespace voxlab::volren {

Vec3 FastVolume::worldMax() const {
  return origin_ + cmul(Vec3(double(dims_[0] - 1), double(dims_[1] - 1), double(dims_[2] - 1)), spacing_);
}

FastVolume FastVolume::build(const AnyVolume& vol, const TransferFunction& tf, int block) {
  if (block < 1) throw InputError("volren: fast renderer block must be >= 1");
  const Index3 dims = dimsOf(vol);
  if (dims[0] < 2 || dims[1] < 2 || dims[2] < 2) throw InputError("volren: every volume dimension must be >= 2");
  FastVolume f;
  f.dims_ = dims;
  f.block_ = block;
  const Volume<float> fv = toFloat(vol);
  f.spacing_ = fv.spacing();
  f.origin_ = fv.worldMin();
  const std::vector<RGBA> cls = classifyVoxels(vol, tf);
  Ctx c;
  c.val = fv.data();
  for (int a = 0; a < 3; ++a) {
    c.n[a] = dims[size_t(a)];
    c.inv2h[a][0] = 1.0 / (2.0 * f.spacing_[a]);
    c.inv2h[a][1] = 1.0 / f.spacing_[a];
  }
  c.stride[0] = 1;
  c.stride[1] = size_t(dims[0]);
  c.stride[2] = size_t(dims[0] * dims[1]);
  f.vox_.resize(cls.size());
  const size_t plane = c.stride[2];
  {  // palette of the distinct colours (runs of equal colours are common: one lookup per change)
    std::unordered_map<std::string, uint16_t> index;
    std::string key(sizeof(RGBA), '\0'), last;
    uint16_t last_id = 0;
    for (size_t idx = 0; idx < cls.size(); ++idx) {
      std::memcpy(&key[0], &cls[idx], sizeof(RGBA));
      if (idx == 0 || key != last) {
        auto it = index.find(key);
        if (it == index.end()) {
          if (index.size() >= 65536)
            throw InputError("vr.fast: more than 65536 distinct classified colours (e.g. gradient opacity scaling or "
                             "ramps on float data); use vr.levoy");
          it = index.emplace(key, uint16_t(index.size())).first;
          const RGBA& q = cls[idx];
          f.palette_.insert(f.palette_.end(), {q.r, q.g, q.b, q.a});
        }
        last = key;
        last_id = it->second;
      }
      f.vox_[idx].colour = last_id;
    }
  }
  tbb::parallel_for(tbb::blocked_range<int64_t>(0, dims[2]), [&](const tbb::blocked_range<int64_t>& zr) {
    for (int64_t k = zr.begin(); k != zr.end(); ++k)
      for (size_t idx = size_t(k) * plane; idx < size_t(k + 1) * plane; ++idx) {
        // every voxel's normal: a transparent corner still enters a sample's interpolation
        const Vec3 N = voxelNormal(c, idx);
        Voxel& v = f.vox_[idx];
        v.n[0] = int16_t(std::lround(N.x * 32767.0));
        v.n[1] = int16_t(std::lround(N.y * 32767.0));
        v.n[2] = int16_t(std::lround(N.z * 32767.0));
      }
  });
  for (int a = 0; a < 3; ++a) f.nb_[size_t(a)] = (dims[size_t(a)] - 1 + block - 1) / block;
  f.empty_.assign(size_t(f.nb_[0] * f.nb_[1] * f.nb_[2]), 0);
  tbb::parallel_for(tbb::blocked_range<int64_t>(0, f.nb_[2]), [&](const tbb::blocked_range<int64_t>& br) {
    for (int64_t bz = br.begin(); bz != br.end(); ++bz)
      for (int64_t by = 0; by < f.nb_[1]; ++by)
        for (int64_t bx = 0; bx < f.nb_[0]; ++bx) {
          const int64_t b[3] = {bx, by, bz};
          int64_t lo[3], hi[3];  // voxels touching cells [b*B, min((b+1)*B, n-1))
          for (int a = 0; a < 3; ++a) {
            lo[a] = b[a] * block;
            hi[a] = std::min<int64_t>((b[a] + 1) * block, dims[size_t(a)] - 1);
          }
          bool empty = true;
          for (int64_t k = lo[2]; k <= hi[2] && empty; ++k)
            for (int64_t j = lo[1]; j <= hi[1] && empty; ++j) {
              const size_t row = size_t(k) * plane + size_t(j) * c.stride[1];
              for (int64_t i = lo[0]; i <= hi[0]; ++i)
                if (cls[row + size_t(i)].a > 0) { empty = false; break; }
            }
          f.empty_[size_t((bz * f.nb_[1] + by) * f.nb_[0] + bx)] = empty ? 1 : 0;
        }
  });
  for (uint8_t e : f.empty_) f.empty_count_ += e;
  {  // box of the non-empty blocks (voxel coordinates)
    int64_t lo[3] = {f.nb_[0], f.nb_[1], f.nb_[2]}, hi[3] = {-1, -1, -1};
    for (int64_t bz = 0; bz < f.nb_[2]; ++bz)
      for (int64_t by = 0; by < f.nb_[1]; ++by)
        for (int64_t bx = 0; bx < f.nb_[0]; ++bx)
          if (!f.empty_[size_t((bz * f.nb_[1] + by) * f.nb_[0] + bx)]) {
            const int64_t b[3] = {bx, by, bz};
            for (int a = 0; a < 3; ++a) { lo[a] = std::min(lo[a], b[a]); hi[a] = std::max(hi[a], b[a]); }
          }
    if (hi[0] >= 0)
      for (int a = 0; a < 3; ++a) {
        f.occ_lo_[a] = double(lo[a] * block);
        f.occ_hi_[a] = double(std::min<int64_t>((hi[a] + 1) * block, dims[size_t(a)] - 1));
      }
  }
  // Occupancy bit per cell (linear index of its base voxel): 1 iff a corner has alpha > 0.
  {
    std::vector<uint8_t> occ(cls.size(), 0);
    tbb::parallel_for(tbb::blocked_range<int64_t>(0, dims[2] - 1), [&](const tbb::blocked_range<int64_t>& zr) {
      for (int64_t k = zr.begin(); k != zr.end(); ++k)
        for (int64_t j = 0; j + 1 < dims[1]; ++j)
          for (int64_t i = 0; i + 1 < dims[0]; ++i) {
            const size_t b = size_t(k) * plane + size_t(j) * c.stride[1] + size_t(i);
            const size_t sy = c.stride[1];
            occ[b] = (cls[b].a > 0 || cls[b + 1].a > 0 || cls[b + sy].a > 0 || cls[b + sy + 1].a > 0 ||
                      cls[b + plane].a > 0 || cls[b + plane + 1].a > 0 || cls[b + plane + sy].a > 0 ||
                      cls[b + plane + sy + 1].a > 0)
                         ? 1
                         : 0;
          }
    });
    f.occ_.assign((occ.size() + 63) / 64, 0);
    tbb::parallel_for(tbb::blocked_range<size_t>(0, f.occ_.size()), [&](const tbb::blocked_range<size_t>& wr) {
      for (size_t w = wr.begin(); w != wr.end(); ++w) {
        uint64_t bits = 0;
        for (size_t q = 0; q < 64 && w * 64 + q < occ.size(); ++q) bits |= uint64_t(occ[w * 64 + q]) << q;
        f.occ_[w] = bits;
      }
    });
  }
  // Chebyshev distance (in blocks) to the nearest non-empty block: 0 for a non-empty block, d
  // when every block within d - 1 of it is empty; outside the grid counts as empty. Two chamfer
  // sweeps over the 26-neighbourhood (exact for the Chebyshev metric), capped at 255.
  const int64_t NX = f.nb_[0], NY = f.nb_[1], NZ = f.nb_[2];
  f.dist_.assign(f.empty_.size(), 0);
  for (size_t k = 0; k < f.empty_.size(); ++k) f.dist_[k] = f.empty_[k] ? 255 : 0;
  auto at = [&](int64_t x, int64_t y, int64_t z) -> int {
    if (x < 0 || y < 0 || z < 0 || x >= NX || y >= NY || z >= NZ) return 255;
    return f.dist_[size_t((z * NY + y) * NX + x)];
  };
  for (int pass = 0; pass < 2; ++pass) {
    const int64_t sg = pass == 0 ? 1 : -1;  // pass 0: z, y, x ascending; pass 1: descending
    for (int64_t zz = 0; zz < NZ; ++zz)
      for (int64_t yy = 0; yy < NY; ++yy)
        for (int64_t xx = 0; xx < NX; ++xx) {
          const int64_t x = pass == 0 ? xx : NX - 1 - xx, y = pass == 0 ? yy : NY - 1 - yy, z = pass == 0 ? zz : NZ - 1 - zz;
          uint8_t& d = f.dist_[size_t((z * NY + y) * NX + x)];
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
  f.dist_.resize(f.dist_.size() + 4, 0);  // padding: renderFast's packets read bytes by 32-bit gathers
  return f;
}

FastStats& FastStats::operator+=(const FastStats& o) {
  rays += o.rays; rays_hit += o.rays_hit; samples += o.samples; samples_skipped += o.samples_skipped;
  block_skips += o.block_skips; shaded_samples += o.shaded_samples; terminated_rays += o.terminated_rays;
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

namespace {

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

/// One ray of renderFast: set-up, compositing state and counters.
struct FastRay {
  double p0[3], dd[3], invd[3];
  double t0, dt, inv_dt, expo;
  int64_t K, n_begin, n_end;
  float lx, ly, lz;
  double C0, C1, C2, o;
  uint64_t n_eval, n_skip, n_jumps, n_shaded;
  float* out;
};

#if VOXLAB_FAST_PACKETS
constexpr int kPacket = 8;

/// What the packet traversal needs of the prepared volume (32-bit indices: < 2^31 voxels).
struct PacketConst {
  double nmax[3];
  int32_t cmax[3];
  int32_t sy, sz, nbx, nbxy;
  int B, min_jump;
  bool skip;
  const uint8_t* dist;   // padded by 4 bytes (32-bit gathers of single bytes)
  const uint32_t* occ32;  // the occupancy words as 32-bit halves (little-endian)
  float invB = 1;         // 1 / B: block of cell i = int((i + 0.5f) * invB), exact for i + B < 2^22
  // Shading in the lanes (simd): shade()'s arithmetic for 8 rays at once; else shade() per lane.
  bool simd = false;
  const int* vox32 = nullptr;  // the voxel records as pairs of 32-bit words
  const float* pal = nullptr;
  size_t pal_size = 0;
  double amb = 0, flat = 0, Ip = 0, kd = 0, ks = 0, eps = 0, Z = 1;
  int n_int = 0;
  bool cue = false;
};

inline bool cpuHasAvx2() {
  static const bool has = __builtin_cpu_supports("avx2");
  return has;
}

/// The traversal of march() (renderFast) for up to 8 rays at once, one ray per AVX2 lane.
/// Every lane visits exactly the samples march() visits, computed with the same double
/// operations in the same order (no FMA: the target is plain AVX2), takes the same jumps and
/// counts the same; the packet advances to the smallest next sample of its lanes, lanes whose
/// next sample lies further wait. Occupied samples are shaded one lane at a time by `shade`
/// (the code of march()), so the image is bit-identical to march()'s.
__attribute__((target("avx2"))) inline __m256 lerp8(__m256 lo, __m256 hi, __m256 t) {
  return _mm256_add_ps(_mm256_mul_ps(_mm256_sub_ps(hi, lo), t), lo);
}
/// Lanes 4h .. 4h+3 of v in double.
__attribute__((target("avx2"))) inline __m256d halfPd(__m256 v, int h) {
  return _mm256_cvtps_pd(h == 0 ? _mm256_castps256_ps128(v) : _mm256_extractf128_ps(v, 1));
}

/// The smallest of 8 int32 lanes.
__attribute__((target("avx2"))) inline int32_t hmin(__m256i v) {
  __m128i mn = _mm_min_epi32(_mm256_castsi256_si128(v), _mm256_extracti128_si256(v, 1));
  mn = _mm_min_epi32(mn, _mm_shuffle_epi32(mn, 0x4E));
  mn = _mm_min_epi32(mn, _mm_shuffle_epi32(mn, 0xB1));
  return int32_t(_mm_cvtsi128_si32(mn));
}

template <class Shade>
__attribute__((target("avx2"))) void marchPacket(const PacketConst& pc, FastRay* R, int nl, uint64_t& terminated,
                                                 Shade&& shade) {
  constexpr int32_t kDone = std::numeric_limits<int32_t>::max();
  alignas(32) double a_p0[3][8], a_dd[3][8], a_invd[3][8], a_t0[8], a_dt[8], a_idt[8], a_end[8];
  alignas(32) int32_t next[8], endi[8], pos[3][8], zero[3][8];
  for (int l = 0; l < kPacket; ++l) {
    const FastRay& r = R[l < nl ? l : 0];
    for (int a = 0; a < 3; ++a) {
      a_p0[a][l] = r.p0[a];
      a_dd[a][l] = r.dd[a];
      a_invd[a][l] = r.invd[a];
      pos[a][l] = r.dd[a] > 0 ? -1 : 0;
      zero[a][l] = r.dd[a] == 0 ? -1 : 0;
    }
    a_t0[l] = r.t0; a_dt[l] = r.dt; a_idt[l] = r.inv_dt;
    a_end[l] = double(r.n_end);
    endi[l] = int32_t(r.n_end);
    next[l] = (l < nl && r.n_begin < r.n_end) ? int32_t(r.n_begin) : kDone;
  }
  __m256d vp0[3][2], vdd[3][2], vinvd[3][2], vt0[2], vdt[2], vidt[2], vend[2], vnmax[3];
  __m256i vpos[3], vzero[3];
  for (int h = 0; h < 2; ++h) {
    for (int a = 0; a < 3; ++a) {
      vp0[a][h] = _mm256_load_pd(a_p0[a] + 4 * h);
      vdd[a][h] = _mm256_load_pd(a_dd[a] + 4 * h);
      vinvd[a][h] = _mm256_load_pd(a_invd[a] + 4 * h);
    }
    vt0[h] = _mm256_load_pd(a_t0 + 4 * h);
    vdt[h] = _mm256_load_pd(a_dt + 4 * h);
    vidt[h] = _mm256_load_pd(a_idt + 4 * h);
    vend[h] = _mm256_load_pd(a_end + 4 * h);
  }
  __m128i vcmax[3];
  __m256i vnmaxi[3];
  for (int a = 0; a < 3; ++a) {
    vnmax[a] = _mm256_set1_pd(pc.nmax[a]);
    vcmax[a] = _mm_set1_epi32(pc.cmax[a]);
    vnmaxi[a] = _mm256_set1_epi32(int32_t(pc.nmax[a]));
    vpos[a] = _mm256_load_si256(reinterpret_cast<const __m256i*>(pos[a]));
    vzero[a] = _mm256_load_si256(reinterpret_cast<const __m256i*>(zero[a]));
  }
  const __m256i vendi = _mm256_load_si256(reinterpret_cast<const __m256i*>(endi));
  const __m256d zd = _mm256_setzero_pd(), inf = _mm256_set1_pd(kInf), margin = _mm256_set1_pd(1e-6);
  const __m256i vB = _mm256_set1_epi32(pc.B), vmj = _mm256_set1_epi32(pc.min_jump - 1);
  const __m256i vsy = _mm256_set1_epi32(pc.sy), vsz = _mm256_set1_epi32(pc.sz);
  const __m256i vnbx = _mm256_set1_epi32(pc.nbx), vnbxy = _mm256_set1_epi32(pc.nbxy);
  const __m256i one = _mm256_set1_epi32(1), m31 = _mm256_set1_epi32(31), mff = _mm256_set1_epi32(0xff);
  const __m256i vdone = _mm256_set1_epi32(kDone);
  __m256i veval = _mm256_setzero_si256(), vjumps = _mm256_setzero_si256(), vskip = _mm256_setzero_si256();
  alignas(32) int32_t s_ii[3][8];
  alignas(32) float s_rr[3][8];
  // lane shading state (simd): compositing in double as shade()
  alignas(32) double a_o[8], a_C[3][8];
  alignas(32) float a_l[3][8];
  alignas(32) int64_t a_K[8];
  for (int l = 0; l < kPacket; ++l) {
    const FastRay& r = R[l < nl ? l : 0];
    a_o[l] = r.o;
    a_C[0][l] = r.C0; a_C[1][l] = r.C1; a_C[2][l] = r.C2;
    a_l[0][l] = r.lx; a_l[1][l] = r.ly; a_l[2][l] = r.lz;
    a_K[l] = r.K;
  }
  __m256d vo[2], vC[3][2];
  for (int h = 0; h < 2; ++h) {
    vo[h] = _mm256_load_pd(a_o + 4 * h);
    for (int c = 0; c < 3; ++c) vC[c][h] = _mm256_load_pd(a_C[c] + 4 * h);
  }
  __m256 vl[3];
  for (int a = 0; a < 3; ++a) vl[a] = _mm256_load_ps(a_l[a]);
  const bool small_pal = pc.pal_size <= 8;
  __m256 palc[4];
  for (int ch = 0; ch < 4; ++ch) {
    alignas(32) float q[8] = {0, 0, 0, 0, 0, 0, 0, 0};
    for (size_t k = 0; k < std::min<size_t>(pc.pal_size, 8); ++k) q[k] = pc.pal[4 * k + size_t(ch)];
    palc[ch] = _mm256_load_ps(q);
  }
  const __m256i voff[8] = {_mm256_set1_epi32(0),           _mm256_set1_epi32(1),
                           _mm256_set1_epi32(pc.sy),       _mm256_set1_epi32(pc.sy + 1),
                           _mm256_set1_epi32(pc.sz),       _mm256_set1_epi32(pc.sz + 1),
                           _mm256_set1_epi32(pc.sz + pc.sy), _mm256_set1_epi32(pc.sz + pc.sy + 1)};
  const __m256i mffff = _mm256_set1_epi32(0xffff);
  const __m256 absmask = _mm256_castsi256_ps(_mm256_set1_epi32(0x7fffffff)), zf = _mm256_setzero_ps();
  const __m256d oned = _mm256_set1_pd(1.0), twod = _mm256_set1_pd(2.0);
  const __m256d vamb = _mm256_set1_pd(pc.amb), vflat = _mm256_set1_pd(pc.flat), vIp = _mm256_set1_pd(pc.Ip);
  const __m256d vkd = _mm256_set1_pd(pc.kd), vks = _mm256_set1_pd(pc.ks), veps = _mm256_set1_pd(pc.eps);
  const __m256d vZ = _mm256_set1_pd(pc.Z);
  __m256i vshaded = _mm256_setzero_si256();
  const __m256i bitv = _mm256_setr_epi32(1, 2, 4, 8, 16, 32, 64, 128);
  const __m256 halff = _mm256_set1_ps(0.5f), vinvB = _mm256_set1_ps(pc.invB);
  __m256i vnext = _mm256_load_si256(reinterpret_cast<const __m256i*>(next));
  int32_t n = hmin(vnext);
  // The packet visits sample n (the smallest next sample of its lanes); the lanes whose next
  // sample is n take it. n + 1 follows unless no lane continues there (then the minimum):
  // a branch, not a data dependence on the gathers, so the steps overlap.
  while (n != kDone) {
    const __m256i vn = _mm256_set1_epi32(n);
    const __m256i at = _mm256_cmpeq_epi32(vnext, vn);
    const __m256d dn = _mm256_set1_pd(double(n));
    __m128i ih[3][2];
    __m128 rh[3][2];
    __m256d th[2];
    for (int h = 0; h < 2; ++h) {
      const __m256d t = _mm256_add_pd(vt0[h], _mm256_mul_pd(dn, vdt[h]));  // t0 + n dt
      th[h] = t;
      for (int a = 0; a < 3; ++a) {  // locateTri: clamp(p0 + dd t, 0, nmax), cell, fraction
        const __m256d v = _mm256_add_pd(vp0[a][h], _mm256_mul_pd(vdd[a][h], t));
        const __m256d f = _mm256_max_pd(zd, _mm256_min_pd(vnmax[a], v));
        const __m128i i = _mm_min_epi32(_mm256_cvttpd_epi32(f), vcmax[a]);
        ih[a][h] = i;
        rh[a][h] = _mm256_cvtpd_ps(_mm256_sub_pd(f, _mm256_cvtepi32_pd(i)));
      }
    }
    __m256i ii[3];
    for (int a = 0; a < 3; ++a) ii[a] = _mm256_set_m128i(ih[a][1], ih[a][0]);
    const __m256i base =
        _mm256_add_epi32(ii[0], _mm256_add_epi32(_mm256_mullo_epi32(ii[1], vsy), _mm256_mullo_epi32(ii[2], vsz)));
    const __m256i word = _mm256_i32gather_epi32(reinterpret_cast<const int*>(pc.occ32), _mm256_srli_epi32(base, 5), 4);
    const __m256i occ = _mm256_and_si256(_mm256_srlv_epi32(word, _mm256_and_si256(base, m31)), one);
    __m256i jm = _mm256_setzero_si256();
    __m256i bi[3] = {_mm256_setzero_si256(), _mm256_setzero_si256(), _mm256_setzero_si256()}, d = _mm256_setzero_si256();
    if (pc.skip) {
      for (int a = 0; a < 3; ++a)  // the block of each cell: i / B (exact, see invB)
        bi[a] = _mm256_cvttps_epi32(_mm256_mul_ps(_mm256_add_ps(_mm256_cvtepi32_ps(ii[a]), halff), vinvB));
      const __m256i bl = _mm256_add_epi32(bi[0], _mm256_add_epi32(_mm256_mullo_epi32(bi[1], vnbx), _mm256_mullo_epi32(bi[2], vnbxy)));
      d = _mm256_and_si256(_mm256_i32gather_epi32(reinterpret_cast<const int*>(pc.dist), bl, 1), mff);
      jm = _mm256_and_si256(at, _mm256_cmpgt_epi32(d, vmj));
    }
    const __m256i evalm = _mm256_andnot_si256(jm, at);
    const __m256i need = _mm256_and_si256(evalm, _mm256_cmpeq_epi32(occ, one));
    const __m256i n1 = _mm256_add_epi32(vn, one);
    __m256i nw = _mm256_blendv_epi8(vnext, n1, at);
    if (!_mm256_testz_si256(jm, jm)) {
      // jump targets (march()'s arithmetic): leave the cube of blocks b - (d-1) .. b + (d-1)
      __m256i bound[3];
      for (int a = 0; a < 3; ++a) {
        const __m256i up = _mm256_min_epi32(_mm256_mullo_epi32(_mm256_add_epi32(bi[a], d), vB), vnmaxi[a]);
        const __m256i dn_ = _mm256_max_epi32(_mm256_mullo_epi32(_mm256_add_epi32(_mm256_sub_epi32(bi[a], d), one), vB),
                                             _mm256_setzero_si256());
        bound[a] = _mm256_blendv_epi8(dn_, up, vpos[a]);
      }
      __m128i jh[2];
      for (int h = 0; h < 2; ++h) {
        __m256d texit = inf;
        for (int a = 0; a < 3; ++a) {
          const __m128i bh = h == 0 ? _mm256_castsi256_si128(bound[a]) : _mm256_extracti128_si256(bound[a], 1);
          const __m256d te = _mm256_mul_pd(_mm256_sub_pd(_mm256_cvtepi32_pd(bh), vp0[a][h]), vinvd[a][h]);
          const __m128i zh = h == 0 ? _mm256_castsi256_si128(vzero[a]) : _mm256_extracti128_si256(vzero[a], 1);
          const __m256d zm = _mm256_castsi256_pd(_mm256_cvtepi32_epi64(zh));
          texit = _mm256_blendv_pd(_mm256_min_pd(te, texit), texit, zm);
        }
        const __m256d m = _mm256_max_pd(zd, _mm256_sub_pd(_mm256_mul_pd(_mm256_sub_pd(texit, vt0[h]), vidt[h]), margin));
        const __m256d lt = _mm256_cmp_pd(m, vend[h], _CMP_LT_OQ);
        const __m256d nx = _mm256_blendv_pd(vend[h], _mm256_round_pd(m, _MM_FROUND_TO_POS_INF | _MM_FROUND_NO_EXC), lt);
        jh[h] = _mm256_cvttpd_epi32(nx);
      }
      const __m256i jn = _mm256_max_epi32(_mm256_set_m128i(jh[1], jh[0]), n1);
      nw = _mm256_blendv_epi8(nw, jn, jm);
      vskip = _mm256_add_epi32(vskip, _mm256_and_si256(jm, _mm256_sub_epi32(jn, vn)));
      vjumps = _mm256_sub_epi32(vjumps, jm);
    }
    veval = _mm256_sub_epi32(veval, evalm);
    // lanes past their last sample are done (kDone >= every end)
    nw = _mm256_blendv_epi8(vdone, nw, _mm256_cmpgt_epi32(vendi, nw));
    int bits = _mm256_movemask_ps(_mm256_castsi256_ps(need));
    int tbits = 0;  // lanes terminated at n
    if (bits && pc.simd) {
      // shade()'s interpolation, shading and compositing, lane by lane the same operations
      const __m256 rx = _mm256_set_m128(rh[0][1], rh[0][0]), ry = _mm256_set_m128(rh[1][1], rh[1][0]),
                   rz = _mm256_set_m128(rh[2][1], rh[2][0]);
      __m256 xl[4][7];
      for (int p = 0; p < 4; ++p) {  // corner pairs q0, q2 (+y), q4 (+z), q6 (+y+z), each with its +x neighbour
        __m256 cv[2][7];
        for (int k = 0; k < 2; ++k) {
          const __m256i idx = _mm256_add_epi32(base, voff[2 * p + k]);
          const __m256i lo = _mm256_i32gather_epi32(pc.vox32, idx, 8);
          const __m256i hi = _mm256_i32gather_epi32(pc.vox32 + 1, idx, 8);
          const __m256i col = _mm256_and_si256(lo, mffff);
          if (small_pal) {
            for (int ch = 0; ch < 4; ++ch) cv[k][ch] = _mm256_permutevar8x32_ps(palc[ch], col);
          } else {
            const __m256i c4 = _mm256_slli_epi32(col, 2);
            for (int ch = 0; ch < 4; ++ch) cv[k][ch] = _mm256_i32gather_ps(pc.pal + ch, c4, 4);
          }
          cv[k][4] = _mm256_cvtepi32_ps(_mm256_srai_epi32(lo, 16));
          cv[k][5] = _mm256_cvtepi32_ps(_mm256_srai_epi32(_mm256_slli_epi32(hi, 16), 16));
          cv[k][6] = _mm256_cvtepi32_ps(_mm256_srai_epi32(hi, 16));
        }
        for (int ch = 0; ch < 7; ++ch) xl[p][ch] = lerp8(cv[0][ch], cv[1][ch], rx);
      }
      __m256 res[7];
      for (int ch = 0; ch < 7; ++ch) res[ch] = lerp8(lerp8(xl[0][ch], xl[1][ch], ry), lerp8(xl[2][ch], xl[3][ch], ry), rz);
      const __m256 nn = _mm256_add_ps(_mm256_add_ps(_mm256_mul_ps(res[4], res[4]), _mm256_mul_ps(res[5], res[5])),
                                      _mm256_mul_ps(res[6], res[6]));
      const __m256 dotl = _mm256_add_ps(_mm256_add_ps(_mm256_mul_ps(res[4], vl[0]), _mm256_mul_ps(res[5], vl[1])),
                                        _mm256_mul_ps(res[6], vl[2]));
      const __m256 ct = _mm256_div_ps(_mm256_and_ps(dotl, absmask), _mm256_sqrt_ps(nn));
      const __m256 nnpos = _mm256_cmp_ps(nn, zf, _CMP_GT_OQ);
      for (int h = 0; h < 2; ++h) {
        const __m256d a = _mm256_max_pd(zd, _mm256_min_pd(oned, halfPd(res[3], h)));
        const __m256d ctd = halfPd(ct, h);
        const __m256d ca = _mm256_max_pd(_mm256_sub_pd(_mm256_mul_pd(_mm256_mul_pd(twod, ctd), ctd), oned), zd);
        __m256d sp = oned, b = ca;
        for (int e = pc.n_int; e > 0; e >>= 1) {
          if (e & 1) sp = _mm256_mul_pd(sp, b);
          b = _mm256_mul_pd(b, b);
        }
        __m256d sh = _mm256_add_pd(vamb, _mm256_mul_pd(vIp, _mm256_add_pd(_mm256_mul_pd(vkd, ctd), _mm256_mul_pd(vks, sp))));
        sh = _mm256_max_pd(zd, _mm256_min_pd(oned, sh));
        const __m128 nph = h == 0 ? _mm256_castps256_ps128(nnpos) : _mm256_extractf128_ps(nnpos, 1);
        sh = _mm256_blendv_pd(vflat, sh, _mm256_castsi256_pd(_mm256_cvtepi32_epi64(_mm_castps_si128(nph))));
        if (pc.cue) sh = _mm256_mul_pd(sh, _mm256_max_pd(_mm256_sub_pd(oned, _mm256_div_pd(th[h], vZ)), zd));
        const __m128i nh = h == 0 ? _mm256_castsi256_si128(need) : _mm256_extracti128_si256(need, 1);
        const __m256d valid =
            _mm256_and_pd(_mm256_castsi256_pd(_mm256_cvtepi32_epi64(nh)), _mm256_cmp_pd(a, zd, _CMP_GT_OQ));
        const __m256d w = _mm256_mul_pd(_mm256_mul_pd(vo[h], a), sh);
        for (int c = 0; c < 3; ++c)
          vC[c][h] = _mm256_blendv_pd(vC[c][h], _mm256_add_pd(vC[c][h], _mm256_mul_pd(w, halfPd(res[c], h))), valid);
        vo[h] = _mm256_blendv_pd(vo[h], _mm256_mul_pd(vo[h], _mm256_sub_pd(oned, a)), valid);
        const int vb = _mm256_movemask_pd(valid);
        vshaded = _mm256_sub_epi32(vshaded, _mm256_set_epi32(
            h == 1 ? -((vb >> 3) & 1) : 0, h == 1 ? -((vb >> 2) & 1) : 0, h == 1 ? -((vb >> 1) & 1) : 0, h == 1 ? -(vb & 1) : 0,
            h == 0 ? -((vb >> 3) & 1) : 0, h == 0 ? -((vb >> 2) & 1) : 0, h == 0 ? -((vb >> 1) & 1) : 0, h == 0 ? -(vb & 1) : 0));
        if (pc.eps > 0) tbits |= _mm256_movemask_pd(_mm256_and_pd(valid, _mm256_cmp_pd(vo[h], veps, _CMP_LT_OQ))) << (4 * h);
      }
      for (int tb = tbits; tb; tb &= tb - 1)
        if (int64_t(n) + 1 < a_K[__builtin_ctz(unsigned(tb))]) ++terminated;
    } else if (bits) {
      for (int a = 0; a < 3; ++a) {
        _mm256_store_si256(reinterpret_cast<__m256i*>(s_ii[a]), ii[a]);
        _mm256_store_ps(s_rr[a], _mm256_set_m128(rh[a][1], rh[a][0]));
      }
      do {
        const int l = __builtin_ctz(unsigned(bits));
        bits &= bits - 1;
        const int64_t iil[3] = {s_ii[0][l], s_ii[1][l], s_ii[2][l]};
        const float rrl[3] = {s_rr[0][l], s_rr[1][l], s_rr[2][l]};
        if (shade(R[l], int64_t(n), iil, rrl)) tbits |= 1 << l;
      } while (bits);
    }
    if (tbits)
      nw = _mm256_blendv_epi8(nw, vdone, _mm256_cmpeq_epi32(_mm256_and_si256(_mm256_set1_epi32(tbits), bitv), bitv));
    vnext = nw;
    if (_mm256_movemask_ps(_mm256_castsi256_ps(_mm256_cmpeq_epi32(nw, n1))))
      ++n;
    else
      n = hmin(nw);
  }
  alignas(32) int32_t ce[8], cj[8], cs[8], csh[8];
  _mm256_store_si256(reinterpret_cast<__m256i*>(csh), vshaded);
  if (pc.simd) {
    for (int h = 0; h < 2; ++h) {
      _mm256_store_pd(a_o + 4 * h, vo[h]);
      for (int c = 0; c < 3; ++c) _mm256_store_pd(a_C[c] + 4 * h, vC[c][h]);
    }
    for (int l = 0; l < nl; ++l) {
      R[l].o = a_o[l];
      R[l].C0 = a_C[0][l]; R[l].C1 = a_C[1][l]; R[l].C2 = a_C[2][l];
      R[l].n_shaded += uint64_t(csh[l]);
    }
  }
  _mm256_store_si256(reinterpret_cast<__m256i*>(ce), veval);
  _mm256_store_si256(reinterpret_cast<__m256i*>(cj), vjumps);
  _mm256_store_si256(reinterpret_cast<__m256i*>(cs), vskip);
  for (int l = 0; l < nl; ++l) {
    R[l].n_eval += uint64_t(ce[l]);
    R[l].n_jumps += uint64_t(cj[l]);
    R[l].n_skip += uint64_t(cs[l]);
  }
}
#endif

}  // namespace

Image renderFast(const FastVolume& fv, const Camera& cam, const FastOptions& opt, FastStats* stats) {
  const auto t_start = std::chrono::steady_clock::now();
  if (!(opt.step > 0) || !std::isfinite(opt.step)) throw InputError("volren: step must be > 0");
  if (opt.opacity_correction && !(opt.opacity_reference > 0)) throw InputError("volren: opacity_reference must be > 0");
  if (opt.tile < 1) throw InputError("volren: tile must be >= 1");
  if (opt.min_jump < 1) throw InputError("volren: min_jump must be >= 1");
  if (fv.numVoxels() == 0) throw InputError("volren: fast renderer needs a built volume");
  const RenderOptions ropt = fastAsRenderOptions(opt);
  const Index3 dims = fv.dims();
  Ctx c;  // only n[] is used by clipRay
  for (int a = 0; a < 3; ++a) c.n[a] = dims[size_t(a)];
  const size_t sy = size_t(dims[0]), sz = size_t(dims[0] * dims[1]);
  const Vec3 sp = fv.spacing();
  double Z = 0;  // as Caster: the largest depth of the box corners
  {
    const Vec3 bmin = fv.worldMin(), bmax = fv.worldMax();
    for (int corner = 0; corner < 8; ++corner) {
      const Vec3 p((corner & 1) ? bmax.x : bmin.x, (corner & 2) ? bmax.y : bmin.y, (corner & 4) ? bmax.z : bmin.z);
      const double z = cam.projection() == Projection::Orthographic ? dot(p - cam.eye(), cam.forward())
                                                                      : length(p - cam.eye());
      Z = std::max(Z, z);
    }
    Z = Z > 0 ? Z : 1;
  }
  const int B = fv.block();
  std::vector<int32_t> cell_block[3];
  for (int a = 0; a < 3; ++a) {
    cell_block[a].resize(size_t(dims[size_t(a)]));
    for (int64_t i = 0; i < dims[size_t(a)]; ++i) cell_block[a][size_t(i)] = int32_t(i / B);
  }
  const Lighting& L = opt.light;
  const double amb = L.Ia * L.ka;
  const double flat = std::clamp(L.Ia * L.ka + L.Ip * L.kd, 0.0, 1.0);
  const int n_int = (L.n >= 0 && L.n <= 64 && L.n == std::floor(L.n)) ? int(L.n) : -1;
  const double corr = opt.opacity_correction ? 1.0 / opt.opacity_reference : 0.0;
  const FastVolume::Voxel* V = fv.voxels();
  const float* pal = fv.palette();
  const RGBA bg = opt.background;
  const bool cue = opt.depth_cue;
  const double eps = opt.epsilon;

  const int W = cam.width(), H = cam.height();
  Image img(W, H, false);
  const int T = opt.tile;
  const int tx = (W + T - 1) / T, ty = (H + T - 1) / T;
  std::vector<FastStats> tile_stats(size_t(tx) * size_t(ty));

  const int32_t* cb[3] = {cell_block[0].data(), cell_block[1].data(), cell_block[2].data()};
  const uint8_t* dist = fv.distances();
  const uint64_t* occ = fv.occupancy();
  const int64_t nbx = fv.blocks()[0], nbxy = fv.blocks()[0] * fv.blocks()[1];
  const double nmax[3] = {double(dims[0] - 1), double(dims[1] - 1), double(dims[2] - 1)};
  const int64_t cmax[3] = {dims[0] - 2, dims[1] - 2, dims[2] - 2};
  const bool skip = opt.skip_empty, ocorr = opt.opacity_correction;
  const int min_jump = opt.min_jump;
  const double olo[3] = {fv.occupiedLo().x, fv.occupiedLo().y, fv.occupiedLo().z};
  const double ohi[3] = {fv.occupiedHi().x, fv.occupiedHi().y, fv.occupiedHi().z};
  const double Ip = L.Ip, kd = L.kd, ks = L.ks, Ln = L.n;

  // Per-ray set-up (render()'s rays and clipping, then the box of the non-empty blocks).
  auto setup = [&](int px, int py, float* out, FastStats& st, FastRay& r) -> bool {
    ++st.rays;
    const Ray ray = cam.ray(px, py);
    const Vec3 P0 = fv.worldToIndex(ray.origin), D = cdiv(ray.dir, sp);
    const Seg s = clipRay(c, ropt, ray, P0, D);
    out[0] = bg.r; out[1] = bg.g; out[2] = bg.b; out[3] = bg.a;
    if (!s.hit) return false;
    ++st.rays_hit;
    r.out = out;
    r.expo = ocorr ? s.d_vox * corr : 1.0;
    const Vec3 Ld = -ray.dir;
    r.lx = float(Ld.x); r.ly = float(Ld.y); r.lz = float(Ld.z);
    const double p0[3] = {P0.x, P0.y, P0.z}, dd[3] = {D.x, D.y, D.z};
    for (int a = 0; a < 3; ++a) {
      r.p0[a] = p0[a];
      r.dd[a] = dd[a];
      r.invd[a] = dd[a] != 0 ? 1.0 / dd[a] : 0.0;
    }
    r.t0 = s.t0; r.dt = s.dt; r.inv_dt = 1.0 / s.dt;
    r.K = s.K;
    r.C0 = r.C1 = r.C2 = 0; r.o = 1;
    r.n_eval = r.n_skip = r.n_jumps = r.n_shaded = 0;
    r.n_begin = 0; r.n_end = r.K;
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
  };

  // Sample n of ray r in cell ii with fractions rr (occupied cell): interpolation, shading,
  // compositing. Returns true when the ray terminates.
  auto shade = [&](FastRay& r, int64_t n, const int64_t* ii, const float* rr, FastStats& st) -> bool {
    const size_t base = size_t(ii[0]) + size_t(ii[1]) * sy + size_t(ii[2]) * sz;
    const FastVolume::Voxel* q0 = V + base;
    const FastVolume::Voxel* q2 = q0 + sy;
    const FastVolume::Voxel* q4 = q0 + sz;
    const FastVolume::Voxel* q6 = q4 + sy;
    // corner k: r, g, b, a (palette) and the normal in its stored 16-bit units: only its
    // direction matters (ct below divides by its length), so it is not rescaled.
    const float rx = rr[0], ry = rr[1], rz = rr[2];
    alignas(16) float res[8];
#if defined(__SSE2__)
    {  // 4-wide lerps straight from the records (no stack round trip: avoids failed store forwarding)
      const __m128 vrx = _mm_set1_ps(rx), vry = _mm_set1_ps(ry), vrz = _mm_set1_ps(rz);
      auto lerp = [](__m128 lo, __m128 hi, __m128 t) { return _mm_add_ps(_mm_mul_ps(_mm_sub_ps(hi, lo), t), lo); };
      auto colOf = [pal](const FastVolume::Voxel* q) { return _mm_loadu_ps(pal + 4 * size_t(q->colour)); };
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
      res[4] = res[5]; res[5] = res[6]; res[6] = res[7];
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
      auto lerp8 = [&](float (*v)[4], float* out) {  // interp()'s order: t0..t5, 7 lerps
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
    r.C0 += w * double(res[0]); r.C1 += w * double(res[1]); r.C2 += w * double(res[2]);
    r.o *= 1 - a;
    if (eps > 0 && r.o < eps) {
      if (n + 1 < r.K) ++st.terminated_rays;
      return true;
    }
    return false;
  };

  auto finish = [&](FastRay& r, FastStats& st) {
    // A ray stopped by adaptive termination never reaches the samples past the occupied box,
    // so vr.levoy does not take them either: samples + samples_skipped = vr.levoy's samples.
    if (!(eps > 0 && r.o < eps)) r.n_skip += uint64_t(r.K - r.n_end);
    st.samples += r.n_eval; st.samples_skipped += r.n_skip; st.block_skips += r.n_jumps; st.shaded_samples += r.n_shaded;
    r.out[0] = float(r.C0 + r.o * bg.r); r.out[1] = float(r.C1 + r.o * bg.g); r.out[2] = float(r.C2 + r.o * bg.b);
    r.out[3] = float(1 - r.o + r.o * bg.a);
  };

  // One ray at a time (the reference path; also used without AVX2 or with packets = false).
  auto march = [&](FastRay& r, FastStats& st) {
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
      if (skip) {
        const int64_t b[3] = {cb[0][ii[0]], cb[1][ii[1]], cb[2][ii[2]]};
        const int d = dist[size_t(b[2] * nbxy + b[1] * nbx + b[0])];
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
      if (shade(r, n, ii, rr, st)) break;
      ++n;
    }
  };

#if VOXLAB_FAST_PACKETS
  const bool packets = opt.packets && cpuHasAvx2() && fv.numVoxels() < (uint64_t(1) << 31) && B < (1 << 20) &&
                       dims[0] < (int64_t(1) << 20) && dims[1] < (int64_t(1) << 20) && dims[2] < (int64_t(1) << 20);
  PacketConst pc;
  if (packets) {
    for (int a = 0; a < 3; ++a) {
      pc.nmax[a] = nmax[a];
      pc.cmax[a] = int32_t(cmax[a]);
    }
    pc.sy = int32_t(sy); pc.sz = int32_t(sz);
    pc.nbx = int32_t(nbx); pc.nbxy = int32_t(nbxy);
    pc.B = B; pc.min_jump = min_jump; pc.skip = skip;
    pc.invB = 1.0f / float(B);
    pc.dist = dist;
    pc.occ32 = reinterpret_cast<const uint32_t*>(occ);
    // lane shading for the common case: integer specular exponent, no opacity correction
    pc.simd = opt.simd_shading && n_int >= 0 && !ocorr && fv.numVoxels() < (uint64_t(1) << 30);
    pc.vox32 = reinterpret_cast<const int*>(V);
    pc.pal = pal;
    pc.pal_size = fv.paletteSize();
    pc.amb = amb; pc.flat = flat; pc.Ip = Ip; pc.kd = kd; pc.ks = ks; pc.eps = eps; pc.Z = Z;
    pc.n_int = n_int;
    pc.cue = cue;
  }
#else
  const bool packets = false;
#endif

  ProgressTask progress("tiles", uint64_t(tx) * uint64_t(ty));
  tbb::parallel_for(tbb::blocked_range<int>(0, tx * ty), [&](const tbb::blocked_range<int>& rg) {
    for (int ti = rg.begin(); ti != rg.end(); ++ti) {
      checkCancelled();
      progress.tick();
      FastStats& st = tile_stats[size_t(ti)];
      const int x0 = (ti % tx) * T, y0 = (ti / tx) * T;
      const int x1 = std::min(W, x0 + T), y1 = std::min(H, y0 + T);
      if (!packets) {
        FastRay r;
        for (int y = y0; y < y1; ++y)
          for (int x = x0; x < x1; ++x)
            if (setup(x, y, img.pixel(x, y), st, r)) {
              march(r, st);
              finish(r, st);
            }
        continue;
      }
#if VOXLAB_FAST_PACKETS
      // packets of up to 4x2 neighbouring pixels (8 rays in the AVX2 lanes)
      FastRay lanes[kPacket];
      for (int y = y0; y < y1; y += 2)
        for (int x = x0; x < x1; x += 4) {
          int nl = 0;
          for (int yy = y; yy < std::min(y1, y + 2); ++yy)
            for (int xx = x; xx < std::min(x1, x + 4); ++xx)
              if (setup(xx, yy, img.pixel(xx, yy), st, lanes[nl])) ++nl;
          if (nl == 0) continue;
          marchPacket(pc, lanes, nl, st.terminated_rays, [&](FastRay& r, int64_t n, const int64_t* ii, const float* rr) {
            return shade(r, n, ii, rr, st);
          });
          for (int l = 0; l < nl; ++l) finish(lanes[l], st);
        }
#endif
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
