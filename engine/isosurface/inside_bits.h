// The inside test of every grid point packed one bit per point (iso.fast's flying-edges-style
// passes): rows of x padded to whole 64-bit words, so that edge crossings are XORs of words,
// their counts popcounts, and the transverse cells of 64 cells one OR of seven XORs. Internal
// header: include it only from engine/isosurface/*.cpp.
#pragma once

#include <algorithm>
#include <cstdint>
#include <utility>
#include <vector>

#if defined(__SSE2__)
#include <emmintrin.h>
#endif

#include "core/volume.h"
#include "isosurface/cell_grid.h"
#include "isosurface/tiler_impl.h"

namespace voxlab::isosurface::detail {

/// Bits [lo, hi) of word w of a row (bit b of word w is position 64 w + b).
inline uint64_t rangeMask(int64_t w, int64_t lo, int64_t hi) {
  const int64_t l = std::max<int64_t>(lo - 64 * w, 0), h = std::min<int64_t>(hi - 64 * w, 64);
  if (l >= h) return 0;
  const uint64_t below_h = h == 64 ? ~uint64_t(0) : (uint64_t(1) << h) - 1;
  return below_h & (~uint64_t(0) << l);
}

/// Where a row of samples crosses: cells [lo, hi) hold every x crossing; first / last sample.
struct RowTrim {
  int32_t lo = 0, hi = 0;
  uint8_t first = 0, last = 0;
};

/// @brief The cells of a cell row that can be transverse (the row trimming of flying edges): where
/// the four sample rows around it are constant and equal (same first or last value, no x crossing
/// yet) the cells are skipped unexamined.
inline std::pair<int64_t, int64_t> cellRange(const RowTrim* const r[4], int64_t cx) {
  bool first_eq = true, last_eq = true;
  int64_t lo = cx, hi = 0;
  for (int q = 0; q < 4; ++q) {
    first_eq &= r[q]->first == r[0]->first;
    last_eq &= r[q]->last == r[0]->last;
    lo = std::min<int64_t>(lo, r[q]->lo);
    hi = std::max<int64_t>(hi, r[q]->hi);
  }
  return {first_eq ? lo : 0, last_eq ? hi : cx};
}

namespace inside_internal {

#if defined(__SSE2__)
/// Inside bits of 16 samples (bit n for sample n); v >= t with the ordered compare (NaN outside).
inline uint32_t mask16(const float* s, float t) {
  const __m128 tv = _mm_set1_ps(t);
  uint32_t m = 0;
  for (int q = 0; q < 4; ++q) m |= uint32_t(_mm_movemask_ps(_mm_cmpge_ps(_mm_loadu_ps(s + 4 * q), tv))) << (4 * q);
  return m;
}
inline uint32_t below16(__m128i lo8, __m128i hi8, __m128i t) {  // 16-bit lanes, signed
  return uint32_t(_mm_movemask_epi8(_mm_packs_epi16(_mm_cmplt_epi16(lo8, t), _mm_cmplt_epi16(hi8, t))));
}
inline uint32_t mask16(const int16_t* s, int16_t t) {
  const __m128i a = _mm_loadu_si128(reinterpret_cast<const __m128i*>(s));
  const __m128i b = _mm_loadu_si128(reinterpret_cast<const __m128i*>(s + 8));
  return ~below16(a, b, _mm_set1_epi16(t)) & 0xffffu;
}
inline uint32_t mask16(const uint16_t* s, uint16_t t) {  // unsigned order by flipping the sign bit
  const __m128i bias = _mm_set1_epi16(int16_t(0x8000));
  const __m128i a = _mm_xor_si128(_mm_loadu_si128(reinterpret_cast<const __m128i*>(s)), bias);
  const __m128i b = _mm_xor_si128(_mm_loadu_si128(reinterpret_cast<const __m128i*>(s + 8)), bias);
  return ~below16(a, b, _mm_xor_si128(_mm_set1_epi16(int16_t(t)), bias)) & 0xffffu;
}
inline uint32_t mask16(const uint8_t* s, uint8_t t) {
  const __m128i bias = _mm_set1_epi8(char(0x80));
  const __m128i a = _mm_xor_si128(_mm_loadu_si128(reinterpret_cast<const __m128i*>(s)), bias);
  const __m128i tv = _mm_xor_si128(_mm_set1_epi8(char(t)), bias);
  return ~uint32_t(_mm_movemask_epi8(_mm_cmplt_epi8(a, tv))) & 0xffffu;
}
#else
template <class T>
uint32_t mask16(const T* s, T t) {
  uint32_t m = 0;
  for (int n = 0; n < 16; ++n) m |= uint32_t(s[n] >= t) << n;
  return m;
}
#endif

/// Set bits of a word. Without -mpopcnt (the build targets baseline x86-64) GCC calls a library
/// function for __builtin_popcountll; the inline SWAR count costs a dozen instructions.
inline uint32_t popcount(uint64_t x) {
#if defined(__POPCNT__)
  return uint32_t(__builtin_popcountll(x));
#else
  x = x - ((x >> 1) & 0x5555555555555555ull);
  x = (x & 0x3333333333333333ull) + ((x >> 2) & 0x3333333333333333ull);
  x = (x + (x >> 4)) & 0x0f0f0f0f0f0f0f0full;
  return uint32_t((x * 0x0101010101010101ull) >> 56);
#endif
}

/// ORs the low 16 bits of m into row at bit position pos.
inline void orBits(uint64_t* row, int64_t pos, uint64_t m) {
  const int s = int(pos & 63);
  row[pos >> 6] |= m << s;
  if (s > 48) row[(pos >> 6) + 1] |= m >> (64 - s);
}

}  // namespace inside_internal

/// One bit per grid point of a CellGrid: set iff the point is inside (value >= tau); the virtual
/// shell is outside. Also each row's trim (RowTrim).
class InsideBits {
 public:
  explicit InsideBits(const CellGrid& g)
      : gx_(g.gx),
        gy_(g.gy),
        gz_(g.gz),
        pad_(g.pad),
        w_((g.gx + 63) / 64),
        bits_(size_t(w_ * g.gy * g.gz)),
        trim_(size_t(g.gy * g.gz)) {}

  const uint64_t* row(int64_t j, int64_t k) const { return bits_.data() + size_t((k * gy_ + j) * w_); }
  int64_t words() const { return w_; }
  const RowTrim& trim(int64_t j, int64_t k) const { return trim_[size_t(k * gy_ + j)]; }
  uint64_t bytes() const { return bits_.size() * sizeof(uint64_t) + trim_.size() * sizeof(RowTrim); }

  /// Word w of row `a` shifted down by one: bit b is the point at position 64 w + b + 1.
  uint64_t next(const uint64_t* a, int64_t w) const { return (a[w] >> 1) | (w + 1 < w_ ? a[w + 1] << 63 : 0); }

  /// @brief Sets the bits and trims of grid plane k from the samples; nx[row] receives each row's
  /// number of crossed x edges. Rows j with !need(j) are left outside (all bits 0), unread.
  template <class T, class Need>
  void classify(const Volume<T>& vol, const InsideTest<T>& in, int64_t k, uint32_t* nx, Need&& need) {
    for (int64_t j = 0; j < gy_; ++j) {
      uint64_t* a = bits_.data() + size_t((k * gy_ + j) * w_);
      std::fill(a, a + w_, uint64_t(0));
      const int64_t vj = j - pad_, vk = k - pad_;
      if (vj >= 0 && vk >= 0 && vj < vol.ny() && vk < vol.nz() && need(j))
        classifyRow(&vol.at(0, vj, vk), vol.nx(), in, a);
      RowTrim& t = trim_[size_t(k * gy_ + j)];
      t = {int32_t(gx_ - 1), 0, uint8_t(a[0] & 1), uint8_t((a[(gx_ - 1) >> 6] >> ((gx_ - 1) & 63)) & 1)};
      uint32_t n = 0;
      for (int64_t w = 0; w < w_; ++w) {
        const uint64_t x = (a[w] ^ next(a, w)) & rangeMask(w, 0, gx_ - 1);
        if (!x) continue;
        if (n == 0) t.lo = int32_t(64 * w + __builtin_ctzll(x));
        t.hi = int32_t(64 * w + 63 - __builtin_clzll(x) + 1);
        n += inside_internal::popcount(x);
      }
      nx[k * gy_ + j] = n;
    }
  }

  /// Crossed y edges between rows (j, k) and (j+1, k).
  uint32_t crossingsY(int64_t j, int64_t k) const { return crossings(row(j, k), row(j + 1, k)); }
  /// Crossed z edges between rows (j, k) and (j, k+1).
  uint32_t crossingsZ(int64_t j, int64_t k) const { return crossings(row(j, k), row(j, k + 1)); }

 private:
  template <class T>
  void classifyRow(const T* src, int64_t n, const InsideTest<T>& in, uint64_t* a) const {
    if (in.none_in) return;
    int64_t i = 0;
    if (in.all_in) {
      for (; i < n; ++i) a[(pad_ + i) >> 6] |= uint64_t(1) << ((pad_ + i) & 63);
      return;
    }
    for (; i + 16 <= n; i += 16) inside_internal::orBits(a, pad_ + i, inside_internal::mask16(src + i, in.t));
    for (; i < n; ++i)
      if (src[i] >= in.t) a[(pad_ + i) >> 6] |= uint64_t(1) << ((pad_ + i) & 63);
  }

  uint32_t crossings(const uint64_t* a, const uint64_t* b) const {
    uint32_t n = 0;
    for (int64_t w = 0; w < w_; ++w)
      if (const uint64_t x = a[w] ^ b[w]) n += inside_internal::popcount(x);  // bits past gx are 0 in both
    return n;
  }

  int64_t gx_, gy_, gz_, pad_, w_;
  std::vector<uint64_t> bits_;
  std::vector<RowTrim> trim_;
};

/// The eight corner bits of 64 cells of a cell row: a, b, c, d the sample rows (j, k), (j+1, k),
/// (j, k+1), (j+1, k+1) at each cell's corner x, and a1 ... d1 at x + 1.
struct CellWords {
  uint64_t a, a1, b, b1, c, c1, d, d1;
  uint64_t transverse() const { return (a ^ a1) | (a ^ b) | (a ^ b1) | (a ^ c) | (a ^ c1) | (a ^ d) | (a ^ d1); }
  /// The marching-cubes case of cell s of the word (bit n = corner n, kMcVertexOffset).
  unsigned caseAt(int s) const {
    return unsigned((a >> s) & 1) | unsigned((a1 >> s) & 1) << 1 | unsigned((b >> s) & 1) << 2 |
           unsigned((b1 >> s) & 1) << 3 | unsigned((c >> s) & 1) << 4 | unsigned((c1 >> s) & 1) << 5 |
           unsigned((d >> s) & 1) << 6 | unsigned((d1 >> s) & 1) << 7;
  }
};

/// The four sample rows around cell row (j, k).
class CellRow {
 public:
  CellRow(const InsideBits& bits, int64_t j, int64_t k)
      : bits_(bits), a_(bits.row(j, k)), b_(bits.row(j + 1, k)), c_(bits.row(j, k + 1)), d_(bits.row(j + 1, k + 1)) {}
  CellWords words(int64_t w) const {
    return {a_[w], bits_.next(a_, w), b_[w], bits_.next(b_, w), c_[w], bits_.next(c_, w), d_[w], bits_.next(d_, w)};
  }

 private:
  const InsideBits& bits_;
  const uint64_t *a_, *b_, *c_, *d_;
};

}  // namespace voxlab::isosurface::detail
