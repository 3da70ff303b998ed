// renderFast's packet path: up to 8 rays traversed (and shaded) together in AVX2 lanes. This
// file alone is compiled with -mavx2 (-ffp-contract=off: no FMA contraction either way, see
// CMakeLists.txt) and only called when the CPU reports AVX2 (fast.cpp, cpuHasAvx2). See
// fast_internal.h for what the lanes guarantee.
#include "volren/fast_internal.h"

#if VOXLAB_FAST_PACKETS
#include <immintrin.h>

#include <limits>

namespace voxlab::volren::fast_internal {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

inline __m256 lerp8(__m256 lo, __m256 hi, __m256 t) {
  return _mm256_add_ps(_mm256_mul_ps(_mm256_sub_ps(hi, lo), t), lo);
}
/// Lanes 4h .. 4h+3 of v in double.
inline __m256d halfPd(__m256 v, int h) {
  return _mm256_cvtps_pd(h == 0 ? _mm256_castps256_ps128(v) : _mm256_extractf128_ps(v, 1));
}

/// The smallest of 8 int32 lanes.
inline int32_t hmin(__m256i v) {
  __m128i mn = _mm_min_epi32(_mm256_castsi256_si128(v), _mm256_extracti128_si256(v, 1));
  mn = _mm_min_epi32(mn, _mm_shuffle_epi32(mn, 0x4E));
  mn = _mm_min_epi32(mn, _mm_shuffle_epi32(mn, 0xB1));
  return int32_t(_mm_cvtsi128_si32(mn));
}

/// v[idx[l]] for the 8 lanes by scalar loads: the same vector as vpgatherdd, which was slower
/// on the Zen 5 host measured (results/bench/RESULTS_vr_fast.md).
template <typename T>
inline __m256i gather8(const T* v, __m256i idx) {
  alignas(32) int32_t i[8];
  _mm256_store_si256(reinterpret_cast<__m256i*>(i), idx);
  return _mm256_setr_epi32(int32_t(v[i[0]]), int32_t(v[i[1]]), int32_t(v[i[2]]), int32_t(v[i[3]]), int32_t(v[i[4]]),
                           int32_t(v[i[5]]), int32_t(v[i[6]]), int32_t(v[i[7]]));
}

}  // namespace

void marchPacketAvx2(const PacketConst& pc, FastRay* R, int nl, uint64_t& terminated, LaneShade shade,
                     void* shade_ctx) {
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
    a_t0[l] = r.t0;
    a_dt[l] = r.dt;
    a_idt[l] = r.inv_dt;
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
  const __m256i one = _mm256_set1_epi32(1), m31 = _mm256_set1_epi32(31);
  const __m256i vdone = _mm256_set1_epi32(kDone);
  __m256i veval = _mm256_setzero_si256(), vjumps = _mm256_setzero_si256(), vskip = _mm256_setzero_si256();
  alignas(32) int32_t s_rec[8];
  alignas(32) float s_rr[3][8];
  // lane shading state (simd): compositing in double as shadeSample
  alignas(32) double a_o[8], a_C[3][8];
  alignas(32) float a_l[3][8];
  alignas(32) int64_t a_K[8];
  for (int l = 0; l < kPacket; ++l) {
    const FastRay& r = R[l < nl ? l : 0];
    a_o[l] = r.o;
    a_C[0][l] = r.C0;
    a_C[1][l] = r.C1;
    a_C[2][l] = r.C2;
    a_l[0][l] = r.lx;
    a_l[1][l] = r.ly;
    a_l[2][l] = r.lz;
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
    for (size_t k = 0; k < (pc.pal_size < 8 ? pc.pal_size : size_t(8)); ++k) q[k] = pc.pal[4 * k + size_t(ch)];
    palc[ch] = _mm256_load_ps(q);
  }
  const __m256i vrsy = _mm256_set1_epi32(pc.rsy), vrsz = _mm256_set1_epi32(pc.rsz);
  const __m256 absmask = _mm256_castsi256_ps(_mm256_set1_epi32(0x7fffffff)), zf = _mm256_setzero_ps();
  const __m256d oned = _mm256_set1_pd(1.0), twod = _mm256_set1_pd(2.0);
  const __m256d vamb = _mm256_set1_pd(pc.amb), vflat = _mm256_set1_pd(pc.flat), vIp = _mm256_set1_pd(pc.Ip);
  const __m256d vkd = _mm256_set1_pd(pc.kd), vks = _mm256_set1_pd(pc.ks), veps = _mm256_set1_pd(pc.eps);
  const __m256d vZ = _mm256_set1_pd(pc.Z);
  __m256i vshaded[2] = {_mm256_setzero_si256(), _mm256_setzero_si256()};  // per half, 64-bit lanes
  const __m256i bitv = _mm256_setr_epi32(1, 2, 4, 8, 16, 32, 64, 128);
  const __m256 halff = _mm256_set1_ps(0.5f), vinvB = _mm256_set1_ps(pc.invB);
  __m256i vnext = _mm256_load_si256(reinterpret_cast<const __m256i*>(next));
  int32_t n = hmin(vnext);
  // A block spans B samples of a ray, so the lanes' blocks mostly stay from one sample to the next:
  // their distances and record offsets are looked up again only when one of them changes.
  const __m256i allones = _mm256_set1_epi32(-1);
  __m256i c_bl = allones, c_d = _mm256_setzero_si256(), c_rb = _mm256_setzero_si256();
  bool have_d = false, have_rb = false;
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
    const __m256i word = gather8(pc.occ32, _mm256_srli_epi32(base, 5));
    const __m256i occ = _mm256_and_si256(_mm256_srlv_epi32(word, _mm256_and_si256(base, m31)), one);
    __m256i jm = _mm256_setzero_si256(), d = _mm256_setzero_si256();
    __m256i bi[3];
    for (int a = 0; a < 3; ++a)  // the block of each cell: i / B (exact, see invB)
      bi[a] = _mm256_cvttps_epi32(_mm256_mul_ps(_mm256_add_ps(_mm256_cvtepi32_ps(ii[a]), halff), vinvB));
    const __m256i bl =
        _mm256_add_epi32(bi[0], _mm256_add_epi32(_mm256_mullo_epi32(bi[1], vnbx), _mm256_mullo_epi32(bi[2], vnbxy)));
    if (!_mm256_testc_si256(_mm256_cmpeq_epi32(bl, c_bl), allones)) {  // a lane entered another block
      c_bl = bl;
      have_d = have_rb = false;
    }
    if (pc.skip) {
      if (!have_d) {
        c_d = gather8(pc.dist, bl);
        have_d = true;
      }
      d = c_d;
      jm = _mm256_and_si256(at, _mm256_cmpgt_epi32(d, vmj));
    }
    const __m256i evalm = _mm256_andnot_si256(jm, at);
    const __m256i need = _mm256_and_si256(evalm, _mm256_cmpeq_epi32(occ, one));
    const __m256i n1 = _mm256_add_epi32(vn, one);
    __m256i nw = _mm256_blendv_epi8(vnext, n1, at);
    if (!_mm256_testz_si256(jm, jm)) {
      // jump targets (marchRay's arithmetic): leave the cube of blocks b - (d-1) .. b + (d-1)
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
        const __m256d m =
            _mm256_max_pd(zd, _mm256_sub_pd(_mm256_mul_pd(_mm256_sub_pd(texit, vt0[h]), vidt[h]), margin));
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
    int tbits = 0;                         // lanes terminated at n
    __m256i rec = _mm256_setzero_si256();  // the record of each lane's cell base: its block's first + local
    if (bits) {
      __m256i local = _mm256_sub_epi32(ii[0], _mm256_mullo_epi32(bi[0], vB));
      local = _mm256_add_epi32(local, _mm256_mullo_epi32(_mm256_sub_epi32(ii[1], _mm256_mullo_epi32(bi[1], vB)), vrsy));
      local = _mm256_add_epi32(local, _mm256_mullo_epi32(_mm256_sub_epi32(ii[2], _mm256_mullo_epi32(bi[2], vB)), vrsz));
      if (!have_rb) {
        c_rb = gather8(pc.rbase, bl);
        have_rb = true;
      }
      rec = _mm256_add_epi32(c_rb, local);
    }
    if (bits && pc.simd) {
      // shadeSample's interpolation, shading and compositing, lane by lane the same operations
      const __m256 rx = _mm256_set_m128(rh[0][1], rh[0][0]), ry = _mm256_set_m128(rh[1][1], rh[1][0]),
                   rz = _mm256_set_m128(rh[2][1], rh[2][0]);
      // Samples on a lattice plane (a zero fraction along an axis in every lane that shades, as on
      // every sample of an axis-aligned view at a whole-voxel step) weigh the corners beyond the
      // plane by zero: lerp(lo, hi, 0) is lo, so those corners are neither read nor interpolated
      // and the result is the same (tested).
      const bool on_x = !(bits & _mm256_movemask_ps(_mm256_cmp_ps(rx, zf, _CMP_NEQ_UQ))),
                 on_y = !(bits & _mm256_movemask_ps(_mm256_cmp_ps(ry, zf, _CMP_NEQ_UQ))),
                 on_z = !(bits & _mm256_movemask_ps(_mm256_cmp_ps(rz, zf, _CMP_NEQ_UQ)));
      // each lane's record address, made in the vector unit: one scalar load per lane and row
      alignas(32) const char* lp[8];
      const __m256i vbase = _mm256_set1_epi64x(int64_t(reinterpret_cast<uintptr_t>(pc.vox32)));
      _mm256_store_si256(
          reinterpret_cast<__m256i*>(lp),
          _mm256_add_epi64(vbase, _mm256_slli_epi64(_mm256_cvtepi32_epi64(_mm256_castsi256_si128(rec)), 3)));
      _mm256_store_si256(
          reinterpret_cast<__m256i*>(lp + 4),
          _mm256_add_epi64(vbase, _mm256_slli_epi64(_mm256_cvtepi32_epi64(_mm256_extracti128_si256(rec, 1)), 3)));
      const size_t poff[4] = {0, 8 * size_t(pc.rsy), 8 * size_t(pc.rsz), 8 * (size_t(pc.rsz) + size_t(pc.rsy))};
      // [pair p][corner k of the pair][0: colour | n0, 1: n1 | n2]: 8 lanes of 16 bits per half;
      // pairs q0, q2 (+y), q4 (+z), q6 (+y+z), each corner k = 1 the +x neighbour of k = 0
      // The 4 corner pairs of each lane: 16 bytes each (a record and its +x neighbour), loaded
      // per lane and transposed into one vector per field. Sixteen 8-lane gathers of the same
      // words made CThead's eps-0 frame 1.24x slower (results/bench/RESULTS_vr_fast.md).
      __m256i fields[4][2][2];
      for (int p = 0; p < 4; ++p) {
        if ((on_y && (p & 1)) || (on_z && (p & 2))) continue;
        __m256i y[4];  // lane l in the low half, lane l + 4 in the high half
        for (int l = 0; l < 4; ++l)
          y[l] = _mm256_loadu2_m128i(reinterpret_cast<const __m128i*>(lp[l + 4] + poff[p]),
                                     reinterpret_cast<const __m128i*>(lp[l] + poff[p]));
        const __m256i a01 = _mm256_unpacklo_epi16(y[0], y[1]), b01 = _mm256_unpackhi_epi16(y[0], y[1]);
        const __m256i a23 = _mm256_unpacklo_epi16(y[2], y[3]), b23 = _mm256_unpackhi_epi16(y[2], y[3]);
        fields[p][0][0] = _mm256_permute4x64_epi64(_mm256_unpacklo_epi32(a01, a23), 0xD8);
        fields[p][0][1] = _mm256_permute4x64_epi64(_mm256_unpackhi_epi32(a01, a23), 0xD8);
        fields[p][1][0] = _mm256_permute4x64_epi64(_mm256_unpacklo_epi32(b01, b23), 0xD8);
        fields[p][1][1] = _mm256_permute4x64_epi64(_mm256_unpackhi_epi32(b01, b23), 0xD8);
      }
      auto colourOf = [&](const __m256i& f, __m256 out[4]) {
        const __m256i col = _mm256_cvtepu16_epi32(_mm256_castsi256_si128(f));
        if (small_pal) {
          for (int ch = 0; ch < 4; ++ch) out[ch] = _mm256_permutevar8x32_ps(palc[ch], col);
        } else {  // each lane's 16-byte colour, transposed (lanes 0-3 and 4-7 in the two halves)
          alignas(32) int32_t ci[8];
          _mm256_store_si256(reinterpret_cast<__m256i*>(ci), col);
          __m256 q[4];
          for (int l = 0; l < 4; ++l) q[l] = _mm256_loadu2_m128(pc.pal + 4 * ci[l + 4], pc.pal + 4 * ci[l]);
          const __m256 t0 = _mm256_unpacklo_ps(q[0], q[1]), t1 = _mm256_unpackhi_ps(q[0], q[1]);
          const __m256 t2 = _mm256_unpacklo_ps(q[2], q[3]), t3 = _mm256_unpackhi_ps(q[2], q[3]);
          out[0] = _mm256_shuffle_ps(t0, t2, 0x44);
          out[1] = _mm256_shuffle_ps(t0, t2, 0xEE);
          out[2] = _mm256_shuffle_ps(t1, t3, 0x44);
          out[3] = _mm256_shuffle_ps(t1, t3, 0xEE);
        }
      };
      __m256 xl[4][7];
      for (int p = 0; p < 4; ++p) {
        if ((on_y && (p & 1)) || (on_z && (p & 2))) continue;
        __m256 cv[2][7];
        for (int k = 0; k < (on_x ? 1 : 2); ++k) {
          colourOf(fields[p][k][0], cv[k]);
          cv[k][4] = _mm256_cvtepi32_ps(_mm256_cvtepi16_epi32(_mm256_extracti128_si256(fields[p][k][0], 1)));
          cv[k][5] = _mm256_cvtepi32_ps(_mm256_cvtepi16_epi32(_mm256_castsi256_si128(fields[p][k][1])));
          cv[k][6] = _mm256_cvtepi32_ps(_mm256_cvtepi16_epi32(_mm256_extracti128_si256(fields[p][k][1], 1)));
        }
        for (int ch = 0; ch < 7; ++ch) xl[p][ch] = on_x ? cv[0][ch] : lerp8(cv[0][ch], cv[1][ch], rx);
      }
      __m256 res[7];
      for (int ch = 0; ch < 7; ++ch) {
        const __m256 lo = on_y ? xl[0][ch] : lerp8(xl[0][ch], xl[1][ch], ry);
        res[ch] = on_z ? lo : lerp8(lo, on_y ? xl[2][ch] : lerp8(xl[2][ch], xl[3][ch], ry), rz);
      }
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
        __m256d sh =
            _mm256_add_pd(vamb, _mm256_mul_pd(vIp, _mm256_add_pd(_mm256_mul_pd(vkd, ctd), _mm256_mul_pd(vks, sp))));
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
        vshaded[h] = _mm256_sub_epi64(vshaded[h], _mm256_castpd_si256(valid));  // valid lanes are -1
        if (pc.eps > 0)
          tbits |= _mm256_movemask_pd(_mm256_and_pd(valid, _mm256_cmp_pd(vo[h], veps, _CMP_LT_OQ))) << (4 * h);
      }
      for (int tb = tbits; tb; tb &= tb - 1)
        if (int64_t(n) + 1 < a_K[__builtin_ctz(unsigned(tb))]) ++terminated;
    } else if (bits) {
      _mm256_store_si256(reinterpret_cast<__m256i*>(s_rec), rec);
      for (int a = 0; a < 3; ++a) _mm256_store_ps(s_rr[a], _mm256_set_m128(rh[a][1], rh[a][0]));
      do {
        const int l = __builtin_ctz(unsigned(bits));
        bits &= bits - 1;
        const float rrl[3] = {s_rr[0][l], s_rr[1][l], s_rr[2][l]};
        if (shade(shade_ctx, R[l], int64_t(n), int64_t(s_rec[l]), rrl)) tbits |= 1 << l;
      } while (bits);
    }
    if (tbits)
      nw = _mm256_blendv_epi8(nw, vdone, _mm256_cmpeq_epi32(_mm256_and_si256(_mm256_set1_epi32(tbits), bitv), bitv));
    vnext = nw;
    if (_mm256_movemask_ps(_mm256_castsi256_ps(_mm256_cmpeq_epi32(nw, n1)))) ++n;
    else n = hmin(nw);
  }
  alignas(32) int32_t ce[8], cj[8], cs[8];
  alignas(32) int64_t csh[8];
  for (int h = 0; h < 2; ++h) _mm256_store_si256(reinterpret_cast<__m256i*>(csh + 4 * h), vshaded[h]);
  if (pc.simd) {
    for (int h = 0; h < 2; ++h) {
      _mm256_store_pd(a_o + 4 * h, vo[h]);
      for (int c = 0; c < 3; ++c) _mm256_store_pd(a_C[c] + 4 * h, vC[c][h]);
    }
    for (int l = 0; l < nl; ++l) {
      R[l].o = a_o[l];
      R[l].C0 = a_C[0][l];
      R[l].C1 = a_C[1][l];
      R[l].C2 = a_C[2][l];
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

}  // namespace voxlab::volren::fast_internal
#endif
