// iso.fast's cell passes in AVX-512 (see fast_cells.h): the 64 cases of a word in a few vector
// instructions instead of eight shifts and masks per cell, and a table cell's triangles as one
// permute of the running counters and one masked store instead of a store per corner. Chosen at
// run time (fast.cpp, cpuHasAvx512Gfni()); the output is the scalar path's, index for index.
#include "isosurface/fast_cells.h"

#if VOXLAB_FAST_CELL_SIMD
#include <immintrin.h>

namespace voxlab::isosurface::fast_internal {

namespace {

/// The byte permute before the bit transpose: qword B of the result holds byte B of the eight
/// words, word n at byte 7 - n (the order gf2p8affine reads a matrix's rows in). Constant
/// initialised: no code of this file runs before the CPU check.
struct TransposeIndex {
  uint8_t b[64];
  constexpr TransposeIndex() : b() {
    for (int q = 0; q < 8; ++q)
      for (int p = 0; p < 8; ++p) b[q * 8 + p] = uint8_t((7 - p) * 8 + q);
  }
};
alignas(64) constexpr TransposeIndex kTranspose;

/// The planned table when no case is planned (constant initialised too).
constexpr uint8_t kNonePlanned[256] = {};

/// Word w of row a shifted down by one (InsideBits::next).
inline uint64_t nextWord(const uint64_t* a, int64_t w, int64_t words) {
  return (a[w] >> 1) | (w + 1 < words ? a[w + 1] << 63 : 0);
}

/// The eight corner words of word w (CellWords' order: each row, then the row shifted by one).
inline void cornerWords(const CellRowBits& r, int64_t w, uint64_t* v) {
  for (int q = 0; q < 4; ++q) {
    v[2 * q] = r.row[q][w];
    v[2 * q + 1] = nextWord(r.row[q], w, r.words);
  }
}

inline uint64_t transverse(const uint64_t* v) {
  uint64_t t = 0;
  for (int n = 1; n < 8; ++n) t |= v[0] ^ v[n];
  return t;
}

/// Bits lo - 64 w .. hi - 64 w - 1 of word w (inside_bits.h's rangeMask).
inline uint64_t span(int64_t w, int64_t lo, int64_t hi) {
  const int64_t l = lo - 64 * w > 0 ? lo - 64 * w : 0, h = hi - 64 * w < 64 ? hi - 64 * w : 64;
  if (l >= h) return 0;
  const uint64_t below_h = h == 64 ? ~uint64_t(0) : (uint64_t(1) << h) - 1;
  return below_h & (~uint64_t(0) << l);
}

/// The corner words of word w (into v) and its transverse cells among from <= i < i1.
inline uint64_t transverseIn(const CellRowBits& r, int64_t w, int64_t from, int64_t i1, uint64_t* v) {
  cornerWords(r, w, v);
  return transverse(v) & span(w, from, i1);
}

/// Byte s = case of cell s. Byte t of the identity-like operand has bit t set, so the affine
/// product's byte t gathers bit t of the eight rows: the transpose of each 8 x 8 block.
inline __m512i casesOf(const uint64_t* v) {
  const __m512i rows = _mm512_permutexvar_epi8(_mm512_load_si512(kTranspose.b), _mm512_loadu_si512(v));
  return _mm512_gf2p8affine_epi64_epi8(_mm512_set1_epi64(int64_t(0x8040201008040201)), rows, 0);
}

/// A byte table of 256 entries looked up for 64 indices (two 128-entry permutes, chosen by bit 7).
struct ByteTable {
  __m512i q[4];
  explicit ByteTable(const uint8_t* t) {
    for (int n = 0; n < 4; ++n) q[n] = _mm512_loadu_si512(t + 64 * n);
  }
  __m512i operator()(__m512i x) const {
    const __m512i lo = _mm512_permutex2var_epi8(q[0], x, q[1]), hi = _mm512_permutex2var_epi8(q[2], x, q[3]);
    return _mm512_mask_blend_epi8(_mm512_movepi8_mask(x), lo, hi);
  }
};

}  // namespace

void cellCasesAvx512(const CellRowBits& r, int64_t w, uint8_t* cases64) {
  uint64_t v[8];
  cornerWords(r, w, v);
  _mm512_storeu_si512(cases64, casesOf(v));
}

int64_t tileRowAvx512(const CellRowBits& r, int64_t from, int64_t i1, const CellTables& t, uint32_t* cnt,
                      uint32_t** tri) {
  if (from >= i1) return i1;
  __m256i c = _mm256_loadu_si256(reinterpret_cast<const __m256i*>(cnt));
  uint32_t* out = *tri;
  const __m512i seven = _mm512_set1_epi32(7);
  int64_t stop = i1;
  for (int64_t w = from >> 6; w <= (i1 - 1) >> 6 && stop == i1; ++w) {
    uint64_t v[8];
    uint64_t m = transverseIn(r, w, from, i1, v);
    if (!m) continue;
    alignas(64) uint8_t cs[64];
    _mm512_store_si512(cs, casesOf(v));
    for (; m; m &= m - 1) {
      const int s = __builtin_ctzll(m);
      const unsigned k = cs[s];
      if (t.planned && t.planned[k]) {
        stop = 64 * w + s;
        break;
      }
      const __m512i ref = _mm512_cvtepu8_epi32(_mm_loadu_si128(reinterpret_cast<const __m128i*>(t.corner[k])));
      const __m512i ids = _mm512_add_epi32(
          _mm512_permutexvar_epi32(_mm512_and_si512(ref, seven), _mm512_zextsi256_si512(c)), _mm512_srli_epi32(ref, 3));
      const unsigned n = 3u * t.ntri[k];
      _mm512_mask_storeu_epi32(out, __mmask16((1u << n) - 1), ids);
      out += n;
      c = _mm256_add_epi32(c, _mm256_loadu_si256(reinterpret_cast<const __m256i*>(t.inc[k])));
    }
  }
  _mm256_storeu_si256(reinterpret_cast<__m256i*>(cnt), c);
  *tri = out;
  return stop;
}

int64_t countRowAvx512(const CellRowBits& r, int64_t from, int64_t i1, const CellTables& t, uint64_t* cells,
                       uint64_t* ntri) {
  if (from >= i1) return i1;
  const ByteTable tris(t.ntri);
  const ByteTable planned(t.planned ? t.planned : kNonePlanned);
  uint64_t nc = 0, nt = 0;
  int64_t stop = i1;
  for (int64_t w = from >> 6; w <= (i1 - 1) >> 6 && stop == i1; ++w) {
    uint64_t v[8];
    uint64_t m = transverseIn(r, w, from, i1, v);
    if (!m) continue;
    const __m512i cs = casesOf(v);
    if (t.planned) {
      const __m512i p = planned(cs);
      const uint64_t hit = _mm512_test_epi8_mask(p, p) & m;
      if (hit) {
        const int s = __builtin_ctzll(hit);
        stop = 64 * w + s;
        m &= (uint64_t(1) << s) - 1;
      }
    }
    nc += uint64_t(__builtin_popcountll(m));
    const __m512i n = _mm512_maskz_mov_epi8(m, tris(cs));
    nt += uint64_t(_mm512_reduce_add_epi64(_mm512_sad_epu8(n, _mm512_setzero_si512())));
  }
  *cells += nc;
  *ntri += nt;
  return stop;
}

}  // namespace voxlab::isosurface::fast_internal
#endif
