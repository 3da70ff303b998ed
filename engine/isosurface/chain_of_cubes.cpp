#include "isosurface/chain_of_cubes.h"

#include <algorithm>
#include <cmath>

#include "core/error.h"
#include "isosurface/mc_subcases.h"
#include "isosurface/tiler_impl.h"

namespace voxlab::isosurface {

namespace {

/// Face f of a cell: the neighbour offset and whether the face is transverse in case c.
constexpr int kFaceStep[6][3] = {{-1, 0, 0}, {1, 0, 0}, {0, -1, 0}, {0, 1, 0}, {0, 0, -1}, {0, 0, 1}};

std::array<uint8_t, 256> transverseFaces() {
  std::array<uint8_t, 256> t{};
  const auto& faces = mcFaceVertices();  // face f: 0 x=0, 1 x=1, 2 y=0, 3 y=1, 4 z=0, 5 z=1
  for (int c = 0; c < 256; ++c)
    for (int f = 0; f < 6; ++f) {
      int in = 0;
      for (int v : faces[size_t(f)]) in += (c >> v) & 1;
      if (in != 0 && in != 4) t[size_t(c)] |= uint8_t(1u << f);
    }
  return t;
}

/// Follows the surface from cell (i, j, k) (already marked in `seen`): every face neighbour
/// across a transverse face not yet in `seen` is marked and handed to `visit`, then followed.
/// Returns the number of cells followed, the start included.
template <class T, class Visit>
uint64_t flood(const detail::CellTiler<T>& tiler, int64_t i, int64_t j, int64_t k, CellMask& seen,
               std::vector<std::array<int64_t, 3>>& stack, uint64_t* stack_peak, Visit&& visit) {
  static const std::array<uint8_t, 256> tfaces = transverseFaces();
  const CellGrid& g = tiler.grid();
  uint64_t n = 0;
  stack.push_back({i, j, k});
  while (!stack.empty()) {
    if (stack_peak) *stack_peak = std::max<uint64_t>(*stack_peak, stack.size());
    const auto [a, b, c] = stack.back();
    stack.pop_back();
    ++n;
    const uint8_t faces = tfaces[tiler.caseOf(a, b, c)];
    for (int f = 0; f < 6; ++f) {
      if (!((faces >> f) & 1)) continue;
      const int64_t ni = a + kFaceStep[f][0], nj = b + kFaceStep[f][1], nk = c + kFaceStep[f][2];
      if (ni < 0 || nj < 0 || nk < 0 || ni >= g.cx() || nj >= g.cy() || nk >= g.cz()) continue;
      if (seen.test(ni, nj, nk)) continue;
      seen.set(ni, nj, nk);
      visit(ni, nj, nk);
      stack.push_back({ni, nj, nk});
    }
  }
  return n;
}

/// Tracks with the tiler's sampling (so shell handling matches the tiler exactly).
template <class T>
void track(const detail::CellTiler<T>& tiler, const ChainOptions& opt, CellMask& mask, ChainStats& st) {
  const CellGrid& g = tiler.grid();
  const int64_t cx = g.cx(), cy = g.cy(), cz = g.cz();
  CellMask seen(g);  // cells whose case is known
  std::vector<std::array<int64_t, 3>> stack;
  auto follow = [&](int64_t i, int64_t j, int64_t k) {
    // (i, j, k) is transverse and already marked; neighbours across a transverse face are
    // transverse too (they share its samples), and their case is computed when followed.
    flood(tiler, i, j, k, seen, stack, &st.stack_peak, [&](int64_t a, int64_t b, int64_t c) {
      ++st.cells_examined;
      mask.set(a, b, c);
      ++st.tracked_cells;
    });
  };
  auto trySeed = [&](int64_t i, int64_t j, int64_t k) -> bool {
    if (i < 0 || j < 0 || k < 0 || i >= cx || j >= cy || k >= cz) return false;
    if (seen.test(i, j, k)) return mask.test(i, j, k);
    seen.set(i, j, k);
    ++st.cells_examined;
    const uint8_t cs = tiler.caseOf(i, j, k);
    if (cs == 0 || cs == 255) return false;
    mask.set(i, j, k);
    ++st.tracked_cells;
    ++st.seed_cells;
    follow(i, j, k);
    return true;
  };
  switch (opt.seed_mode) {
    case ChainOptions::Seeds::given:
      for (const auto& s : opt.seeds) trySeed(s[0], s[1], s[2]);
      break;
    case ChainOptions::Seeds::ray: {
      const int64_t j = cy / 2, k = cz / 2;
      for (int64_t i = cx / 2; i < cx; ++i)
        if (trySeed(i, j, k)) break;
      break;
    }
    case ChainOptions::Seeds::scan:
      for (int64_t k = 0; k < cz; ++k)
        for (int64_t j = 0; j < cy; ++j)
          for (int64_t i = 0; i < cx; ++i)
            if (!seen.test(i, j, k)) trySeed(i, j, k);
      break;
  }
}

/// Calls f(tiler) with a sampling-only tiler (no mesh output) over `vol` and the shell setting.
template <class F>
void withTiler(const AnyVolume& vol, double tau, bool shell, F&& f) {
  std::visit(
      [&](const auto& v) {
        using T = typename std::decay_t<decltype(v)>::value_type;
        if (v.empty()) return;
        Mesh unused;
        McOptions mo;
        mo.shell = shell;
        const detail::CellTiler<T> tiler(v, tau, mo, unused);
        f(tiler);
      },
      vol);
}

}  // namespace

CellMask trackSurface(const AnyVolume& vol, double tau, bool shell, const ChainOptions& opt, ChainStats* stats) {
  if (std::isnan(tau)) throw InputError("chain of cubes: threshold is NaN");
  ChainStats st;
  CellMask mask;
  withTiler(vol, tau, shell, [&](const auto& tiler) {
    mask = CellMask(tiler.grid());
    track(tiler, opt, mask, st);
  });
  st.mask_bytes = mask.bytes();
  if (stats) *stats = st;
  return mask;
}

Mesh extractChain(const AnyVolume& vol, double tau, const McOptions& mc, const ChainOptions& opt, McStats* stats,
                  ChainStats* cstats) {
  ChainStats cs;
  Mesh m = detail::extractMasked(vol, tau, mc, stats, "chain of cubes", nullptr, VoxelType::f32, /*superset=*/false,
                                 [&](const auto& tiler, CellMask& mask) {
                                   track(tiler, opt, mask, cs);
                                   cs.mask_bytes = mask.bytes();
                                 });
  if (cstats) *cstats = cs;
  return m;
}

MissedReport missedByTracking(const AnyVolume& vol, double tau, bool shell, const CellMask& reached) {
  MissedReport rep;
  ChainOptions all;
  all.seed_mode = ChainOptions::Seeds::scan;
  // Components of the transverse cells not reached: track from every unreached transverse
  // cell over a volume where reached cells count as already seen.
  withTiler(vol, tau, shell, [&](const auto& tiler) {
    const CellGrid& g = tiler.grid();
    CellMask every(g);
    ChainStats st;
    track(tiler, all, every, st);
    rep.transverse_cells = st.tracked_cells;
    // A component is missed iff none of its cells was reached (components are closed under
    // face-transverse adjacency, so a component is reached entirely or not at all).
    const bool comparable = reached.cx() == g.cx() && reached.cy() == g.cy() && reached.cz() == g.cz();
    CellMask comp_seen(g);
    std::vector<std::array<int64_t, 3>> stack;
    for (int64_t k = 0; k < g.cz(); ++k)
      for (int64_t j = 0; j < g.cy(); ++j)
        for (int64_t i = 0; i < g.cx(); ++i) {
          if (!every.test(i, j, k) || comp_seen.test(i, j, k)) continue;
          comp_seen.set(i, j, k);
          bool hit = comparable && reached.test(i, j, k);
          const uint64_t size = flood(tiler, i, j, k, comp_seen, stack, nullptr, [&](int64_t a, int64_t b, int64_t c) {
            hit |= comparable && reached.test(a, b, c);
          });
          if (!hit) {
            ++rep.missed_components;
            rep.missed_cells += size;
          }
        }
  });
  return rep;
}

}  // namespace voxlab::isosurface
