#include "isosurface/cell_index.h"

#include <tbb/parallel_for.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <type_traits>

#include "core/error.h"
#include "isosurface/tiler_impl.h"

namespace voxlab::isosurface {

int CellIndex::row(double mn) const {
  if (std::isinf(mn)) return 0;
  if (full_) return 1 + int(mn - alpha_);
  return 1 + std::clamp(int(std::floor((mn - alpha_) * gamma_)), 0, n_ - 1);
}

int CellIndex::col(double mx) const {
  if (full_) return int(mx - alpha_);
  return std::clamp(int(std::floor((mx - alpha_) * gamma_)), 0, n_ - 1);
}

template <class T>
struct IndexImpl {
  static void build(CellIndex& x, const Volume<T>& vol, bool shell, int n) {
    if (n < 1) throw InputError("index: the number of buckets must be >= 1");
    x.grid_ = CellGrid::of(vol, shell);
    x.type_ = Volume<T>::type();
    const CellGrid& g = x.grid_;
    if (g.empty()) return;
    if (g.numCells() >= uint64_t(std::numeric_limits<uint32_t>::max()))
      throw InputError("index: too many cells for 32-bit cell numbers");
    const auto [lo, hi] = rangeOf(AnyVolume(vol));
    x.alpha_ = lo;
    const bool integer = std::is_integral_v<T>;
    if (integer && hi - lo + 1 <= double(n)) {
      x.full_ = true;
      x.n_ = int(hi - lo + 1);
      x.gamma_ = 1;
    } else {
      x.full_ = false;
      x.n_ = n;
      x.gamma_ = hi > lo ? double(n) / (hi - lo) : 1.0;
    }
    const int64_t cx = g.cx(), cy = g.cy(), cz = g.cz(), pad = g.pad;
    const size_t nb = size_t(x.n_ + 1) * size_t(x.n_);
    // Bucket of every cell (-1: constant, never transverse), slab-parallel.
    std::vector<int32_t> bucket(size_t(g.numCells()));
    tbb::parallel_for(tbb::blocked_range<int64_t>(0, cz), [&](const tbb::blocked_range<int64_t>& r) {
      for (int64_t ck = r.begin(); ck != r.end(); ++ck)
        for (int64_t cj = 0; cj < cy; ++cj)
          for (int64_t ci = 0; ci < cx; ++ci) {
            double mn = std::numeric_limits<double>::infinity(), mx = -mn;
            bool sh = false;
            for (int c = 0; c < 8; ++c) {
              const int64_t i = ci + (c & 1) - pad, j = cj + ((c >> 1) & 1) - pad, k = ck + ((c >> 2) & 1) - pad;
              if (i < 0 || j < 0 || k < 0 || i >= vol.nx() || j >= vol.ny() || k >= vol.nz()) {
                sh = true;
                continue;
              }
              const double v = double(vol.at(i, j, k));
              mn = std::min(mn, v);
              mx = std::max(mx, v);
            }
            if (sh) mn = -std::numeric_limits<double>::infinity();
            const size_t id = size_t((ck * cy + cj) * cx + ci);
            bucket[id] = (!sh && mn == mx) ? -1 : int32_t(x.row(mn) * x.n_ + x.col(mx));
          }
    });
    x.offsets_.assign(nb + 1, 0);
    for (int32_t b : bucket)
      if (b >= 0) ++x.offsets_[size_t(b) + 1];
    for (size_t b = 0; b < nb; ++b) x.offsets_[b + 1] += x.offsets_[b];
    x.cells_.resize(x.offsets_[nb]);
    std::vector<uint32_t> fill(x.offsets_.begin(), x.offsets_.end() - 1);
    for (size_t id = 0; id < bucket.size(); ++id)
      if (bucket[id] >= 0) x.cells_[fill[size_t(bucket[id])]++] = uint32_t(id);
  }
};

CellIndex CellIndex::build(const AnyVolume& vol, bool shell, int n) {
  CellIndex x;
  std::visit([&](const auto& v) { IndexImpl<typename std::decay_t<decltype(v)>::value_type>::build(x, v, shell, n); },
             vol);
  return x;
}

void CellIndex::candidates(double tau, CellMask& mask, IndexQueryStats* stats) const {
  IndexQueryStats st;
  st.mask_bytes = mask.bytes();
  if (n_ > 0 && !cells_.empty()) {
    int row_max, col_min;
    if (full_) {
      const double t = std::ceil(tau) - alpha_;
      row_max = int(std::clamp(t, 0.0, double(n_)));
      col_min = int(std::clamp(t, 0.0, double(n_)));  // col_min == n_: no column qualifies
    } else {
      const double P = std::floor((tau - alpha_) * gamma_);
      row_max = int(std::clamp(1 + P, 0.0, double(n_)));
      col_min = int(std::clamp(P, 0.0, double(n_ - 1)));
      if (P > double(n_)) col_min = n_;  // above the data: nothing
    }
    // Cell numbers are 32-bit, so n / cx is one multiply-high by a 64-bit reciprocal (exact for
    // every 32-bit n, Lemire et al. 2019), not a division per candidate cell.
    // (cx = 1 has no 64-bit reciprocal: there the row is the cell number.)
    const uint64_t cx = uint64_t(grid_.cx()), inv_cx = cx > 1 ? ~uint64_t(0) / cx + 1 : 0;
    for (int p = 0; p <= row_max; ++p) {
      for (int q = col_min; q < n_; ++q) {
        const size_t b = size_t(p) * size_t(n_) + size_t(q);
        const uint32_t s = offsets_[b], e = offsets_[b + 1];
        if (s == e) continue;
        ++st.buckets_visited;
        st.candidate_cells += e - s;
        for (uint32_t c = s; c < e; ++c) {
          const uint64_t id = cells_[c], row = cx > 1 ? uint64_t((__uint128_t(inv_cx) * id) >> 64) : id;
          mask.setInRow(int64_t(row), int64_t(id - row * cx));
        }
      }
    }
  }
  if (stats) *stats = st;
}

Mesh extractIndexed(const CellIndex& index, const AnyVolume& vol, double tau, const McOptions& opt, McStats* stats,
                    IndexQueryStats* qstats) {
  IndexQueryStats qs;
  Mesh m = detail::extractMasked(vol, tau, opt, stats, "index", &index.grid(), index.type(), /*superset=*/true,
                                 [&](const auto&, CellMask& mask) { index.candidates(tau, mask, &qs); });
  if (qstats) *qstats = qs;
  return m;
}

}  // namespace voxlab::isosurface
