// renderFast's 16-lane packet path: marchPacketAvx2's traversal and lane shading for 16 rays (4x4
// pixels) in AVX-512 registers, on CPUs with AVX-512 F/BW/DQ/VL (chosen at run time). The packet
// path is bound by its instruction count (results/bench/RESULTS_vr_fast.md), and one 512-bit
// instruction does the work of two 256-bit ones where the CPU executes it at full width. Every
// lane computes what marchRay computes, with the same double and float operations in the same
// order (no FMA: -ffp-contract=off), so the image and counters are bit-identical to the 8-lane
// path and to one ray at a time (tested). Compiled alone with -mavx512f -mavx512bw -mavx512dq
// -mavx512vl; see fast_internal.h.
#include "volren/fast_internal.h"

#if VOXLAB_FAST_PACKETS
#include <immintrin.h>

#include <limits>

namespace voxlab::volren::fast_internal {
namespace {

constexpr int kLanes = kWidePacket;
constexpr double kInf = std::numeric_limits<double>::infinity();

inline __m512 lerp16(__m512 lo, __m512 hi, __m512 t) {
  return _mm512_add_ps(_mm512_mul_ps(_mm512_sub_ps(hi, lo), t), lo);
}
/// Lanes 8h .. 8h+7 of v in double.
inline __m512d halfPd(__m512 v, int h) {
  return _mm512_cvtps_pd(h == 0 ? _mm512_castps512_ps256(v) : _mm512_extractf32x8_ps(v, 1));
}
inline __m512i join(__m256i lo, __m256i hi) { return _mm512_inserti64x4(_mm512_castsi256_si512(lo), hi, 1); }
inline __m256i half(__m512i v, int h) { return h == 0 ? _mm512_castsi512_si256(v) : _mm512_extracti64x4_epi64(v, 1); }

/// v[idx[l]] for the 16 lanes by scalar loads: the block distances are bytes, which a hardware
/// gather does not read.
template <typename T>
inline __m512i gather16(const T* v, __m512i idx) {
  alignas(64) int32_t i[kLanes], o[kLanes];
  _mm512_store_si512(i, idx);
  for (int l = 0; l < kLanes; ++l) o[l] = int32_t(v[i[l]]);
  return _mm512_load_si512(o);
}

/// Four 16-byte rows, one per lane l, l + 4, l + 8, l + 12, in the four 128-bit parts.
inline __m512i rows4(const char* a0, const char* a1, const char* a2, const char* a3) {
  __m512i y = _mm512_castsi128_si512(_mm_loadu_si128(reinterpret_cast<const __m128i*>(a0)));
  y = _mm512_inserti32x4(y, _mm_loadu_si128(reinterpret_cast<const __m128i*>(a1)), 1);
  y = _mm512_inserti32x4(y, _mm_loadu_si128(reinterpret_cast<const __m128i*>(a2)), 2);
  return _mm512_inserti32x4(y, _mm_loadu_si128(reinterpret_cast<const __m128i*>(a3)), 3);
}

}  // namespace

void marchPacketAvx512(const PacketConst& pc, FastRay* R, int nl, uint64_t& terminated, LaneShade shade,
                       void* shade_ctx) {
  constexpr int32_t kDone = std::numeric_limits<int32_t>::max();
  alignas(64) double a_p0[3][kLanes], a_dd[3][kLanes], a_invd[3][kLanes], a_t0[kLanes], a_dt[kLanes], a_idt[kLanes],
      a_end[kLanes], a_o[kLanes], a_C[3][kLanes];
  alignas(64) int32_t next[kLanes], endi[kLanes];
  alignas(64) float a_l[3][kLanes];
  int64_t a_K[kLanes];
  __mmask16 pos[3] = {0, 0, 0}, zero[3] = {0, 0, 0};
  for (int l = 0; l < kLanes; ++l) {
    const FastRay& r = R[l < nl ? l : 0];
    for (int a = 0; a < 3; ++a) {
      a_p0[a][l] = r.p0[a];
      a_dd[a][l] = r.dd[a];
      a_invd[a][l] = r.invd[a];
      if (r.dd[a] > 0) pos[a] |= __mmask16(1u << l);
      if (r.dd[a] == 0) zero[a] |= __mmask16(1u << l);
    }
    a_t0[l] = r.t0;
    a_dt[l] = r.dt;
    a_idt[l] = r.inv_dt;
    a_end[l] = double(r.n_end);
    endi[l] = int32_t(r.n_end);
    next[l] = (l < nl && r.n_begin < r.n_end) ? int32_t(r.n_begin) : kDone;
    a_o[l] = r.o;
    a_C[0][l] = r.C0;
    a_C[1][l] = r.C1;
    a_C[2][l] = r.C2;
    a_l[0][l] = r.lx;
    a_l[1][l] = r.ly;
    a_l[2][l] = r.lz;
    a_K[l] = r.K;
  }
  __m512d vp0[3][2], vdd[3][2], vinvd[3][2], vt0[2], vdt[2], vidt[2], vend[2], vnmax[3], vo[2], vC[3][2];
  for (int h = 0; h < 2; ++h) {
    for (int a = 0; a < 3; ++a) {
      vp0[a][h] = _mm512_load_pd(a_p0[a] + 8 * h);
      vdd[a][h] = _mm512_load_pd(a_dd[a] + 8 * h);
      vinvd[a][h] = _mm512_load_pd(a_invd[a] + 8 * h);
    }
    vt0[h] = _mm512_load_pd(a_t0 + 8 * h);
    vdt[h] = _mm512_load_pd(a_dt + 8 * h);
    vidt[h] = _mm512_load_pd(a_idt + 8 * h);
    vend[h] = _mm512_load_pd(a_end + 8 * h);
    vo[h] = _mm512_load_pd(a_o + 8 * h);
    for (int c = 0; c < 3; ++c) vC[c][h] = _mm512_load_pd(a_C[c] + 8 * h);
  }
  __m256i vcmax[3];
  __m512i vnmaxi[3];
  __m512 vl[3];
  for (int a = 0; a < 3; ++a) {
    vnmax[a] = _mm512_set1_pd(pc.nmax[a]);
    vcmax[a] = _mm256_set1_epi32(pc.cmax[a]);
    vnmaxi[a] = _mm512_set1_epi32(int32_t(pc.nmax[a]));
    vl[a] = _mm512_load_ps(a_l[a]);
  }
  const __m512i vendi = _mm512_load_si512(endi);
  const __m512d zd = _mm512_setzero_pd(), inf = _mm512_set1_pd(kInf), margin = _mm512_set1_pd(1e-6);
  const __m512i vB = _mm512_set1_epi32(pc.B), vmj = _mm512_set1_epi32(pc.min_jump - 1);
  const __m512i vsy = _mm512_set1_epi32(pc.sy), vsz = _mm512_set1_epi32(pc.sz);
  const __m512i vnbx = _mm512_set1_epi32(pc.nbx), vnbxy = _mm512_set1_epi32(pc.nbxy);
  const __m512i vrsy = _mm512_set1_epi32(pc.rsy), vrsz = _mm512_set1_epi32(pc.rsz);
  const __m512i one = _mm512_set1_epi32(1), m31 = _mm512_set1_epi32(31), vdone = _mm512_set1_epi32(kDone);
  const __m512i one64 = _mm512_set1_epi64(1);
  __m512i veval = _mm512_setzero_si512(), vjumps = _mm512_setzero_si512(), vskip = _mm512_setzero_si512();
  __m512i vshaded[2] = {_mm512_setzero_si512(), _mm512_setzero_si512()};  // per half, 64-bit lanes
  const bool small_pal = pc.pal_size <= 16;
  __m512 palc[4];
  for (int ch = 0; ch < 4; ++ch) {
    alignas(64) float q[kLanes] = {};
    for (size_t k = 0; k < (pc.pal_size < 16 ? pc.pal_size : size_t(16)); ++k) q[k] = pc.pal[4 * k + size_t(ch)];
    palc[ch] = _mm512_load_ps(q);
  }
  const __m512i qorder = _mm512_setr_epi64(0, 2, 4, 6, 1, 3, 5, 7);
  const __m512 absmask = _mm512_castsi512_ps(_mm512_set1_epi32(0x7fffffff)), zf = _mm512_setzero_ps();
  const __m512d oned = _mm512_set1_pd(1.0), twod = _mm512_set1_pd(2.0);
  const __m512d vamb = _mm512_set1_pd(pc.amb), vflat = _mm512_set1_pd(pc.flat), vIp = _mm512_set1_pd(pc.Ip);
  const __m512d vkd = _mm512_set1_pd(pc.kd), vks = _mm512_set1_pd(pc.ks), veps = _mm512_set1_pd(pc.eps);
  const __m512d vZ = _mm512_set1_pd(pc.Z);
  const __m512 halff = _mm512_set1_ps(0.5f), vinvB = _mm512_set1_ps(pc.invB);
  alignas(64) int32_t s_rec[kLanes];
  alignas(64) float s_rr[3][kLanes];
  __m512i vnext = _mm512_load_si512(next);
  int32_t n = _mm512_reduce_min_epi32(vnext);
  // A block spans B samples of a ray, so the lanes' blocks mostly stay from one sample to the next:
  // their distances and record offsets are looked up again only when one of them changes.
  __m512i c_bl = _mm512_set1_epi32(-1), c_d = _mm512_setzero_si512(), c_rb = _mm512_setzero_si512();
  bool have_d = false, have_rb = false;
  // As marchPacketAvx2: the packet visits the smallest next sample of its lanes.
  while (n != kDone) {
    const __m512i vn = _mm512_set1_epi32(n);
    const __mmask16 at = _mm512_cmpeq_epi32_mask(vnext, vn);
    const __m512d dn = _mm512_set1_pd(double(n));
    __m256i ih[3][2];
    __m256 rh[3][2];
    __m512d th[2];
    for (int h = 0; h < 2; ++h) {
      const __m512d t = _mm512_add_pd(vt0[h], _mm512_mul_pd(dn, vdt[h]));  // t0 + n dt
      th[h] = t;
      for (int a = 0; a < 3; ++a) {  // locateTri: clamp(p0 + dd t, 0, nmax), cell, fraction
        const __m512d v = _mm512_add_pd(vp0[a][h], _mm512_mul_pd(vdd[a][h], t));
        const __m512d f = _mm512_max_pd(zd, _mm512_min_pd(vnmax[a], v));
        const __m256i i = _mm256_min_epi32(_mm512_cvttpd_epi32(f), vcmax[a]);
        ih[a][h] = i;
        rh[a][h] = _mm512_cvtpd_ps(_mm512_sub_pd(f, _mm512_cvtepi32_pd(i)));
      }
    }
    __m512i ii[3], bi[3];
    for (int a = 0; a < 3; ++a) {
      ii[a] = join(ih[a][0], ih[a][1]);
      bi[a] = _mm512_cvttps_epi32(_mm512_mul_ps(_mm512_add_ps(_mm512_cvtepi32_ps(ii[a]), halff), vinvB));
    }
    const __m512i base =
        _mm512_add_epi32(ii[0], _mm512_add_epi32(_mm512_mullo_epi32(ii[1], vsy), _mm512_mullo_epi32(ii[2], vsz)));
    // one hardware gather: its latency overlaps the block lookups below (scalar loads were slower)
    const __m512i word = _mm512_i32gather_epi32(_mm512_srli_epi32(base, 5), pc.occ32, 4);
    const __mmask16 occ = _mm512_test_epi32_mask(_mm512_srlv_epi32(word, _mm512_and_si512(base, m31)), one);
    const __m512i bl =
        _mm512_add_epi32(bi[0], _mm512_add_epi32(_mm512_mullo_epi32(bi[1], vnbx), _mm512_mullo_epi32(bi[2], vnbxy)));
    if (_mm512_cmpneq_epi32_mask(bl, c_bl)) {  // a lane entered another block: its lookups are stale
      c_bl = bl;
      have_d = have_rb = false;
    }
    __m512i d = _mm512_setzero_si512();
    __mmask16 jm = 0;
    if (pc.skip) {
      if (!have_d) {
        c_d = gather16(pc.dist, bl);
        have_d = true;
      }
      d = c_d;
      jm = at & _mm512_cmpgt_epi32_mask(d, vmj);
    }
    const __mmask16 evalm = at & __mmask16(~jm);
    const __mmask16 need = evalm & occ;
    const __m512i n1 = _mm512_add_epi32(vn, one);
    __m512i nw = _mm512_mask_blend_epi32(at, vnext, n1);
    if (jm) {
      // jump targets (marchRay's arithmetic): leave the cube of blocks b - (d-1) .. b + (d-1)
      __m512i bound[3];
      for (int a = 0; a < 3; ++a) {
        const __m512i up = _mm512_min_epi32(_mm512_mullo_epi32(_mm512_add_epi32(bi[a], d), vB), vnmaxi[a]);
        const __m512i dn_ = _mm512_max_epi32(_mm512_mullo_epi32(_mm512_add_epi32(_mm512_sub_epi32(bi[a], d), one), vB),
                                             _mm512_setzero_si512());
        bound[a] = _mm512_mask_blend_epi32(pos[a], dn_, up);
      }
      __m256i jh[2];
      for (int h = 0; h < 2; ++h) {
        __m512d texit = inf;
        for (int a = 0; a < 3; ++a) {
          const __m512d te =
              _mm512_mul_pd(_mm512_sub_pd(_mm512_cvtepi32_pd(half(bound[a], h)), vp0[a][h]), vinvd[a][h]);
          texit = _mm512_mask_blend_pd(__mmask8(zero[a] >> (8 * h)), _mm512_min_pd(te, texit), texit);
        }
        const __m512d m =
            _mm512_max_pd(zd, _mm512_sub_pd(_mm512_mul_pd(_mm512_sub_pd(texit, vt0[h]), vidt[h]), margin));
        const __mmask8 lt = _mm512_cmp_pd_mask(m, vend[h], _CMP_LT_OQ);
        const __m512d nx =
            _mm512_mask_blend_pd(lt, vend[h], _mm512_roundscale_pd(m, _MM_FROUND_TO_POS_INF | _MM_FROUND_NO_EXC));
        jh[h] = _mm512_cvttpd_epi32(nx);
      }
      const __m512i jn = _mm512_max_epi32(join(jh[0], jh[1]), n1);
      nw = _mm512_mask_blend_epi32(jm, nw, jn);
      vskip = _mm512_mask_add_epi32(vskip, jm, vskip, _mm512_sub_epi32(jn, vn));
      vjumps = _mm512_mask_add_epi32(vjumps, jm, vjumps, one);
    }
    veval = _mm512_mask_add_epi32(veval, evalm, veval, one);
    // lanes past their last sample are done (kDone >= every end)
    nw = _mm512_mask_blend_epi32(_mm512_cmpgt_epi32_mask(vendi, nw), vdone, nw);
    int tbits = 0;                         // lanes terminated at n
    __m512i rec = _mm512_setzero_si512();  // the record of each lane's cell base: its block's first + local
    if (need) {
      __m512i local = _mm512_sub_epi32(ii[0], _mm512_mullo_epi32(bi[0], vB));
      local = _mm512_add_epi32(local, _mm512_mullo_epi32(_mm512_sub_epi32(ii[1], _mm512_mullo_epi32(bi[1], vB)), vrsy));
      local = _mm512_add_epi32(local, _mm512_mullo_epi32(_mm512_sub_epi32(ii[2], _mm512_mullo_epi32(bi[2], vB)), vrsz));
      if (!have_rb) {
        c_rb = _mm512_i32gather_epi32(bl, pc.rbase, 4);
        have_rb = true;
      }
      rec = _mm512_add_epi32(c_rb, local);
    }
    if (need && pc.simd) {
      // shadeSample's interpolation, shading and compositing, lane by lane the same operations
      __m512 rr[3];
      for (int a = 0; a < 3; ++a) rr[a] = _mm512_insertf32x8(_mm512_castps256_ps512(rh[a][0]), rh[a][1], 1);
      // each lane's record address, made in the vector unit: one scalar load per lane and row
      alignas(64) const char* lp[kLanes];
      const __m512i vbase = _mm512_set1_epi64(int64_t(reinterpret_cast<uintptr_t>(pc.vox32)));
      for (int h = 0; h < 2; ++h)
        _mm512_store_si512(lp + 8 * h,
                           _mm512_add_epi64(vbase, _mm512_slli_epi64(_mm512_cvtepi32_epi64(half(rec, h)), 3)));
      const size_t poff[4] = {0, 8 * size_t(pc.rsy), 8 * size_t(pc.rsz), 8 * (size_t(pc.rsz) + size_t(pc.rsy))};
      auto colourOf = [&](__m512i f, __m512 out[4]) {
        const __m512i col = _mm512_cvtepu16_epi32(_mm512_castsi512_si256(f));
        if (small_pal) {
          for (int ch = 0; ch < 4; ++ch) out[ch] = _mm512_permutexvar_ps(col, palc[ch]);
          return;
        }
        alignas(64) int32_t ci[kLanes];  // each lane's 16-byte colour, transposed
        _mm512_store_si512(ci, col);
        __m512 q[4];
        for (int l = 0; l < 4; ++l)
          q[l] = _mm512_castsi512_ps(rows4(reinterpret_cast<const char*>(pc.pal + 4 * ci[l]),
                                           reinterpret_cast<const char*>(pc.pal + 4 * ci[l + 4]),
                                           reinterpret_cast<const char*>(pc.pal + 4 * ci[l + 8]),
                                           reinterpret_cast<const char*>(pc.pal + 4 * ci[l + 12])));
        const __m512 t0 = _mm512_unpacklo_ps(q[0], q[1]), t1 = _mm512_unpackhi_ps(q[0], q[1]);
        const __m512 t2 = _mm512_unpacklo_ps(q[2], q[3]), t3 = _mm512_unpackhi_ps(q[2], q[3]);
        out[0] = _mm512_shuffle_ps(t0, t2, 0x44);
        out[1] = _mm512_shuffle_ps(t0, t2, 0xEE);
        out[2] = _mm512_shuffle_ps(t1, t3, 0x44);
        out[3] = _mm512_shuffle_ps(t1, t3, 0xEE);
      };
      // Samples on a lattice plane (a zero fraction along an axis in every lane that shades, as on
      // every sample of an axis-aligned view at a whole-voxel step) weigh the corners beyond the
      // plane by zero: lerp(lo, hi, 0) is lo, so those corners are neither read nor interpolated
      // and the result is the same (tested).
      const bool on_x = !(need & _mm512_cmpneq_ps_mask(rr[0], zf)), on_y = !(need & _mm512_cmpneq_ps_mask(rr[1], zf)),
                 on_z = !(need & _mm512_cmpneq_ps_mask(rr[2], zf));
      __m512 xl[4][7];
      for (int p = 0; p < 4; ++p) {  // corner pairs q0, q2 (+y), q4 (+z), q6 (+y+z), each with its +x neighbour
        if ((on_y && (p & 1)) || (on_z && (p & 2))) continue;
        __m512i y[4];  // lanes l, l + 4, l + 8, l + 12 in the four 128-bit parts
        for (int l = 0; l < 4; ++l)
          y[l] = rows4(lp[l] + poff[p], lp[l + 4] + poff[p], lp[l + 8] + poff[p], lp[l + 12] + poff[p]);
        const __m512i a01 = _mm512_unpacklo_epi16(y[0], y[1]), b01 = _mm512_unpackhi_epi16(y[0], y[1]);
        const __m512i a23 = _mm512_unpacklo_epi16(y[2], y[3]), b23 = _mm512_unpackhi_epi16(y[2], y[3]);
        // [corner k][0: colour | n0, 1: n1 | n2]: 16 lanes of 16 bits per 256-bit half
        const __m512i fields[2][2] = {{_mm512_permutexvar_epi64(qorder, _mm512_unpacklo_epi32(a01, a23)),
                                       _mm512_permutexvar_epi64(qorder, _mm512_unpackhi_epi32(a01, a23))},
                                      {_mm512_permutexvar_epi64(qorder, _mm512_unpacklo_epi32(b01, b23)),
                                       _mm512_permutexvar_epi64(qorder, _mm512_unpackhi_epi32(b01, b23))}};
        __m512 cv[2][7];
        for (int k = 0; k < (on_x ? 1 : 2); ++k) {
          colourOf(fields[k][0], cv[k]);
          cv[k][4] = _mm512_cvtepi32_ps(_mm512_cvtepi16_epi32(_mm512_extracti64x4_epi64(fields[k][0], 1)));
          cv[k][5] = _mm512_cvtepi32_ps(_mm512_cvtepi16_epi32(_mm512_castsi512_si256(fields[k][1])));
          cv[k][6] = _mm512_cvtepi32_ps(_mm512_cvtepi16_epi32(_mm512_extracti64x4_epi64(fields[k][1], 1)));
        }
        for (int ch = 0; ch < 7; ++ch) xl[p][ch] = on_x ? cv[0][ch] : lerp16(cv[0][ch], cv[1][ch], rr[0]);
      }
      __m512 res[7];
      for (int ch = 0; ch < 7; ++ch) {
        const __m512 lo = on_y ? xl[0][ch] : lerp16(xl[0][ch], xl[1][ch], rr[1]);
        res[ch] = on_z ? lo : lerp16(lo, on_y ? xl[2][ch] : lerp16(xl[2][ch], xl[3][ch], rr[1]), rr[2]);
      }
      const __m512 nn = _mm512_add_ps(_mm512_add_ps(_mm512_mul_ps(res[4], res[4]), _mm512_mul_ps(res[5], res[5])),
                                      _mm512_mul_ps(res[6], res[6]));
      const __m512 dotl = _mm512_add_ps(_mm512_add_ps(_mm512_mul_ps(res[4], vl[0]), _mm512_mul_ps(res[5], vl[1])),
                                        _mm512_mul_ps(res[6], vl[2]));
      const __m512 ct = _mm512_div_ps(_mm512_and_ps(dotl, absmask), _mm512_sqrt_ps(nn));
      const __mmask16 nnpos = _mm512_cmp_ps_mask(nn, zf, _CMP_GT_OQ);
      for (int h = 0; h < 2; ++h) {
        const __m512d a = _mm512_max_pd(zd, _mm512_min_pd(oned, halfPd(res[3], h)));
        const __m512d ctd = halfPd(ct, h);
        const __m512d ca = _mm512_max_pd(_mm512_sub_pd(_mm512_mul_pd(_mm512_mul_pd(twod, ctd), ctd), oned), zd);
        __m512d sp = oned, b = ca;
        for (int e = pc.n_int; e > 0; e >>= 1) {
          if (e & 1) sp = _mm512_mul_pd(sp, b);
          b = _mm512_mul_pd(b, b);
        }
        __m512d sh =
            _mm512_add_pd(vamb, _mm512_mul_pd(vIp, _mm512_add_pd(_mm512_mul_pd(vkd, ctd), _mm512_mul_pd(vks, sp))));
        sh = _mm512_max_pd(zd, _mm512_min_pd(oned, sh));
        sh = _mm512_mask_blend_pd(__mmask8(nnpos >> (8 * h)), vflat, sh);
        if (pc.cue) sh = _mm512_mul_pd(sh, _mm512_max_pd(_mm512_sub_pd(oned, _mm512_div_pd(th[h], vZ)), zd));
        const __mmask8 valid = __mmask8(need >> (8 * h)) & _mm512_cmp_pd_mask(a, zd, _CMP_GT_OQ);
        const __m512d w = _mm512_mul_pd(_mm512_mul_pd(vo[h], a), sh);
        for (int c = 0; c < 3; ++c)
          vC[c][h] = _mm512_mask_add_pd(vC[c][h], valid, vC[c][h], _mm512_mul_pd(w, halfPd(res[c], h)));
        vo[h] = _mm512_mask_mul_pd(vo[h], valid, vo[h], _mm512_sub_pd(oned, a));
        vshaded[h] = _mm512_mask_add_epi64(vshaded[h], valid, vshaded[h], one64);
        if (pc.eps > 0) tbits |= int(valid & _mm512_cmp_pd_mask(vo[h], veps, _CMP_LT_OQ)) << (8 * h);
      }
      for (int tb = tbits; tb; tb &= tb - 1)
        if (int64_t(n) + 1 < a_K[__builtin_ctz(unsigned(tb))]) ++terminated;
    } else if (need) {
      _mm512_store_si512(s_rec, rec);
      for (int a = 0; a < 3; ++a) {
        _mm256_store_ps(s_rr[a], rh[a][0]);
        _mm256_store_ps(s_rr[a] + 8, rh[a][1]);
      }
      for (unsigned bits = need; bits; bits &= bits - 1) {
        const int l = __builtin_ctz(bits);
        const float rrl[3] = {s_rr[0][l], s_rr[1][l], s_rr[2][l]};
        if (shade(shade_ctx, R[l], int64_t(n), int64_t(s_rec[l]), rrl)) tbits |= 1 << l;
      }
    }
    if (tbits) nw = _mm512_mask_blend_epi32(__mmask16(tbits), nw, vdone);
    vnext = nw;
    if (_mm512_cmpeq_epi32_mask(nw, n1)) ++n;
    else n = _mm512_reduce_min_epi32(nw);
  }
  alignas(64) int32_t ce[kLanes], cj[kLanes], cs[kLanes];
  alignas(64) int64_t csh[kLanes];
  for (int h = 0; h < 2; ++h) _mm512_store_si512(csh + 8 * h, vshaded[h]);
  if (pc.simd) {
    for (int h = 0; h < 2; ++h) {
      _mm512_store_pd(a_o + 8 * h, vo[h]);
      for (int c = 0; c < 3; ++c) _mm512_store_pd(a_C[c] + 8 * h, vC[c][h]);
    }
    for (int l = 0; l < nl; ++l) {
      R[l].o = a_o[l];
      R[l].C0 = a_C[0][l];
      R[l].C1 = a_C[1][l];
      R[l].C2 = a_C[2][l];
      R[l].n_shaded += uint64_t(csh[l]);
    }
  }
  _mm512_store_si512(ce, veval);
  _mm512_store_si512(cj, vjumps);
  _mm512_store_si512(cs, vskip);
  for (int l = 0; l < nl; ++l) {
    R[l].n_eval += uint64_t(ce[l]);
    R[l].n_jumps += uint64_t(cj[l]);
    R[l].n_skip += uint64_t(cs[l]);
  }
}

}  // namespace voxlab::volren::fast_internal
#endif
