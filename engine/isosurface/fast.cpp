#include "isosurface/fast.h"

#include <tbb/parallel_for.h>

#include <algorithm>
#include <cmath>
#include <vector>

#include "core/cpu.h"
#include "core/error.h"
#include "isosurface/fast_cells.h"
#include "isosurface/fast_vertices.h"
#include "isosurface/inside_bits.h"
#include "isosurface/tiler_impl.h"

namespace voxlab::isosurface {

namespace {

using detail::EdgePoint;
using detail::kNoVertex;

/// The eight edge rows a cell row touches, in the order of the running vertex counters: x edges of
/// rows (j, k), (j+1, k), (j, k+1), (j+1, k+1); y edges of (j, k), (j, k+1); z edges of (j, k), (j+1, k).
struct EdgeRefs {
  uint8_t counter[12];    ///< cube edge e -> its edge row's counter
  bool next[12];          ///< the edge sits at i + 1 of its row (the counter plus the crossing at i)
  uint8_t crossing[256];  ///< case -> bit q set iff counter q's edge at position i crosses
  EdgeRefs() {
    for (int e = 0; e < 12; ++e) {
      const auto& o = kMcVertexOffset[size_t(kMcEdgeVertices[size_t(e)][0])];
      const int axis = kMcEdgeAxis[size_t(e)];
      counter[e] = uint8_t(axis == 0 ? o[1] + 2 * o[2] : axis == 1 ? 4 + o[2] : 6 + o[1]);
      next[e] = axis != 0 && o[0] == 1;
    }
    for (unsigned c = 0; c < 256; ++c) {
      auto bit = [c](unsigned n) { return (c >> n) & 1u; };
      unsigned m = 0;
      for (unsigned q = 0; q < 4; ++q) m |= (bit(2 * q) ^ bit(2 * q + 1)) << q;
      for (unsigned z = 0; z < 2; ++z) m |= (bit(4 * z) ^ bit(4 * z + 2)) << (4 + z);
      for (unsigned y = 0; y < 2; ++y) m |= (bit(2 * y) ^ bit(2 * y + 4)) << (6 + y);
      crossing[c] = uint8_t(m);
    }
  }
};

const EdgeRefs& edgeRefs() {
  static const EdgeRefs r;
  return r;
}

/// Per edge row (j, k): crossings of its x, y and z edges, then their first vertex ids; per cell
/// row: triangles and interior vertices, then their first indices.
struct RowTable {
  std::vector<uint32_t> nx, ny, nz, ni, ntri;
  std::vector<uint32_t> xb, yb, zb, ib;
  std::vector<uint64_t> tb;
  explicit RowTable(size_t rows)
      : nx(rows), ny(rows), nz(rows), ni(rows), ntri(rows), xb(rows), yb(rows), zb(rows), ib(rows), tb(rows) {}
  uint64_t bytes() const { return nx.size() * (9 * sizeof(uint32_t) + sizeof(uint64_t)); }
};

/// What one transverse cell becomes: triangles over vertex refs (0..11 = cube edge, 12.. = the
/// cell's interior vertices), and where the interior vertices go.
struct CellPlan {
  int ntri = 0, ninterior = 0;
  const int8_t* refs = nullptr;  ///< table and sub-case tilings
  const McSubcase* sub = nullptr;
  Mc33CellTiling mc33;
  bool is_mc33 = false;
  int ref(int n) const { return is_mc33 ? mc33.verts[n] : refs[n]; }
};

/// A prefetch the optimiser keeps: GCC 12's dead-code elimination drops __builtin_prefetch in loops
/// that do nothing else (measured: no prefetch instruction left in this file at -O2 or -O3).
inline void prefetchLine(uintptr_t a) {
#if defined(__x86_64__)
  asm volatile("prefetcht0 (%0)" : : "r"(a));
#else
  __builtin_prefetch(reinterpret_cast<const void*>(a));
#endif
}

/// The counters of one parallel work unit, summed in unit order.
struct UnitStats {
  McStats mc;
  Mc33Stats mc33;
};

template <class T>
class RowExtractor {
 public:
  /// @brief `mask` (a CellMask of this grid, or null for every cell): tile only those cells, as the
  /// shared tiler's tileMask() does (vertices only on the edges they use). `superset`: the mask holds
  /// every transverse cell of the cell rows it touches (octree and index candidates), so those rows
  /// are tiled whole, as without a mask, and only rows the mask misses are skipped.
  RowExtractor(const Volume<T>& vol, double tau, const FastOptions& opt, const CellMask* mask = nullptr,
               bool superset = false)
      : mask_(mask),
        superset_(mask && superset),
        vol_(vol),
        tau_(tau),
        opt_(opt.mc),
        g_(CellGrid::of(vol, opt.mc.shell)),
        frame_(detail::TileFrame::of(vol)),
        bits_(g_),
        rows_(size_t(g_.gy * g_.gz)),
        table_(opt.mc.table == McOptions::Table::thesis_printed ? detail::CellTiler<T>::printedTable() : mcCaseTable()),
        slabs_(std::max(1, opt.chunk_slabs)),
        sampler_(vol, frame_, tau, opt.mc.normals == McOptions::Normals::gradient),
        vframe_(vertexFrame(vol, frame_, tau)),
        vertex_simd_(VOXLAB_FAST_VERTEX_SIMD && opt.simd && cpuHasAvx2() &&
                     opt.mc.normals == McOptions::Normals::gradient),
        cell_simd_(VOXLAB_FAST_CELL_SIMD && opt.simd && cpuHasAvx512Gfni()) {
    const Vec3& s = vol.spacing();
    // A world frame with an odd number of negative spacings is a reflection: keep the
    // triangles counter-clockwise seen from outside in world space.
    flip_ = (s.x < 0) != ((s.y < 0) != (s.z < 0));
    for (int c = 0; c < 256; ++c) {
      used_[size_t(c)] = mcTransverseEdges(uint8_t(c));
      if (opt_.ambiguity == McOptions::Ambiguity::mc33) {
        fixMc33Case(c);
      } else {
        planned_[size_t(c)] = opt_.ambiguity != McOptions::Ambiguity::none && mcAmbiguousFaces(uint8_t(c)) != 0;
        setCorners(c, table_[size_t(c)].edges, table_[size_t(c)].ntri);
      }
    }
    cellTables();
  }

  // tables_ points into this object's own arrays
  RowExtractor(const RowExtractor&) = delete;
  RowExtractor& operator=(const RowExtractor&) = delete;

  Mesh run(FastStats& fs) {
    const int64_t units = (g_.gz + slabs_ - 1) / slabs_;
    if (mask_) markRows();
    std::vector<UnitStats> unit_stats(static_cast<size_t>(units));
    forUnits(units, [&](int64_t k) {
      bits_.classify(vol_, detail::InsideTest<T>(tau_), k, rows_.nx.data(), [&](int64_t j) { return needed(j, k); });
    });
    forUnits(
        units, [&](int64_t k, UnitStats& st) { countPlane(k, st); }, &unit_stats);
    Mesh out;
    allocate(out);
    const bool interior = opt_.ambiguity != McOptions::Ambiguity::none;
    auto triangles = [&](int64_t k) { mask_ && !superset_ ? writeMaskedTriangles(k, out) : writeTriangles(k, out); };
    if (interior) {  // interior vertices read the edge vertices around them: all of those first
      forUnits(units, [&](int64_t k) { writeVertices(k, out); });
      forUnits(units, triangles);
    } else {
      forUnits(units, [&](int64_t k) {
        writeVertices(k, out);
        triangles(k);
      });
    }
    // A superset mask's rows are tiled whole, but the cells it hands over are what it visited.
    if (superset_) fs.mc.cells_visited += mask_->count();
    for (const UnitStats& st : unit_stats) {
      fs.mc.cells_visited += st.mc.cells_visited;
      fs.mc.transverse_cells += st.mc.transverse_cells;
      fs.mc.ambiguous_cells += st.mc.ambiguous_cells;
      fs.mc.interior_vertices += st.mc.interior_vertices;
      fs.mc33.ambiguous_face_tests += st.mc33.ambiguous_face_tests;
      fs.mc33.interior_tests += st.mc33.interior_tests;
      fs.mc33.ring_tubes += st.mc33.ring_tubes;
    }
    fs.chunks = uint64_t(units);
    fs.mc.work_bytes = bits_.bytes() + rows_.bytes();
    if (opt_.normals == McOptions::Normals::mesh) out.computeVertexNormals();
    fs.mc.triangles = out.numTriangles();
    fs.mc.vertices = out.numVertices();
    return out;
  }

 private:
  size_t r(int64_t j, int64_t k) const { return size_t(k * g_.gy + j); }

  /// @brief The cell passes' per-case tables in the AVX-512 kernels' layout (fast_cells.h), from
  /// the scalar path's corner_, ntri_, planned_ and the counters' crossings.
  void cellTables() {
    static_assert(3 * kMcMaxTriangles <= 16, "a cell's corner refs fill at most the 16 lanes of one store");
    bool any_planned = false;
    for (size_t c = 0; c < 256; ++c) {
      std::copy_n(corner_[c].begin(), corner_[c].size(), corner16_[c]);
      for (unsigned q = 0; q < 8; ++q) inc_[c][q] = (edgeRefs().crossing[c] >> q) & 1u;
      planned8_[c] = planned_[c];
      any_planned |= planned_[c];
    }
    tables_ = {corner16_, ntri_.data(), inc_, any_planned ? planned8_ : nullptr};
  }

  fast_internal::CellRowBits cellRowBits(int64_t j, int64_t k) const {
    return {{bits_.row(j, k), bits_.row(j + 1, k), bits_.row(j, k + 1), bits_.row(j + 1, k + 1)}, bits_.words()};
  }

  /// The cells of cell row (j, k) that can be transverse (detail::cellRange over its trims).
  std::pair<int64_t, int64_t> cellSpan(int64_t j, int64_t k) const {
    const detail::RowTrim* t[4] = {&bits_.trim(j, k), &bits_.trim(j + 1, k), &bits_.trim(j, k + 1),
                                   &bits_.trim(j + 1, k + 1)};
    return detail::cellRange(t, g_.cx());
  }

  unsigned caseOf(int64_t i, int64_t j, int64_t k) const {
    return detail::CellRow(bits_, j, k).words(i >> 6).caseAt(int(i & 63));
  }

  /// Runs body(k) (or body(k, stats of the unit)) for every grid plane, units of slabs_ planes in
  /// parallel; which thread runs a unit never changes what it writes.
  template <class Body>
  void forUnits(int64_t units, Body&& body, std::vector<UnitStats>* stats = nullptr) {
    tbb::parallel_for(tbb::blocked_range<int64_t>(0, units, 1), [&](const tbb::blocked_range<int64_t>& ur) {
      for (int64_t u = ur.begin(); u != ur.end(); ++u)
        for (int64_t k = u * slabs_; k < std::min(g_.gz, (u + 1) * slabs_); ++k) {
          if constexpr (std::is_invocable_v<Body, int64_t, UnitStats&>) body(k, (*stats)[size_t(u)]);
          else body(k);
        }
    });
  }

  double value(int64_t gi, int64_t gj, int64_t gk) const {
    const int64_t i = gi - g_.pad, j = gj - g_.pad, k = gk - g_.pad;
    if (i < 0 || j < 0 || k < 0 || i >= vol_.nx() || j >= vol_.ny() || k >= vol_.nz())
      return -std::numeric_limits<double>::infinity();
    return double(vol_.at(i, j, k));
  }

  /// @brief The triangles of case c over cube edges `edges` as counter refs (see EdgeRefs): counter
  /// | 8 when the edge is the one at i + 1 of its row and the edge at i crosses (one id further).
  template <class E>
  void setCorners(int c, const E* edges, int ntri) {
    const EdgeRefs& er = edgeRefs();
    ntri_[size_t(c)] = uint8_t(ntri);
    for (int n = 0; n < 3 * ntri; ++n) {
      const int e = int(edges[flip_ && n % 3 ? n + (n % 3 == 1 ? 1 : -1) : n]);
      const unsigned q = er.counter[e];
      corner_[size_t(c)][size_t(n)] = uint8_t(q | (er.next[e] && ((er.crossing[c] >> q) & 1) ? 8u : 0u));
    }
  }

  /// @brief MC33 tiles a case without ambiguous faces or interior ambiguity the same way whatever the
  /// values: such a case is tiled from a table like marching cubes; the others are planned per cell.
  void fixMc33Case(int c) {
    double v[8];
    for (int n = 0; n < 8; ++n) v[n] = (c >> n) & 1 ? 1.0 : -1.0;
    Mc33CellTiling tl;
    Mc33Stats ms;
    mc33TileCell(v, 0.0, tl, &ms);
    planned_[size_t(c)] =
        ms.ambiguous_face_tests + ms.interior_tests != 0 || tl.ninterior != 0 || tl.ntri > kMcMaxTriangles;
    if (!planned_[size_t(c)]) setCorners(c, tl.verts, tl.ntri);
  }

  /// The tiling of a cell whose case needs more than the table (ambiguity sub-cases, MC33).
  void plan(int64_t gi, int64_t gj, int64_t gk, unsigned cs, double* vals, CellPlan& p, Mc33Stats* ms) const {
    for (int n = 0; n < 8; ++n) {
      const auto& o = kMcVertexOffset[size_t(n)];
      vals[n] = value(gi + o[0], gj + o[1], gk + o[2]);
    }
    if (opt_.ambiguity == McOptions::Ambiguity::mc33) {
      p.is_mc33 = true;
      mc33TileCell(vals, tau_, p.mc33, ms);
      p.ntri = p.mc33.ntri;
      p.ninterior = p.mc33.ninterior;
      return;
    }
    p.sub = &detail::decideSubcase(uint8_t(cs), mcAmbiguousFaces(uint8_t(cs)), vals, tau_, opt_.ambiguity);
    p.refs = p.sub->edges;
    p.ntri = p.sub->ntri;
    p.ninterior = p.sub->ncentres;
  }

  /// @brief Calls f(i, case) for every transverse cell of cell row (j, k), in x order (only the
  /// masked ones when `masked`); with `st`, counts the cells examined: the trimmed range, or with a
  /// mask its cells.
  template <class F>
  void forTransverse(int64_t j, int64_t k, McStats* st, bool masked, F&& f) const {
    const auto [i0, i1] = cellSpan(j, k);
    if (st) st->cells_visited += masked ? maskedCells(j, k) : uint64_t(std::max<int64_t>(i1 - i0, 0));
    if (i0 >= i1) return;
    const detail::CellRow row(bits_, j, k);
    for (int64_t w = i0 >> 6; w <= (i1 - 1) >> 6; ++w) {
      const detail::CellWords q = row.words(w);
      uint64_t m = q.transverse() & detail::rangeMask(w, i0, i1);
      if (masked) m &= maskWord(j, k, w);
      for (; m; m &= m - 1) {
        const int s = __builtin_ctzll(m);
        f(w * 64 + s, q.caseAt(s));
      }
    }
  }

  /// Word w of the mask's cell row (j, k); 0 outside the grid (or without a mask: every cell).
  [[gnu::always_inline]] uint64_t maskWord(int64_t j, int64_t k, int64_t w) const {
    if (!mask_) return ~uint64_t(0);
    if (j < 0 || k < 0 || j >= g_.cy() || k >= g_.cz() || w < 0 || w >= mask_->wordsPerRow()) return 0;
    return mask_->row(j, k)[w];
  }

  uint64_t maskedCells(int64_t j, int64_t k) const {
    uint64_t n = 0;
    for (int64_t w = 0; w < mask_->wordsPerRow(); ++w) n += detail::inside_internal::popcount(maskWord(j, k, w));
    return n;
  }

  /// Which cell rows hold a masked cell.
  void markRows() {
    row_masked_.assign(size_t(g_.cy() * g_.cz()), 0);
    for (int64_t k = 0; k < g_.cz(); ++k)
      for (int64_t j = 0; j < g_.cy(); ++j)
        for (int64_t w = 0; w < mask_->wordsPerRow(); ++w)
          if (mask_->row(j, k)[w]) {
            row_masked_[size_t(k * g_.cy() + j)] = 1;
            break;
          }
  }

  /// Whether cell row (j, k) holds a masked cell (every row without a mask; none outside the grid).
  bool rowMasked(int64_t j, int64_t k) const {
    if (!mask_) return j >= 0 && k >= 0 && j < g_.cy() && k < g_.cz();
    return j >= 0 && k >= 0 && j < g_.cy() && k < g_.cz() && row_masked_[size_t(k * g_.cy() + j)];
  }

  /// Whether sample row (j, k) is a corner row of a masked cell (every row without a mask).
  bool needed(int64_t j, int64_t k) const {
    return !mask_ || rowMasked(j - 1, k - 1) || rowMasked(j, k - 1) || rowMasked(j - 1, k) || rowMasked(j, k);
  }

  /// @brief Whether the edges along `axis` from edge row (j, k) belong to a tiled cell row (with a
  /// superset mask every crossed edge there is used; elsewhere the row's bits may be unread).
  bool edgeRowTiled(int64_t j, int64_t k, int axis) const {
    if (axis == 0) return needed(j, k);
    if (axis == 1) return rowMasked(j, k - 1) || rowMasked(j, k);
    return rowMasked(j - 1, k) || rowMasked(j, k);
  }

  /// How usedWord() selects the crossed edges of edge row (j, k) along `axis`: all of them (no
  /// mask, or a tiled row of a superset mask), none (an untiled row of one), or by the mask's words.
  enum class RowUse { none, all, masked };
  RowUse rowUse(int64_t j, int64_t k, int axis) const {
    if (!mask_) return RowUse::all;
    if (superset_) return edgeRowTiled(j, k, axis) ? RowUse::all : RowUse::none;
    return RowUse::masked;
  }

  /// @brief Word w of the crossed edges along `axis` from edge row (j, k) that the tiled cells use:
  /// all crossed edges without a mask; with one, those of a masked cell (a crossed edge of a cell
  /// always belongs to its tiling).
  /// `use`: rowUse(j, k, axis), which a caller looping over the words of a row takes once.
  [[gnu::always_inline]] uint64_t usedWord(int64_t j, int64_t k, int axis, int64_t w, RowUse use) const {
    if (use == RowUse::none) return 0;
    const uint64_t* a = bits_.row(j, k);
    uint64_t x;
    if (axis == 0) x = (a[w] ^ bits_.next(a, w)) & detail::rangeMask(w, 0, g_.gx - 1);
    else if (axis == 1) x = j + 1 < g_.gy ? a[w] ^ bits_.row(j + 1, k)[w] : 0;
    else x = k + 1 < g_.gz ? a[w] ^ bits_.row(j, k + 1)[w] : 0;
    if (use == RowUse::all || !x) return x;
    if (axis == 0)  // the x edge at i is an edge of cell i of the four cell rows around it
      return x & (maskWord(j - 1, k - 1, w) | maskWord(j, k - 1, w) | maskWord(j - 1, k, w) | maskWord(j, k, w));
    // y (z) edges at i: cells i - 1 and i of the two cell rows beside the edge row
    const int64_t j0 = axis == 1 ? j : j - 1, k0 = axis == 1 ? k - 1 : k;
    const uint64_t m = maskWord(j0, k0, w) | maskWord(j, k, w);
    const uint64_t before = maskWord(j0, k0, w - 1) | maskWord(j, k, w - 1);
    return x & (m | m << 1 | before >> 63);
  }

  void countPlane(int64_t k, UnitStats& us) {
    McStats& st = us.mc;
    Mc33Stats& ms = us.mc33;
    for (int64_t j = 0; j < g_.gy; ++j) {
      const size_t ri = r(j, k);
      if (mask_) {
        uint32_t n[3] = {0, 0, 0};
        for (int axis = 0; axis < 3; ++axis) {
          const RowUse use = rowUse(j, k, axis);
          if (use == RowUse::none) continue;
          for (int64_t w = 0; w < bits_.words(); ++w)
            n[axis] += detail::inside_internal::popcount(usedWord(j, k, axis, w, use));
        }
        rows_.nx[ri] = n[0];
        rows_.ny[ri] = n[1];
        rows_.nz[ri] = n[2];
      } else {
        rows_.ny[ri] = j + 1 < g_.gy ? bits_.crossingsY(j, k) : 0;
        rows_.nz[ri] = k + 1 < g_.gz ? bits_.crossingsZ(j, k) : 0;
      }
      uint64_t ntri = 0, ni = 0;
      if (j < g_.cy() && k < g_.cz() && rowMasked(j, k)) {
        auto cell = [&](int64_t i, unsigned cs) {
          ++st.transverse_cells;
          if (!planned_[cs]) {
            ntri += ntri_[cs];
            return;
          }
          double vals[8];
          CellPlan p;
          const uint64_t tests = ms.ambiguous_face_tests + ms.interior_tests;
          plan(i, j, k, cs, vals, p, &ms);
          if (!p.is_mc33 || ms.ambiguous_face_tests + ms.interior_tests != tests) ++st.ambiguous_cells;
          ntri += uint64_t(p.ntri);
          ni += uint64_t(p.ninterior);
        };
        if (cell_simd_ && !(mask_ && !superset_)) countRowSimd(j, k, !superset_, st, cell, ntri);
        else forTransverse(j, k, superset_ ? nullptr : &st, mask_ && !superset_, cell);
      }
      if (ntri > UINT32_MAX) throw InputError("fastExtract: too many triangles in one cell row");
      rows_.ntri[ri] = uint32_t(ntri);
      rows_.ni[ri] = uint32_t(ni);
      st.interior_vertices += ni;
    }
  }

  /// First ids of every row's vertices (x, y, z edges, then cell interiors) and triangles, in row
  /// order; then the output arrays, allocated once.
  void allocate(Mesh& out) {
    uint64_t v = 0, t = 0;
    for (size_t ri = 0; ri < rows_.nx.size(); ++ri) {
      rows_.xb[ri] = uint32_t(v);
      v += rows_.nx[ri];
      rows_.yb[ri] = uint32_t(v);
      v += rows_.ny[ri];
      rows_.zb[ri] = uint32_t(v);
      v += rows_.nz[ri];
      rows_.ib[ri] = uint32_t(v);
      v += rows_.ni[ri];
      if (v >= uint64_t(kNoVertex)) throw InputError("fastExtract: the mesh exceeds 2^32 - 1 vertices");
      rows_.tb[ri] = t;
      t += rows_.ntri[ri];
    }
    out.positions.resize(size_t(v) * 3);
    if (opt_.normals == McOptions::Normals::gradient) out.normals.resize(size_t(v) * 3);
    out.triangles.resize(size_t(t) * 3);
  }

  void put(Mesh& out, uint32_t id, const EdgePoint& e) const {
    std::copy_n(e.p, 3, &out.positions[size_t(id) * 3]);
    if (!out.normals.empty()) std::copy_n(e.n, 3, &out.normals[size_t(id) * 3]);
  }

  /// The vertices of plane k's x, y and z edge rows, each at its row's first id plus its rank.
  void writeVertices(int64_t k, Mesh& out) const {
    const int64_t p = g_.pad;
    const bool simd = vertex_simd_ && out.normals.size() == out.positions.size();
    for (int64_t j = 0; j < g_.gy; ++j) {
      prefetchRow(j + 2, k);
      const size_t ri = r(j, k);
      const uint32_t n[3] = {rows_.nx[ri], rows_.ny[ri], rows_.nz[ri]};
      uint32_t id = rows_.xb[ri];
      for (int axis = 0; axis < 3; ++axis) {
        if (n[axis] == 0) continue;  // also the y / z rows past the last row / plane
        const RowUse use = rowUse(j, k, axis);
        const fast_internal::EdgeRow er{j - p, k - p, axis};
        const int64_t ihi = simd ? interiorEnd(er) : 0;
        if (ihi >= 1) {
          id = writeEdgeRowSimd(er, use, ihi, id, out);
          continue;
        }
        for (int64_t w = 0; w < bits_.words(); ++w)
          for (uint64_t x = usedWord(j, k, axis, w, use); x; x &= x - 1)
            put(out, id++, sampler_.point(64 * w + __builtin_ctzll(x) - p, j - p, k - p, axis));
      }
    }
  }

  static fast_internal::EdgeFrame vertexFrame(const Volume<T>& vol, const detail::TileFrame& tf, double tau) {
    fast_internal::EdgeFrame f;
    f.tau = tau;
    const Vec3& s = vol.spacing();
    for (int a = 0; a < 3; ++a) {
      f.inv2h[a] = 1.0 / (2.0 * s[a]);  // as EdgeSampler's
      f.spacing[a] = s[a];
      f.off[a] = tf.off[a];
    }
    f.origin[0] = tf.origin.x;
    f.origin[1] = tf.origin.y;
    f.origin[2] = tf.origin.z;
    f.sy = vol.nx();
    f.sz = vol.nx() * vol.ny();
    return f;
  }

  /// @brief The last start i of the edges of row `er` whose two ends and their six neighbours lie
  /// inside the volume (EdgeSampler's interior case; the first is i = 1); 0 when it has none.
  int64_t interiorEnd(const fast_internal::EdgeRow& er) const {
    const int64_t n[3] = {vol_.nx(), vol_.ny(), vol_.nz()};
    int64_t hi[3];
    for (int a = 0; a < 3; ++a) hi[a] = n[a] - 2 - (er.axis == a);
    if (er.vj < 1 || er.vj > hi[1] || er.vk < 1 || er.vk > hi[2]) return 0;
    return std::max<int64_t>(hi[0], 0);
  }

  /// writeVertices() for one edge row with interior edges: runs of four interior edges in AVX2
  /// lanes (edgeVerticesAvx2), the rest (border edges, a lane with NaN samples) one at a time.
  /// Returns the next vertex id.
  uint32_t writeEdgeRowSimd(const fast_internal::EdgeRow& er, RowUse use, int64_t ihi, uint32_t id, Mesh& out) const {
#if VOXLAB_FAST_VERTEX_SIMD
    const int64_t p = g_.pad, vj = er.vj, vk = er.vk, j = vj + p, k = vk + p;
    const int axis = er.axis;
    const T* row = &vol_.at(0, vj, vk);
    // The row's edge starts in order, four at a time across word boundaries (most words of a
    // scan hold only a few crossings); the last batch is padded with its last edge.
    int32_t is[4];
    int m = 0;
    auto batch = [&](int nv) {
      for (int l = nv; l < 4; ++l) is[l] = is[nv - 1];
      alignas(16) float pos[12], nrm[12];
      if (is[0] >= 1 && is[nv - 1] <= ihi && fast_internal::edgeVerticesAvx2(row, is, vframe_, er, pos, nrm)) {
        float* p3 = &out.positions[size_t(id) * 3];
        float* n3 = &out.normals[size_t(id) * 3];
        if (nv == 4) {  // a fixed-size copy the compiler inlines (a library call per batch otherwise)
          std::copy_n(pos, 12, p3);
          std::copy_n(nrm, 12, n3);
        } else {
          std::copy_n(pos, 3 * nv, p3);
          std::copy_n(nrm, 3 * nv, n3);
        }
        id += uint32_t(nv);
      } else {
        for (int l = 0; l < nv; ++l) put(out, id++, sampler_.point(is[l], vj, vk, axis));
      }
    };
    for (int64_t w = 0; w < bits_.words(); ++w) {
      for (uint64_t x = usedWord(j, k, axis, w, use); x; x &= x - 1) {
        is[m++] = int32_t(64 * w + __builtin_ctzll(x) - p);
        if (m == 4) {
          batch(4);
          m = 0;
        }
      }
    }
    if (m > 0) batch(m);
#else
    (void)er, (void)use, (void)ihi, (void)out;
#endif
    return id;
  }

  /// @brief Prefetches the samples the vertices of edge row (j, k) will read: around each crossed
  /// edge's start point a, the lines of a, a ± y, a + 2y, a ± z, a + 2z, a + y ± z, a + z - y (the
  /// two ends and their central differences). They lie on up to four planes at scattered points, a
  /// pattern the hardware prefetcher does not follow, and the earlier passes have long evicted them.
  void prefetchRow(int64_t j, int64_t k) const {
    if (j >= g_.gy) return;
    const size_t ri = r(j, k);
    if (rows_.nx[ri] + rows_.ny[ri] + rows_.nz[ri] == 0) return;
    const int64_t vj = j - g_.pad, vk = k - g_.pad;
    if (vj < 0 || vk < 0 || vj >= vol_.ny() || vk >= vol_.nz()) return;
    const uint64_t* a = bits_.row(j, k);
    const uint64_t* b = j + 1 < g_.gy ? bits_.row(j + 1, k) : a;
    const uint64_t* c = k + 1 < g_.gz ? bits_.row(j, k + 1) : a;
    const int64_t sy = vol_.nx(), sz = vol_.nx() * vol_.ny();
    // Addresses as integers: the neighbours of a border point lie outside the samples, and a
    // prefetch of any address is harmless.
    const uintptr_t base = reinterpret_cast<uintptr_t>(&vol_.at(0, vj, vk));
    for (int64_t w = 0; w < bits_.words(); ++w) {
      for (uint64_t m = (a[w] ^ bits_.next(a, w)) | (a[w] ^ b[w]) | (a[w] ^ c[w]); m; m &= m - 1) {
        const int64_t i = std::clamp<int64_t>(64 * w + __builtin_ctzll(m) - g_.pad, 0, vol_.nx() - 1);
        const uintptr_t q = base + uintptr_t(i) * sizeof(T);
        const int64_t d[10] = {0, sy, -sy, 2 * sy, sz, -sz, 2 * sz, sy + sz, sy - sz, sz - sy};
        for (int n = 0; n < 10; ++n) prefetchLine(q + uintptr_t(d[n] * int64_t(sizeof(T))));
      }
    }
  }

  /// Where a cell row's triangles go: the eight running vertex counters (EdgeRefs order), the next
  /// triangle and the next interior vertex.
  struct RowCursor {
    uint32_t cnt[8];
    uint32_t* tri;
    uint32_t interior;
  };

  RowCursor cursor(int64_t j, int64_t k, Mesh& out) const {
    const size_t ri = r(j, k);
    return {{rows_.xb[ri], rows_.xb[r(j + 1, k)], rows_.xb[r(j, k + 1)], rows_.xb[r(j + 1, k + 1)], rows_.yb[ri],
             rows_.yb[r(j, k + 1)], rows_.zb[ri], rows_.zb[r(j + 1, k)]},
            out.triangles.data() + rows_.tb[ri] * 3,
            rows_.ib[ri]};
  }

  void writeTriangles(int64_t k, Mesh& out) const {
    if (k >= g_.cz()) return;
    for (int64_t j = 0; j < g_.cy(); ++j) {
      if (!rowMasked(j, k)) continue;
      RowCursor c = cursor(j, k, out);
      auto cell = [&](int64_t i, unsigned cs) { emitCell(i, j, k, cs, edgeRefs().crossing[cs], c, out); };
      if (cell_simd_) tileRowSimd(j, k, c, cell);
      else forTransverse(j, k, nullptr, false, cell);
    }
  }

  /// @brief countPlane()'s row in the AVX-512 kernel: table cells counted there, a planned cell
  /// handed to `cell` (as forTransverse() would), then the kernel resumes after it.
  /// `visited`: count the row's examined cells (forTransverse()'s `st`).
  template <class F>
  void countRowSimd(int64_t j, int64_t k, bool visited, McStats& st, F&& cell, uint64_t& ntri) const {
#if VOXLAB_FAST_CELL_SIMD
    const auto [i0, i1] = cellSpan(j, k);
    if (visited) st.cells_visited += uint64_t(std::max<int64_t>(i1 - i0, 0));
    const fast_internal::CellRowBits rb = cellRowBits(j, k);
    for (int64_t i = i0; i < i1; ++i) {
      i = fast_internal::countRowAvx512(rb, i, i1, tables_, &st.transverse_cells, &ntri);
      if (i < i1) cell(i, caseOf(i, j, k));  // counts itself among the transverse cells
    }
#else
    (void)j, (void)k, (void)visited, (void)st, (void)cell, (void)ntri;
#endif
  }

  /// writeTriangles()'s row in the AVX-512 kernel: table cells tiled there, a planned cell by `cell`.
  template <class F>
  void tileRowSimd(int64_t j, int64_t k, RowCursor& c, F&& cell) const {
#if VOXLAB_FAST_CELL_SIMD
    const auto [i0, i1] = cellSpan(j, k);
    const fast_internal::CellRowBits rb = cellRowBits(j, k);
    for (int64_t i = i0; i < i1; ++i) {
      i = fast_internal::tileRowAvx512(rb, i, i1, tables_, c.cnt, &c.tri);
      if (i < i1) cell(i, caseOf(i, j, k));
    }
#else
    (void)j, (void)k, (void)c, (void)cell;
#endif
  }

  /// @brief writeTriangles() with a mask: every transverse cell advances the counters by the used
  /// edges at its position (edges of masked cells in this or a neighbouring cell row), only the masked
  /// ones are tiled. Edges at the positions of other cells never cross.
  void writeMaskedTriangles(int64_t k, Mesh& out) const {
    if (k >= g_.cz()) return;
    static constexpr int kRow[8][3] = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {1, 1, 0},
                                       {0, 0, 1}, {0, 1, 1}, {0, 0, 2}, {1, 0, 2}};  // dj, dk, axis
    for (int64_t j = 0; j < g_.cy(); ++j) {
      RowCursor c = cursor(j, k, out);
      const detail::RowTrim* t[4] = {&bits_.trim(j, k), &bits_.trim(j + 1, k), &bits_.trim(j, k + 1),
                                     &bits_.trim(j + 1, k + 1)};
      const auto [i0, i1] = detail::cellRange(t, g_.cx());
      const detail::CellRow row(bits_, j, k);
      RowUse use[8];
      for (int q = 0; q < 8; ++q) use[q] = rowUse(j + kRow[q][0], k + kRow[q][1], kRow[q][2]);
      for (int64_t w = i0 >> 6; i0 < i1 && w <= (i1 - 1) >> 6; ++w) {
        uint64_t used[8];
        for (int q = 0; q < 8; ++q) used[q] = usedWord(j + kRow[q][0], k + kRow[q][1], kRow[q][2], w, use[q]);
        const detail::CellWords q = row.words(w);
        const uint64_t m = maskWord(j, k, w);
        for (uint64_t x = q.transverse() & detail::rangeMask(w, i0, i1); x; x &= x - 1) {
          const int b = __builtin_ctzll(x);
          unsigned inc = 0;
          for (unsigned n = 0; n < 8; ++n) inc |= unsigned((used[n] >> b) & 1) << n;
          if ((m >> b) & 1) emitCell(w * 64 + b, j, k, q.caseAt(b), inc, c, out);
          else
            for (unsigned n = 0; n < 8; ++n) c.cnt[n] += (inc >> n) & 1u;
        }
      }
    }
  }

  /// @brief Tiles transverse cell (i, j, k) of case cs at the cursor; `inc` has bit q set iff counter
  /// q's edge at position i gets a vertex (the counters advance past it).
  [[gnu::always_inline]] void emitCell(int64_t i, int64_t j, int64_t k, unsigned cs, unsigned inc, RowCursor& c,
                                       Mesh& out) const {
    const EdgeRefs& er = edgeRefs();
    if (!planned_[cs]) {
      const uint8_t* r = corner_[cs].data();
      for (int n = 0, nn = 3 * ntri_[cs]; n < nn; ++n) c.tri[n] = c.cnt[r[n] & 7] + (r[n] >> 3);
      c.tri += 3 * ntri_[cs];
      for (unsigned q = 0; q < 8; ++q) c.cnt[q] += (inc >> q) & 1u;
      return;
    }
    uint32_t v[12 + kMc33MaxInterior];
    for (uint16_t u = used_[cs]; u; u &= u - 1) {
      const int e = __builtin_ctz(u);
      const unsigned q = er.counter[e];
      v[e] = c.cnt[q] + (er.next[e] ? (inc >> q) & 1u : 0u);
    }
    for (unsigned q = 0; q < 8; ++q) c.cnt[q] += (inc >> q) & 1u;
    double vals[8];
    CellPlan pl;
    plan(i, j, k, cs, vals, pl, nullptr);
    for (int n = 0; n < pl.ninterior; ++n) v[12 + n] = c.interior++;
    writeInterior(i, j, k, cs, vals, pl, v, out);
    for (int t = 0; t < pl.ntri; ++t)
      c.tri = emitOne(c.tri, v[pl.ref(3 * t)], v[pl.ref(3 * t + 1)], v[pl.ref(3 * t + 2)]);
  }

  uint32_t* emitOne(uint32_t* tri, uint32_t a, uint32_t b, uint32_t d) const {
    if (flip_) std::swap(b, d);
    tri[0] = a;
    tri[1] = b;
    tri[2] = d;
    return tri + 3;
  }

  /// The interior vertices of a planned cell: sub-case loop centres, or MC33's interior points with
  /// their gradient normals (as the shared tiler places them).
  void writeInterior(int64_t i, int64_t j, int64_t k, unsigned cs, const double* vals, const CellPlan& pl,
                     const uint32_t* v, Mesh& out) const {
    const bool gn = opt_.normals == McOptions::Normals::gradient;
    Vec3 pts[kMc33MaxInterior];
    if (pl.is_mc33 && pl.ninterior) mc33InteriorPoints(vals, tau_, pl.mc33, pts);
    for (int c = 0; c < pl.ninterior; ++c) {
      Vec3 pos, nor;
      if (pl.is_mc33) {
        const Vec3 ijk{double(i - g_.pad) + pts[c].x, double(j - g_.pad) + pts[c].y, double(k - g_.pad) + pts[c].z};
        pos = frame_.origin + cmul(ijk, vol_.spacing());
        if (gn) nor = detail::interiorNormal(vol_, frame_, ijk, out, v, used_[cs]);
      } else {
        std::tie(pos, nor) = detail::loopCentre(out, v, pl.sub->centre_loop[c], gn);
      }
      const EdgePoint e{{float(pos.x), float(pos.y), float(pos.z)}, {float(nor.x), float(nor.y), float(nor.z)}};
      put(out, v[12 + c], e);
    }
  }

  const CellMask* mask_;
  const bool superset_;
  std::vector<uint8_t> row_masked_;  ///< per cell row: holds a masked cell (markRows)
  const Volume<T>& vol_;
  const double tau_;
  const McOptions opt_;
  const CellGrid g_;
  const detail::TileFrame frame_;
  detail::InsideBits bits_;
  RowTable rows_;
  const std::array<McCase, 256>& table_;
  const int64_t slabs_;
  const detail::EdgeSampler<T> sampler_;
  const fast_internal::EdgeFrame vframe_;  ///< what the vertex lanes read besides the samples
  bool flip_ = false;
  std::array<uint16_t, 256> used_{};
  std::array<std::array<uint8_t, 3 * kMcMaxTriangles>, 256> corner_{};  ///< see the constructor
  std::array<bool, 256> planned_{};  ///< the case needs plan() (sub-case or MC33), not the table
  std::array<uint8_t, 256> ntri_{};  ///< triangles of a case that is not planned
  // The same tables in the layout of the AVX-512 cell kernels (cellTables()).
  alignas(64) uint8_t corner16_[256][16] = {};
  alignas(32) uint32_t inc_[256][8] = {};
  uint8_t planned8_[256] = {};
  fast_internal::CellTables tables_{};
  /// The vertex pass takes four interior edges at a time in AVX2 lanes (FastOptions::simd, gradient
  /// normals, and the CPU has AVX2; the lanes compute what EdgeSampler::point() computes).
  const bool vertex_simd_;
  /// The count and triangle passes take a cell row's table cells in the AVX-512 kernels
  /// (FastOptions::simd, and the CPU has them).
  const bool cell_simd_;
};

}  // namespace

template <class T>
Mesh fastExtract(const Volume<T>& vol, double tau, const FastOptions& opt, FastStats* stats) {
  if (std::isnan(tau)) throw InputError("fastExtract: threshold is NaN");
  FastStats fs;
  Mesh m;
  if (!CellGrid::of(vol, opt.mc.shell).empty()) m = RowExtractor<T>(vol, tau, opt).run(fs);
  if (stats) *stats = fs;
  return m;
}

Mesh fastExtract(const AnyVolume& vol, double tau, const FastOptions& opt, FastStats* stats) {
  return std::visit([&](const auto& v) { return fastExtract(v, tau, opt, stats); }, vol);
}

namespace detail {

template <class T>
Mesh tileMaskRows(const Volume<T>& vol, double tau, const McOptions& opt, const CellMask& mask, McStats& st,
                  bool superset) {
  FastOptions fo;
  fo.mc = opt;
  FastStats fs;
  Mesh m;
  if (!CellGrid::of(vol, opt.shell).empty()) m = RowExtractor<T>(vol, tau, fo, &mask, superset).run(fs);
  st = fs.mc;
  return m;
}

template Mesh tileMaskRows<uint8_t>(const Volume<uint8_t>&, double, const McOptions&, const CellMask&, McStats&, bool);
template Mesh tileMaskRows<int16_t>(const Volume<int16_t>&, double, const McOptions&, const CellMask&, McStats&, bool);
template Mesh tileMaskRows<uint16_t>(const Volume<uint16_t>&, double, const McOptions&, const CellMask&, McStats&,
                                     bool);
template Mesh tileMaskRows<float>(const Volume<float>&, double, const McOptions&, const CellMask&, McStats&, bool);

}  // namespace detail

template Mesh fastExtract<uint8_t>(const Volume<uint8_t>&, double, const FastOptions&, FastStats*);
template Mesh fastExtract<int16_t>(const Volume<int16_t>&, double, const FastOptions&, FastStats*);
template Mesh fastExtract<uint16_t>(const Volume<uint16_t>&, double, const FastOptions&, FastStats*);
template Mesh fastExtract<float>(const Volume<float>&, double, const FastOptions&, FastStats*);

}  // namespace voxlab::isosurface
