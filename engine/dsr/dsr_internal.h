// Internals shared by the DSR family's methods (direct.cpp, cutting.cpp, voxel_shading.cpp):
// rays in index space, the cell traversal and crossing search of direct surface rendering (the
// intersection buffer casts the same rays), the tile loop and the pixel writers.
#pragma once

#include <tbb/parallel_for.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>
#include <vector>

#include "core/cancel.h"
#include "core/progress.h"
#include "core/error.h"
#include "dsr/direct.h"

namespace voxlab::dsr::dsr_internal {

constexpr double kInf = std::numeric_limits<double>::infinity();

/// A ray in index space: p(t) = o + d t, t the world distance of the camera ray.
struct IRay {
  double o[3], d[3];
  double t0 = 0, t1 = -1;
  int entry_axis = -1;  // slab axis that set t0 (-1: the ray starts inside)
};

inline IRay toIndex(const CellFrame& f, const Ray& r, double lo_off, double hi_off) {
  IRay ir;
  const Vec3 o = f.worldToIndex(r.origin);
  const Vec3 s = f.spacing;
  const double n[3] = {double(f.n[0]), double(f.n[1]), double(f.n[2])};
  ir.t0 = r.tmin;
  ir.t1 = r.tmax;
  for (int a = 0; a < 3; ++a) {
    ir.o[a] = o[a];
    ir.d[a] = r.dir[a] / s[a];
    const double lo = lo_off, hi = n[a] - 1 + hi_off;
    if (ir.d[a] == 0) {
      if (ir.o[a] < lo || ir.o[a] > hi) {
        ir.t1 = -1;
        ir.t0 = 0;
        return ir;
      }
      continue;
    }
    double ta = (lo - ir.o[a]) / ir.d[a], tb = (hi - ir.o[a]) / ir.d[a];
    if (ta > tb) std::swap(ta, tb);
    if (ta > ir.t0) {
      ir.t0 = ta;
      ir.entry_axis = a;
    }
    ir.t1 = std::min(ir.t1, tb);
  }
  return ir;
}
inline IRay toIndex(const Volume<float>& vol, const Ray& r, double lo_off, double hi_off) {
  return toIndex(frameOf(vol), r, lo_off, hi_off);
}

/// The voxels of a dense float volume as CellTracer reads them (SparseCellsOf is the sparse
/// counterpart: same corners, same gradients).
struct DenseCells {
  explicit DenseCells(const Volume<float>& v)
      : vol(v), frame(frameOf(v)), d(v.data()), sy(size_t(v.nx())), sz(size_t(v.nx() * v.ny())) {}
  void corners(int64_t i, int64_t j, int64_t k, double cv[8]) const {
    const size_t base = size_t(i) + size_t(j) * sy + size_t(k) * sz;
    for (int q = 0; q < 8; ++q) cv[q] = d[base + ((q & 1) ? 1 : 0) + ((q & 2) ? sy : 0) + ((q & 4) ? sz : 0)];
  }
  /// The central-difference gradients of the cell's eight corners (bit 0 = x, 1 = y, 2 = z).
  void cornerGradients(int64_t i, int64_t j, int64_t k, Vec3 g[8]) const {
    for (int q = 0; q < 8; ++q) g[q] = vol.gradient(i + (q & 1), j + ((q >> 1) & 1), k + ((q >> 2) & 1));
  }
  const Volume<float>& vol;
  CellFrame frame;
  const float* d;
  size_t sy, sz;
};

/// Trilinear value at local (u, v, w) of a cell's corners (bit 0 = x, 1 = y, 2 = z).
inline double trilin(const double c[8], double u, double v, double w) {
  const double c00 = c[0] * (1 - u) + c[1] * u, c10 = c[2] * (1 - u) + c[3] * u;
  const double c01 = c[4] * (1 - u) + c[5] * u, c11 = c[6] * (1 - u) + c[7] * u;
  const double c0 = c00 * (1 - v) + c10 * v, c1 = c01 * (1 - v) + c11 * v;
  return c0 * (1 - w) + c1 * w;
}

/// Sign changes of the cubic through y0..y3 at s = 0, 1/3, 2/3, 1 (g >= 0 inside), in order.
inline int cubicCrossings(const double y[4], double roots[3]) {
  const double a0 = y[0];
  const double a1 = (-11 * y[0] + 18 * y[1] - 9 * y[2] + 2 * y[3]) / 2;
  const double a2 = (18 * y[0] - 45 * y[1] + 36 * y[2] - 9 * y[3]) / 2;
  const double a3 = (-9 * y[0] + 27 * y[1] - 27 * y[2] + 9 * y[3]) / 2;
  auto g = [&](double s) { return ((a3 * s + a2) * s + a1) * s + a0; };
  double bp[4];
  int nb = 0;
  bp[nb++] = 0;
  // critical points: 3 a3 s^2 + 2 a2 s + a1 = 0
  const double A = 3 * a3, B = 2 * a2, C = a1;
  double cr[2];
  int nc = 0;
  const double scale = std::fabs(A) + std::fabs(B) + std::fabs(C);
  if (scale > 0) {
    if (std::fabs(A) <= 1e-12 * scale) {
      if (B != 0) cr[nc++] = -C / B;
    } else {
      const double disc = B * B - 4 * A * C;
      if (disc >= 0) {
        const double sq = std::sqrt(disc);
        const double q = -0.5 * (B + (B >= 0 ? sq : -sq));
        cr[nc++] = q / A;
        if (q != 0) cr[nc++] = C / q;
      }
    }
  }
  if (nc == 2 && cr[0] > cr[1]) std::swap(cr[0], cr[1]);
  for (int k = 0; k < nc; ++k)
    if (cr[k] > 0 && cr[k] < 1) bp[nb++] = cr[k];
  bp[nb++] = 1;
  int nr = 0;
  double ga = y[0];
  for (int k = 0; k + 1 < nb; ++k) {
    const double gb = (k + 2 == nb) ? y[3] : g(bp[k + 1]);
    if ((ga >= 0) != (gb >= 0)) {
      // Illinois (modified regula falsi) on the bracket: superlinear, never leaves it.
      double lo = bp[k], hi = bp[k + 1], flo = ga, fhi = gb;
      const bool lo_in = ga >= 0;
      int side = 0;
      double m = lo;
      for (int it = 0; it < 60 && hi - lo > 1e-12; ++it) {
        m = (flo - fhi) != 0 ? (lo * fhi - hi * flo) / (fhi - flo) : 0.5 * (lo + hi);
        if (!(m > lo && m < hi)) m = 0.5 * (lo + hi);
        const double fm = g(m);
        if (fm == 0) {
          lo = hi = m;
          break;
        }
        if ((fm >= 0) == lo_in) {
          lo = m;
          flo = fm;
          if (side == -1) fhi *= 0.5;
          side = -1;
        } else {
          hi = m;
          fhi = fm;
          if (side == 1) flo *= 0.5;
          side = 1;
        }
      }
      roots[nr++] = hi - lo <= 1e-12 ? 0.5 * (lo + hi) : m;
    }
    ga = gb;
  }
  return nr;
}

/// Where traverseCells reads the bits of the flat layout: the word of cell row (j, k), kept
/// incrementally as the ray steps.
struct FlatCursor {
  FlatCursor(const TransverseBits& b, int64_t j, int64_t k, const int step[3])
      : words(b.words()),
        row((k * b.rowsPerSlab() + j) * b.wordsPerRow()),
        dj(step[1] * b.wordsPerRow()),
        dk(step[2] * b.rowsPerSlab() * b.wordsPerRow()) {}
  bool test(int64_t i) const { return (words[size_t(row + (i >> 6))] >> (i & 63)) & 1u; }
  void stepX() {}
  void stepY() { row += dj; }
  void stepZ() { row += dk; }
  const uint64_t* words;
  int64_t row, dj, dk;
};

/// Where traverseCells reads the bits of one block's line (blocks layout): bit z · 64 + y · 8 + x
/// of the cell local to the block, kept incrementally (the traversal never leaves the block).
struct LineCursor {
  LineCursor(const uint64_t* l, int64_t i, int64_t j, int64_t k, const int step[3])
      : line(l), q(((k & 7) << 6) | ((j & 7) << 3) | (i & 7)), dx(step[0]), dy(8 * step[1]), dz(64 * step[2]) {}
  bool test(int64_t) const { return (line[q >> 6] >> (q & 63)) & 1u; }
  void stepX() { q += dx; }
  void stepY() { q += dy; }
  void stepZ() { q += dz; }
  const uint64_t* line;
  int64_t q, dx, dy, dz;
};

/// Traverses the cells [lo, hi] along `r` (Amanatides & Woo), reading the transverse bits through
/// the cursor cursorAt(i, j, k, step) makes for the first cell. A non-transverse cell costs the
/// bit test and the step (all state in registers: per axis the next boundary t, the step and the
/// cursor kept incrementally); for transverse cells calls
/// cell(c, t_in, t_out, entry_axis, exit_axis, step, contiguous) -> bool stop, `contiguous` telling
/// whether the previous cell was transverse too (its exit value is this cell's entry value).
template <class MakeCursor, class F>
bool traverseCells(const IRay& r, const int64_t lo[3], const int64_t hi[3], MakeCursor&& cursorAt, uint64_t& cells_out,
                   F&& cell) {
  if (!(r.t0 <= r.t1)) return false;
  int64_t c[3];
  int step[3];
  double tmax[3], tdelta[3];
  for (int a = 0; a < 3; ++a) {
    const double p = r.o[a] + r.d[a] * r.t0;
    c[a] = std::clamp<int64_t>(int64_t(std::floor(p)), lo[a], hi[a]);
    if (r.d[a] > 0) {
      step[a] = 1;
      tmax[a] = (double(c[a] + 1) - r.o[a]) / r.d[a];
      tdelta[a] = 1 / r.d[a];
    } else if (r.d[a] < 0) {
      step[a] = -1;
      tmax[a] = (double(c[a]) - r.o[a]) / r.d[a];
      tdelta[a] = -1 / r.d[a];
    } else {
      step[a] = 0;
      tmax[a] = kInf;
      tdelta[a] = kInf;
    }
  }
  int64_t i = c[0], j = c[1], k = c[2];
  const int64_t si = step[0], sj = step[1], sk = step[2];
  const int64_t l0i = lo[0], l0j = lo[1], l0k = lo[2], li = hi[0], lj = hi[1], lk = hi[2];
  double tx = tmax[0], ty = tmax[1], tz = tmax[2];
  const double dx = tdelta[0], dy = tdelta[1], dz = tdelta[2];
  auto bits = cursorAt(i, j, k, step);
  const double t1 = r.t1;
  double t_in = r.t0;
  int entry = r.entry_axis;
  bool contiguous = false, stopped = false;
  uint64_t cells = 0;
  for (;;) {
    const int ax = tx < ty ? (tx < tz ? 0 : 2) : (ty < tz ? 1 : 2);
    const double tnext = ax == 0 ? tx : (ax == 1 ? ty : tz);
    ++cells;
    if (bits.test(i)) {
      double t_out = tnext;
      int exit_axis = ax;
      if (t_out >= t1) {
        t_out = t1;
        exit_axis = -1;
      }
      const int64_t cc[3] = {i, j, k};
      if (cell(cc, t_in, t_out, entry, exit_axis, step, contiguous)) {
        stopped = true;
        break;
      }
      if (exit_axis < 0) break;
      contiguous = true;
    } else {
      if (tnext >= t1) break;
      contiguous = false;
    }
    t_in = tnext;
    entry = ax;
    if (ax == 0) {
      i += si;
      if (i < l0i || i > li) break;
      bits.stepX();
      tx += dx;
    } else if (ax == 1) {
      j += sj;
      if (j < l0j || j > lj) break;
      bits.stepY();
      ty += dy;
    } else {
      k += sk;
      if (k < l0k || k > lk) break;
      bits.stepZ();
      tz += dz;
    }
  }
  cells_out += cells;
  return stopped;
}

/// The cells of the whole box along `r` (plain traversal; the flat layout).
template <class F>
bool traverseAllCells(const IRay& r, const int64_t n[3], const TransverseBits& bits, uint64_t& cells_out, F&& cell) {
  const int64_t lo[3] = {0, 0, 0}, hi[3] = {n[0] - 2, n[1] - 2, n[2] - 2};
  return traverseCells(
      r, lo, hi, [&](int64_t, int64_t j, int64_t k, const int step[3]) { return FlatCursor(bits, j, k, step); },
      cells_out, cell);
}

/// The octree option, as a two-level hierarchy: Amanatides–Woo over blocks of B³ cells (a
/// block bit: any transverse cell inside), and in every non-empty block the cell traversal
/// restarted at the block's entry point and confined to the block, reading the block's line
/// (blocks layout) or the flat rows.
template <class F>
void traverseBlocks(const IRay& r, const int64_t n[3], const TransverseBits& bits, uint64_t& blocks_out,
                    uint64_t& cells_out, F&& cell) {
  if (!(r.t0 <= r.t1)) return;
  const int64_t B = TransverseBits::kBlock;
  const int64_t nb[3] = {bits.blocksX(), bits.blocksY(), bits.blocksZ()};
  int64_t b[3];
  int step[3];
  double tmax[3], tdelta[3];
  for (int a = 0; a < 3; ++a) {
    const double p = r.o[a] + r.d[a] * r.t0;
    b[a] = std::clamp<int64_t>(int64_t(std::floor(p / double(B))), 0, nb[a] - 1);
    if (r.d[a] > 0) {
      step[a] = 1;
      tmax[a] = (double((b[a] + 1) * B) - r.o[a]) / r.d[a];
      tdelta[a] = double(B) / r.d[a];
    } else if (r.d[a] < 0) {
      step[a] = -1;
      tmax[a] = (double(b[a] * B) - r.o[a]) / r.d[a];
      tdelta[a] = -double(B) / r.d[a];
    } else {
      step[a] = 0;
      tmax[a] = kInf;
      tdelta[a] = kInf;
    }
  }
  // The loop state in scalars (as traverseCells): per axis the next boundary t and the block,
  // and the block's byte address kept incrementally, so an empty block costs a byte test.
  const uint8_t* occupied = bits.blockBytesData();
  const bool lines = bits.layout() == Traversal::blocks;
  const int64_t sj = nb[0], sk = nb[0] * nb[1];
  int64_t bi = b[0], bj = b[1], bk = b[2];
  int64_t at = (bk * nb[1] + bj) * nb[0] + bi;
  double tx = tmax[0], ty = tmax[1], tz = tmax[2];
  double t_in = r.t0;
  int entry = r.entry_axis;
  uint64_t blocks = 0;
  for (;;) {
    const int ax = tx < ty ? (tx < tz ? 0 : 2) : (ty < tz ? 1 : 2);
    const double tnext = ax == 0 ? tx : (ax == 1 ? ty : tz);
    ++blocks;
    if (occupied[size_t(at)]) {
      IRay sub = r;
      sub.t0 = t_in;
      sub.t1 = std::min(tnext, r.t1);
      sub.entry_axis = entry;
      const int64_t bb[3] = {bi, bj, bk};
      int64_t lo[3], hi[3];
      for (int a = 0; a < 3; ++a) {
        lo[a] = bb[a] * B;
        hi[a] = std::min(bb[a] * B + B - 1, n[a] - 2);
      }
      const uint64_t* line = lines ? bits.line(size_t(at)) : nullptr;
      const bool stop =
          lines ? traverseCells(
                      sub, lo, hi,
                      [&](int64_t i, int64_t j, int64_t k, const int st[3]) { return LineCursor(line, i, j, k, st); },
                      cells_out, cell)
                : traverseCells(
                      sub, lo, hi,
                      [&](int64_t, int64_t j, int64_t k, const int st[3]) { return FlatCursor(bits, j, k, st); },
                      cells_out, cell);
      if (stop) break;
    }
    if (tnext >= r.t1) break;
    t_in = tnext;
    entry = ax;
    if (ax == 0) {
      bi += step[0];
      if (bi < 0 || bi >= nb[0]) break;
      at += step[0];
      tx += tdelta[0];
    } else if (ax == 1) {
      bj += step[1];
      if (bj < 0 || bj >= nb[1]) break;
      at += step[1] * sj;
      ty += tdelta[1];
    } else {
      bk += step[2];
      if (bk < 0 || bk >= nb[2]) break;
      at += step[2] * sk;
      tz += tdelta[2];
    }
  }
  blocks_out += blocks;
}

/// Eq. 4.13 with the project's inside rule: a cell with corner values cv is transverse for some
/// threshold τ when min < τ <= max.
inline bool transverse(const double cv[8], const std::vector<double>& taus) {
  double mn = cv[0], mx = cv[0];
  for (int e = 1; e < 8; ++e) {
    mn = std::min(mn, cv[e]);
    mx = std::max(mx, cv[e]);
  }
  bool t = false;
  for (double tau : taus) t = t || (mn < tau && tau <= mx);
  return t;
}

/// The transverse bits of block (bi, bj, bk) of a box of cells (bit z · 64 + y · 8 + x of
/// w[z]), by eq. 4.13's rule on the corners `cells` gives (DenseCells or SparseCellsOf<T>).
template <class Cells>
void blockLine(const Cells& cells, int64_t bi, int64_t bj, int64_t bk, const std::vector<double>& taus, uint64_t w[8]) {
  const int64_t B = TransverseBits::kBlock;
  const int64_t hi[3] = {std::min(B, cells.frame.n[0] - 1 - bi * B), std::min(B, cells.frame.n[1] - 1 - bj * B),
                         std::min(B, cells.frame.n[2] - 1 - bk * B)};
  double cv[8];
  for (int64_t z = 0; z < hi[2]; ++z)
    for (int64_t y = 0; y < hi[1]; ++y)
      for (int64_t x = 0; x < hi[0]; ++x) {
        cells.corners(bi * B + x, bj * B + y, bk * B + z, cv);
        if (transverse(cv, taus)) w[z] |= uint64_t(1) << ((y << 3) | x);
      }
}

/// One surface crossing found in a cell.
struct Crossing {
  double t;
  double u[3];  // local position in the cell
  uint16_t surface;
};

/// Finds the crossings of one ray with the iso-surfaces of `taus` (§4.4.2 linear rule or exact)
/// in the voxels of `Cells` (DenseCells or SparseCellsOf<T>: corners(i, j, k, cv) and gradient).
template <class Cells>
class CellTracer {
 public:
  CellTracer(const Cells& cells, const TransverseBits& bits, const std::vector<double>& taus, Intersection mode,
             Traversal traversal = Traversal::plain)
      : cells_(cells), bits_(bits), taus_(taus), mode_(mode), traversal_(traversal) {
    if (traversal == Traversal::plain && bits.layout() != Traversal::plain)
      throw std::logic_error("plain traversal needs the flat layout of the transverse bits");
    for (int a = 0; a < 3; ++a) n_[a] = cells.frame.n[a];
  }

  /// Calls hit(const Crossing&) -> bool stop for every crossing along the ray, front to back.
  template <class H>
  void trace(const IRay& r, DsrStats& st, H&& hit) {
    double fin = 0;
    uint64_t tested = 0;
    auto body = [&](const int64_t c[3], double t_in, double t_out, int entry, int exit_axis, const int step[3],
                    bool fin_valid) {
      ++tested;
      double cv[8];
      cells_.corners(c[0], c[1], c[2], cv);
      auto local = [&](double t, int face_axis, bool at_exit, double u[3]) {
        for (int a = 0; a < 3; ++a) u[a] = std::clamp(r.o[a] + r.d[a] * t - double(c[a]), 0.0, 1.0);
        if (face_axis >= 0) u[face_axis] = (step[face_axis] > 0) == at_exit ? 1.0 : 0.0;
      };
      double ua[3], ub[3];
      local(t_in, entry, false, ua);
      local(t_out, exit_axis, true, ub);
      const double fa = fin_valid ? fin : (++st.face_values, trilin(cv, ua[0], ua[1], ua[2]));
      const double fb = trilin(cv, ub[0], ub[1], ub[2]);
      ++st.face_values;
      fin = fb;
      // Crossings of every threshold in this cell, sorted by t.
      Crossing found[8];
      int nf = 0;
      double mn = cv[0], mx = cv[0];
      for (int q = 1; q < 8; ++q) {
        mn = std::min(mn, cv[q]);
        mx = std::max(mx, cv[q]);
      }
      for (size_t s = 0; s < taus_.size(); ++s) {
        const double tau = taus_[s];
        if (!(mn < tau && tau <= mx)) continue;  // not transverse for this threshold (inside: >= tau)
        if (mode_ == Intersection::linear) {
          if ((fa >= tau) == (fb >= tau)) continue;    // the span is not transverse
          const double frac = (tau - fa) / (fb - fa);  // eq. 4.14
          Crossing x;
          x.t = t_in + (t_out - t_in) * frac;
          for (int a = 0; a < 3; ++a) x.u[a] = ua[a] + (ub[a] - ua[a]) * frac;
          x.surface = uint16_t(s);
          if (nf < 8) found[nf++] = x;
        } else {
          double y[4], um[3];
          y[0] = fa - tau;
          y[3] = fb - tau;
          for (int k = 1; k <= 2; ++k) {
            for (int a = 0; a < 3; ++a) um[a] = ua[a] + (ub[a] - ua[a]) * (k / 3.0);
            y[k] = trilin(cv, um[0], um[1], um[2]) - tau;
          }
          double roots[3];
          const int nr = cubicCrossings(y, roots);
          for (int k = 0; k < nr && nf < 8; ++k) {
            Crossing x;
            x.t = t_in + (t_out - t_in) * roots[k];
            for (int a = 0; a < 3; ++a) x.u[a] = ua[a] + (ub[a] - ua[a]) * roots[k];
            x.surface = uint16_t(s);
            found[nf++] = x;
          }
        }
      }
      for (int a = 1; a < nf; ++a)  // insertion sort by (t, surface)
        for (int b = a; b > 0 && (found[b].t < found[b - 1].t ||
                                  (found[b].t == found[b - 1].t && found[b].surface < found[b - 1].surface));
             --b)
          std::swap(found[b], found[b - 1]);
      for (int k = 0; k < nf; ++k) {
        ++st.intersections;
        cell_[0] = c[0];
        cell_[1] = c[1];
        cell_[2] = c[2];
        if (hit(found[k])) return true;
      }
      return false;
    };
    if (traversal_ == Traversal::blocks) traverseBlocks(r, n_, bits_, st.blocks_visited, st.cells_visited, body);
    else traverseAllCells(r, n_, bits_, st.cells_visited, body);
    st.transverse_tested += tested;
  }

  /// Outward unit normal at a crossing of the last cell: −(trilinear blend of the eight
  /// central-difference gradients).
  Vec3 normal(const Crossing& x) const {
    Vec3 grads[8];
    cells_.cornerGradients(cell_[0], cell_[1], cell_[2], grads);
    Vec3 g;
    for (int q = 0; q < 8; ++q) {
      const double wt = ((q & 1) ? x.u[0] : 1 - x.u[0]) * (((q >> 1) & 1) ? x.u[1] : 1 - x.u[1]) *
                        (((q >> 2) & 1) ? x.u[2] : 1 - x.u[2]);
      g += grads[q] * wt;
    }
    return -normalize(g);
  }

 private:
  const Cells& cells_;
  const TransverseBits& bits_;
  const std::vector<double>& taus_;
  Intersection mode_;
  Traversal traversal_;
  int64_t n_[3];
  int64_t cell_[3] = {0, 0, 0};
};

inline void checkFrame(const CellFrame& f) {
  if (f.n[0] < 2 || f.n[1] < 2 || f.n[2] < 2)
    throw InputError("direct surface rendering needs at least 2 voxels along every axis, got " +
                     std::to_string(f.n[0]) + "x" + std::to_string(f.n[1]) + "x" + std::to_string(f.n[2]));
}
inline void checkVolume(const Volume<float>& vol) { checkFrame(frameOf(vol)); }

/// Runs body(x0, y0, x1, y1, stats) over the image's tiles in parallel; returns the stats summed in tile order.
template <class S, class B>
S forTiles(int w, int h, int tile, B&& body) {
  tile = std::max(tile, 1);
  const int tx = (w + tile - 1) / tile, ty = (h + tile - 1) / tile;
  std::vector<S> ts(size_t(tx) * size_t(ty));
  ProgressTask progress("tiles", uint64_t(tx) * uint64_t(ty));
  tbb::parallel_for(0, tx * ty, [&](int t) {
    checkCancelled();
    progress.tick();
    const int x0 = (t % tx) * tile, y0 = (t / tx) * tile;
    body(x0, y0, std::min(x0 + tile, w), std::min(y0 + tile, h), ts[size_t(t)]);
  });
  S sum;
  for (const auto& s : ts) sum += s;
  return sum;
}

inline void writeHit(float* px, float I, const Vec3& colour, float depth) {
  px[0] = float(double(I) * colour.x);
  px[1] = float(double(I) * colour.y);
  px[2] = float(double(I) * colour.z);
  px[3] = 1.0f;
  px[4] = depth;
}
inline void writeMiss(float* px) {
  px[0] = px[1] = px[2] = px[3] = 0.0f;
  px[4] = std::numeric_limits<float>::infinity();
}
inline void writeGeometry(float* gx, const Vec3& N, float depth) {
  gx[0] = float(N.x);
  gx[1] = float(N.y);
  gx[2] = float(N.z);
  gx[3] = 1.0f;
  gx[4] = depth;
}

}  // namespace voxlab::dsr::dsr_internal

namespace voxlab::dsr {

template <class LineOf>
void TransverseBits::fillLines(LineOf&& lineOf) {
  index_.assign(size_t(bx_ * by_ * bz_), 0);
  std::vector<std::vector<uint64_t>> rows(static_cast<size_t>(bz_));
  tbb::parallel_for(int64_t(0), bz_, [&](int64_t bk) {
    for (int64_t bj = 0; bj < by_; ++bj)
      for (int64_t bi = 0; bi < bx_; ++bi) {
        uint64_t w[8] = {0, 0, 0, 0, 0, 0, 0, 0};
        lineOf(bi, bj, bk, w);
        if ((w[0] | w[1] | w[2] | w[3] | w[4] | w[5] | w[6] | w[7]) == 0) continue;
        rows[size_t(bk)].insert(rows[size_t(bk)].end(), w, w + 8);
        index_[size_t((bk * by_ + bj) * bx_ + bi)] = 1;
      }
  });
  // Lines in block order, whatever the thread count (so the layout is deterministic).
  size_t words = 0;
  for (const auto& row : rows) words += row.size();
  lines_.clear();
  lines_.reserve(words);
  for (auto& row : rows) {
    lines_.insert(lines_.end(), row.begin(), row.end());
    std::vector<uint64_t>().swap(row);
  }
  uint32_t next = 1;
  for (uint32_t& e : index_)
    if (e) e = next++;
}

}  // namespace voxlab::dsr
