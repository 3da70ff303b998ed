// Phase 2 of voxeliseMesh: the voxels that need a distance (eq. 5.4).
//
// A voxel is "full" when its 27 neighbours (itself included; voxels outside the grid count as
// exterior, -1) all have the same non-zero state; it needs its distance unless it is on the
// surface or it and its 6 neighbours are all full (neighbours outside the grid count as full).
// The 27-neighbour sums are separable (x, then y, then z); they are streamed slab by slab over
// chunks of z with halos, so nothing but the state field is ever held as a whole volume.
#include <tbb/enumerable_thread_specific.h>
#include <tbb/parallel_for.h>

#include <algorithm>

#include "voxelise/voxelise_internal.h"

namespace voxlab::voxelise::voxelise_internal {
namespace {

constexpr int64_t kZ = 8;  // slabs per task

/// One task's slabs: x sums of one slab (A), x+y sums of the task's slabs and halo (B), the
/// full flags (F) and one row's needs (N).
struct Slabs {
  std::vector<int8_t> A, B;
  std::vector<uint8_t> F, N;
};

/// The band of the z slabs [k0, k1) of one task, from its state slabs and their halos.
class BandTask {
 public:
  BandTask(const int8_t* S, const Grid& g, int64_t task)
      : S_(S),
        g_(g),
        k0_(task * kZ),
        k1_(std::min(g.nz, k0_ + kZ)),
        kb0_(std::max<int64_t>(0, k0_ - 2)),
        kb1_(std::min(g.nz, k1_ + 2)),
        kf0_(std::max<int64_t>(0, k0_ - 1)),
        kf1_(std::min(g.nz, k1_ + 1)) {}

  void run(Slabs& sl, const std::vector<int8_t>& m3, const std::vector<int8_t>& m9, const std::vector<uint8_t>& ones,
           std::vector<uint32_t>& out) const {
    const size_t NX = size_t(g_.nx), SL = size_t(g_.nx * g_.ny);
    sl.A.resize(SL);
    sl.B.resize(SL * size_t(kb1_ - kb0_));
    sl.F.resize(SL * size_t(kf1_ - kf0_));
    sl.N.resize(NX);
    for (int64_t k = kb0_; k < kb1_; ++k) xySums(k, sl, m3);
    for (int64_t k = kf0_; k < kf1_; ++k) fullFlags(k, sl, m9);
    for (int64_t k = k0_; k < k1_; ++k) needed(k, sl, ones, out);
  }

 private:
  /// Slab k's sums over x (exterior beyond the ends), then y, into B.
  void xySums(int64_t k, Slabs& sl, const std::vector<int8_t>& m3) const {
    // Local copies: byte stores may alias anything reached by reference.
    const size_t NX = size_t(g_.nx), SL = size_t(g_.nx * g_.ny);
    const int64_t ny = g_.ny;
    int8_t* const a = sl.A.data();
    for (int64_t j = 0; j < ny; ++j) {
      const int8_t* __restrict s = &S_[g_.lin(0, j, k)];
      int8_t* __restrict ar = a + size_t(j) * NX;
      if (NX == 1) {
        ar[0] = int8_t(s[0] - 2);
        continue;
      }
      ar[0] = int8_t(s[0] + s[1] - 1);
      for (size_t i = 1; i + 1 < NX; ++i) ar[i] = int8_t(s[i - 1] + s[i] + s[i + 1]);
      ar[NX - 1] = int8_t(s[NX - 2] + s[NX - 1] - 1);
    }
    int8_t* bs = sl.B.data() + SL * size_t(k - kb0_);
    for (int64_t j = 0; j < ny; ++j) {
      const int8_t* __restrict r0 = j > 0 ? a + size_t(j - 1) * NX : m3.data();
      const int8_t* __restrict r1 = a + size_t(j) * NX;
      const int8_t* __restrict r2 = j + 1 < ny ? a + size_t(j + 1) * NX : m3.data();
      int8_t* __restrict br = bs + size_t(j) * NX;
      for (size_t i = 0; i < NX; ++i) br[i] = int8_t(r0[i] + r1[i] + r2[i]);
    }
  }

  /// Slab k's z sums: full where the 27-sum is ±27.
  void fullFlags(int64_t k, Slabs& sl, const std::vector<int8_t>& m9) const {
    const size_t SL = size_t(g_.nx * g_.ny);
    const int8_t* __restrict b1 = sl.B.data() + SL * size_t(k - kb0_);
    const int8_t* __restrict b0 = k > 0 ? b1 - SL : m9.data();
    const int8_t* __restrict b2 = k + 1 < g_.nz ? b1 + SL : m9.data();
    uint8_t* __restrict f = sl.F.data() + SL * size_t(k - kf0_);
    for (size_t v = 0; v < SL; ++v) {
      const int8_t t = int8_t(b0[v] + b1[v] + b2[v]);
      f[v] = uint8_t((t == 27) | (t == -27));
    }
  }

  /// Slab k's voxels that need a distance: not on the surface and not (full here and at the 6
  /// neighbours), branch-free over a row so it vectorises; a row with none is skipped.
  void needed(int64_t k, Slabs& sl, const std::vector<uint8_t>& ones, std::vector<uint32_t>& out) const {
    const size_t NX = size_t(g_.nx), SL = size_t(g_.nx * g_.ny);
    const int64_t ny = g_.ny;
    const uint8_t* f = sl.F.data() + SL * size_t(k - kf0_);
    const uint8_t* fzm = k > 0 ? f - SL : ones.data();
    const uint8_t* fzp = k + 1 < g_.nz ? f + SL : ones.data();
    for (int64_t j = 0; j < ny; ++j) {
      const size_t r = size_t(j) * NX;
      const uint8_t* __restrict fr = f + r;
      const uint8_t* __restrict fym = j > 0 ? fr - NX : ones.data();
      const uint8_t* __restrict fyp = j + 1 < ny ? fr + NX : ones.data();
      const int8_t* __restrict s = &S_[g_.lin(0, j, k)];
      const uint32_t v0 = uint32_t(g_.lin(0, j, k));
      uint8_t* __restrict nd = sl.N.data();
      const uint8_t* __restrict fz0 = fzm + r;
      const uint8_t* __restrict fz1 = fzp + r;
      auto needAt = [&](size_t i, uint8_t fxm, uint8_t fxp) {
        const uint8_t all = fr[i] & fxm & fxp & fym[i] & fyp[i] & fz0[i] & fz1[i];
        return uint8_t((s[i] != 0) & (all ^ 1));
      };
      uint8_t anyn = 0;
      if (NX == 1) {
        nd[0] = needAt(0, 1, 1);
        anyn = nd[0];
      } else {
        nd[0] = needAt(0, 1, fr[1]);
        nd[NX - 1] = needAt(NX - 1, fr[NX - 2], 1);
        anyn = nd[0] | nd[NX - 1];
        for (size_t i = 1; i + 1 < NX; ++i) {
          const uint8_t all = fr[i] & fr[i - 1] & fr[i + 1] & fym[i] & fyp[i] & fz0[i] & fz1[i];
          const uint8_t n = uint8_t((s[i] != 0) & (all ^ 1));
          nd[i] = n;
          anyn |= n;
        }
      }
      if (!anyn) continue;
      for (size_t i = 0; i < NX; ++i)
        if (nd[i]) out.push_back(v0 + uint32_t(i));
    }
  }

  const int8_t* S_;
  const Grid& g_;
  const int64_t k0_, k1_, kb0_, kb1_, kf0_, kf1_;  ///< task slabs, B slabs (±2), full slabs (±1)
};

std::vector<uint32_t> narrowBand(const int8_t* S, const Grid& g) {
  const size_t NX = size_t(g.nx), SL = size_t(g.nx * g.ny);
  const std::vector<int8_t> m3(NX, -3);
  const std::vector<uint8_t> ones(SL, 1);
  const std::vector<int8_t> m9(SL, -9);
  const int64_t ntask = (g.nz + kZ - 1) / kZ;
  std::vector<std::vector<uint32_t>> per_task(static_cast<size_t>(ntask));
  tbb::enumerable_thread_specific<Slabs> slabs_tls;
  tbb::parallel_for(int64_t(0), ntask, [&](int64_t task) {
    BandTask(S, g, task).run(slabs_tls.local(), m3, m9, ones, per_task[size_t(task)]);
  });
  size_t total = 0;
  for (auto& p : per_task) total += p.size();
  std::vector<uint32_t> band;
  band.reserve(total);
  for (auto& p : per_task) band.insert(band.end(), p.begin(), p.end());
  return band;
}

}  // namespace

std::vector<uint32_t> bandVoxels(const int8_t* S, const Grid& g, BandMode mode) {
  if (mode != BandMode::All) return narrowBand(S, g);
  std::vector<uint32_t> band(g.nvox);
  for (size_t v = 0; v < g.nvox; ++v) band[v] = uint32_t(v);
  return band;
}

}  // namespace voxlab::voxelise::voxelise_internal
