#include "contour/field.h"

#include <tbb/enumerable_thread_specific.h>
#include <tbb/parallel_for.h>

#if defined(__SSE2__)
#include <emmintrin.h>
#endif

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <numeric>

#include "contour/field_vdb.h"
#include "core/error.h"

namespace voxlab::contour {
namespace {

// --- zero-width channels ------------------------------------------------------------------------

struct LineKey {
  double ux, uy;  // canonical unit direction (ux > 0, or ux == 0 and uy > 0)
  double rho;     // signed offset of the supporting line
  size_t seg;
};

}  // namespace

double segmentDistance2(double px, double py, const Segment& s) {
  double ex = s.b.x - s.a.x, ey = s.b.y - s.a.y;
  double wx = px - s.a.x, wy = py - s.a.y;
  double l2 = ex * ex + ey * ey;
  double t = l2 > 0 ? (wx * ex + wy * ey) / l2 : 0.0;
  t = std::clamp(t, 0.0, 1.0);
  double dx = wx - t * ex, dy = wy - t * ey;
  return dx * dx + dy * dy;
}

std::vector<Segment> sliceSegments(const ContourSlice& slice, bool cancel_channels, uint64_t* cancelled) {
  std::vector<Segment> segs;
  for (const auto& c : slice.contours) {
    const size_t n = c.points.size();
    for (size_t i = 0; i < n; ++i) {
      Vec2d a = c.points[i], b = c.points[(i + 1) % n];
      if (a.x == b.x && a.y == b.y) continue;
      segs.push_back({a, b});
    }
  }
  if (cancelled) *cancelled = 0;
  if (!cancel_channels || segs.size() < 2) return segs;

  double scale = 0;
  for (const auto& s : segs)
    scale = std::max({scale, std::fabs(s.a.x), std::fabs(s.a.y), std::fabs(s.b.x), std::fabs(s.b.y)});
  const double tol = 1e-9 * std::max(scale, 1.0);
  std::vector<LineKey> keys(segs.size());
  for (size_t i = 0; i < segs.size(); ++i) {
    double dx = segs[i].b.x - segs[i].a.x, dy = segs[i].b.y - segs[i].a.y, l = std::hypot(dx, dy);
    double ux = dx / l, uy = dy / l;
    if (ux < 0 || (ux == 0 && uy < 0)) ux = -ux, uy = -uy;
    keys[i] = {ux, uy, ux * segs[i].a.y - uy * segs[i].a.x, i};
  }
  // Group by direction, then by offset (both within a tolerance); lines of one group are the same.
  std::sort(keys.begin(), keys.end(), [](const LineKey& p, const LineKey& q) {
    if (p.uy != q.uy) return p.uy < q.uy;
    return p.rho < q.rho;
  });
  std::vector<char> keep(segs.size(), 1);
  std::vector<Segment> extra;
  size_t g0 = 0;
  while (g0 < keys.size()) {
    size_t g1 = g0 + 1;
    while (g1 < keys.size() && std::fabs(keys[g1].uy - keys[g0].uy) <= 1e-12 &&
           std::fabs(keys[g1].ux - keys[g0].ux) <= 1e-12)
      ++g1;
    // within [g0, g1): same direction; split by offset
    std::vector<LineKey> dir(keys.begin() + g0, keys.begin() + g1);
    std::sort(dir.begin(), dir.end(), [](const LineKey& p, const LineKey& q) { return p.rho < q.rho; });
    size_t h0 = 0;
    while (h0 < dir.size()) {
      size_t h1 = h0 + 1;
      while (h1 < dir.size() && dir[h1].rho - dir[h1 - 1].rho <= tol) ++h1;
      if (h1 - h0 >= 2) {
        // Coverage parity along the line: keep the stretches covered an odd number of times.
        const double ux = dir[h0].ux, uy = dir[h0].uy;
        struct Ev {
          double t;
          int d;
          Vec2d p;
        };
        std::vector<Ev> ev;
        for (size_t q = h0; q < h1; ++q) {
          const Segment& s = segs[dir[q].seg];
          double ta = s.a.x * ux + s.a.y * uy, tb = s.b.x * ux + s.b.y * uy;
          Vec2d pa = s.a, pb = s.b;
          if (ta > tb) std::swap(ta, tb), std::swap(pa, pb);
          ev.push_back({ta, +1, pa});
          ev.push_back({tb, -1, pb});
        }
        std::sort(ev.begin(), ev.end(), [](const Ev& p, const Ev& q) { return p.t < q.t; });
        // Merge event positions within tol, then walk the elementary intervals.
        std::vector<std::pair<Vec2d, int>> pts;  // position, coverage after it
        int cover = 0;
        for (size_t e = 0; e < ev.size();) {
          size_t f = e;
          Vec2d p = ev[e].p;
          while (f < ev.size() && ev[f].t - ev[e].t <= tol) cover += ev[f].d, ++f;
          pts.push_back({p, cover});
          e = f;
        }
        bool changed = false;  // some stretch covered twice or more: a channel
        for (size_t k = 0; k + 1 < pts.size(); ++k)
          if (pts[k].second > 1) changed = true;
        if (changed) {
          for (size_t q = h0; q < h1; ++q) keep[dir[q].seg] = 0;
          if (cancelled) *cancelled += h1 - h0;
          // emit maximal runs of odd coverage
          size_t k = 0;
          while (k + 1 < pts.size()) {
            if (pts[k].second % 2 == 1) {
              size_t m = k;
              while (m + 1 < pts.size() && pts[m].second % 2 == 1) ++m;
              extra.push_back({pts[k].first, pts[m].first});
              k = m;
            } else {
              ++k;
            }
          }
        }
      }
      h0 = h1;
    }
    g0 = g1;
  }
  std::vector<Segment> out;
  out.reserve(segs.size());
  for (size_t i = 0; i < segs.size(); ++i)
    if (keep[i]) out.push_back(segs[i]);
  for (auto& e : extra) out.push_back(e);
  return out;
}

namespace {

/// Sectors (§6.10): a uniform S x S grid over the slice holding the segments overlapping it.
/// Each sector's segments are stored contiguously (cell q's entries are [start[q], start[q + 1]))
/// with the values the point–segment distance reads (a, b − a, |b − a|²) beside their ids, so a
/// query streams through a sector instead of chasing ids into the segment list.
struct Sectors {
  int S = 0;
  double x0 = 0, y0 = 0, w = 1, h = 1;
  std::vector<uint32_t> start, ids;
  std::vector<double> ax, ay, ex, ey, l2;

  void build(const std::vector<Segment>& segs, int s, double gx0, double gy0, double gx1, double gy1) {
    S = s;
    x0 = gx0, y0 = gy0;
    w = (gx1 - gx0) / S, h = (gy1 - gy0) / S;
    start.assign(size_t(S) * S + 1, 0);
    forEachCell(segs, [&](uint32_t, size_t q) { ++start[q + 1]; });
    for (size_t q = 1; q < start.size(); ++q) start[q] += start[q - 1];
    const size_t n = start.back();
    ids.resize(n), ax.resize(n), ay.resize(n), ex.resize(n), ey.resize(n), l2.resize(n);
    std::vector<uint32_t> fill(start.begin(), start.end() - 1);
    forEachCell(segs, [&](uint32_t i, size_t q) {
      const size_t e = fill[q]++;
      const Segment& g = segs[i];
      ids[e] = i;
      ax[e] = g.a.x, ay[e] = g.a.y;
      ex[e] = g.b.x - g.a.x, ey[e] = g.b.y - g.a.y;
      l2[e] = ex[e] * ex[e] + ey[e] * ey[e];
    });
  }
  /// Squared distance from (px, py) to entry e: segmentDistance2's arithmetic on the stored values.
  double distance2(double px, double py, size_t e) const {
    const double wx = px - ax[e], wy = py - ay[e];
    double t = l2[e] > 0 ? (wx * ex[e] + wy * ey[e]) / l2[e] : 0.0;
    // std::clamp's value without branches (whether a far segment's foot lies before, on or after
    // it is a coin toss the branch predictor loses), in the operand order of maxsd / minsd; a
    // foot at −0 becomes +0, which leaves dx² + dy² unchanged.
    t = t > 0.0 ? t : 0.0;
    t = t < 1.0 ? t : 1.0;
    const double dx = wx - t * ex[e], dy = wy - t * ey[e];
    return dx * dx + dy * dy;
  }
  /// min(best2, the squared distances from (px, py) to entries [e0, e1)), two entries at a time
  /// (SSE2: the same IEEE operations per lane as distance2, so the same minimum). A segment listed
  /// in several sectors may be measured more than once; the minimum does not change.
  double min2(double px, double py, size_t e0, size_t e1, double best2) const {
    size_t e = e0;
#if defined(__SSE2__)
    if (e1 - e0 >= 2) {
      const __m128d vx = _mm_set1_pd(px), vy = _mm_set1_pd(py), zero = _mm_setzero_pd(), one = _mm_set1_pd(1.0);
      __m128d best = _mm_set1_pd(best2);
      for (; e + 2 <= e1; e += 2) {
        const __m128d wx = _mm_sub_pd(vx, _mm_loadu_pd(&ax[e])), wy = _mm_sub_pd(vy, _mm_loadu_pd(&ay[e]));
        const __m128d gx = _mm_loadu_pd(&ex[e]), gy = _mm_loadu_pd(&ey[e]), ll = _mm_loadu_pd(&l2[e]);
        __m128d t = _mm_div_pd(_mm_add_pd(_mm_mul_pd(wx, gx), _mm_mul_pd(wy, gy)), ll);
        t = _mm_and_pd(t, _mm_cmpgt_pd(ll, zero));  // l2 > 0 ? t : 0
        t = _mm_min_pd(_mm_max_pd(t, zero), one);   // maxsd / minsd operand order, as distance2
        const __m128d dx = _mm_sub_pd(wx, _mm_mul_pd(t, gx)), dy = _mm_sub_pd(wy, _mm_mul_pd(t, gy));
        best = _mm_min_pd(_mm_add_pd(_mm_mul_pd(dx, dx), _mm_mul_pd(dy, dy)), best);
      }
      best = _mm_min_sd(best, _mm_unpackhi_pd(best, best));
      best2 = _mm_cvtsd_f64(best);
    }
#endif
    for (; e < e1; ++e) best2 = std::min(best2, distance2(px, py, e));
    return best2;
  }
  int cx(double x) const { return std::clamp(int(std::floor((x - x0) / w)), 0, S - 1); }
  int cy(double y) const { return std::clamp(int(std::floor((y - y0) / h)), 0, S - 1); }

 private:
  /// f(segment, cell) for every sector a segment's bounding box overlaps, segments in order.
  template <class F>
  void forEachCell(const std::vector<Segment>& segs, F&& f) const {
    for (uint32_t i = 0; i < segs.size(); ++i) {
      const Segment& g = segs[i];
      const int i0 = cx(std::min(g.a.x, g.b.x)), i1 = cx(std::max(g.a.x, g.b.x));
      const int j0 = cy(std::min(g.a.y, g.b.y)), j1 = cy(std::max(g.a.y, g.b.y));
      for (int j = j0; j <= j1; ++j)
        for (int k = i0; k <= i1; ++k) f(i, size_t(j) * S + k);
    }
  }
};

struct SliceWork {
  std::vector<Segment> segs;
  Sectors sectors;
  uint64_t cancelled = 0;
};

/// Even-odd state of every grid point of one slice: 1 inside, -1 outside, 0 on a contour.
void fillStates(const std::vector<Segment>& segs, int nx, int ny, double x0, double y0, double hx, double hy,
                int8_t* state) {
  std::vector<std::vector<double>> rows(ny);
  for (const auto& s : segs) {
    double ylo = std::min(s.a.y, s.b.y), yhi = std::max(s.a.y, s.b.y);
    int j0 = std::max(0, int(std::floor((ylo - y0) / hy)) - 1),
        j1 = std::min(ny - 1, int(std::ceil((yhi - y0) / hy)) + 1);
    for (int j = j0; j <= j1; ++j) {
      double y = y0 + j * hy;
      if ((s.a.y <= y) == (s.b.y <= y)) continue;  // half-open rule: each crossing counted once
      rows[j].push_back(s.a.x + (y - s.a.y) * (s.b.x - s.a.x) / (s.b.y - s.a.y));
    }
  }
  const double eps = 1e-12 * std::max({1.0, std::fabs(x0), std::fabs(y0)});
  for (int j = 0; j < ny; ++j) {
    auto& r = rows[j];
    std::sort(r.begin(), r.end());
    size_t c = 0;
    for (int i = 0; i < nx; ++i) {
      double x = x0 + i * hx;
      while (c < r.size() && r[c] < x - eps) ++c;
      bool on = c < r.size() && std::fabs(r[c] - x) <= eps;
      state[size_t(j) * nx + i] = on ? 0 : ((c % 2) ? 1 : -1);
    }
  }
  // Points on horizontal segments lying exactly on a grid row are on the contour too.
  for (const auto& s : segs) {
    if (s.a.y != s.b.y) continue;
    double fj = (s.a.y - y0) / hy;
    int j = int(std::llround(fj));
    if (j < 0 || j >= ny || std::fabs(y0 + j * hy - s.a.y) > eps) continue;
    double xl = std::min(s.a.x, s.b.x), xr = std::max(s.a.x, s.b.x);
    for (int i = std::max(0, int(std::ceil((xl - x0) / hx - 1e-9))); i < nx; ++i) {
      double x = x0 + i * hx;
      if (x > xr + eps) break;
      if (x >= xl - eps) state[size_t(j) * nx + i] = 0;
    }
  }
}

/// Distance from (px, py) to the nearest segment; counts the evaluations.
double nearest(double px, double py, const SliceWork& w, std::vector<uint32_t>& stamp, uint32_t tag, uint64_t& evals) {
  const auto& segs = w.segs;
  double best2 = std::numeric_limits<double>::infinity();
  if (w.sectors.S == 0) {
    for (const auto& s : segs) best2 = std::min(best2, segmentDistance2(px, py, s));
    evals += segs.size();
    return std::sqrt(best2);
  }
  const Sectors& sc = w.sectors;
  const int S = sc.S, qi = sc.cx(px), qj = sc.cy(py);
  for (int r = 0;; ++r) {
    bool any = false;
    for (int j = qj - r; j <= qj + r; ++j) {
      if (j < 0 || j >= S) continue;
      bool edge_row = j == qj - r || j == qj + r;
      for (int i = qi - r; i <= qi + r; i += (edge_row || r == 0) ? 1 : 2 * r) {
        if (i < 0 || i >= S) continue;
        any = true;
        // The segments met for the first time in this query are the evaluations counted (a
        // segment overlapping several sectors once); the distances are taken over the sector.
        const size_t q = size_t(j) * S + i, e0 = sc.start[q], e1 = sc.start[q + 1];
        for (size_t e = e0; e < e1; ++e) {
          const uint32_t id = sc.ids[e];
          evals += stamp[id] != tag;
          stamp[id] = tag;
        }
        best2 = sc.min2(px, py, e0, e1, best2);
      }
    }
    // Every segment in an unvisited sector is at least this far away.
    double bx0 = sc.x0 + (qi - r) * sc.w, bx1 = sc.x0 + (qi + r + 1) * sc.w;
    double by0 = sc.y0 + (qj - r) * sc.h, by1 = sc.y0 + (qj + r + 1) * sc.h;
    double inf = std::numeric_limits<double>::infinity();
    double bound = std::min({qi - r > 0 ? px - bx0 : inf, qi + r < S - 1 ? bx1 - px : inf, qj - r > 0 ? py - by0 : inf,
                             qj + r < S - 1 ? by1 - py : inf});
    if (!any && r > 2 * S) break;
    if (bound == inf) break;
    if (bound >= 0 && best2 <= bound * bound) break;
  }
  return std::sqrt(best2);
}

double pchip(double f0, double f1, double f2, double f3, double h0, double h1, double h2, double t, bool has0,
             bool has3) {
  // Monotone cubic Hermite on [z1, z2] (Fritsch–Carlson slopes; one-sided at the ends).
  double d1 = (f2 - f1) / h1;
  auto slope = [](double da, double db, double ha, double hb) {
    if (da * db <= 0) return 0.0;
    double w1 = 2 * hb + ha, w2 = hb + 2 * ha;
    return (w1 + w2) / (w1 / da + w2 / db);
  };
  double m1 = has0 ? slope((f1 - f0) / h0, d1, h0, h1) : d1;
  double m2 = has3 ? slope(d1, (f3 - f2) / h2, h1, h2) : d1;
  double t2 = t * t, t3 = t2 * t;
  return (2 * t3 - 3 * t2 + 1) * f1 + (t3 - 2 * t2 + t) * h1 * m1 + (-2 * t3 + 3 * t2) * f2 + (t3 - t2) * h1 * m2;
}

/// The build of one field, phase by phase (buildField runs them in order); what the phases
/// share is held here.
class FieldBuild {
 public:
  FieldBuild(const ContourStack& input, const FieldOptions& o) : opt(o), stack(input) { stack.normalise(); }

  /// The input and options buildField refuses.
  void checkInput() const {
    if (stack.slices.empty() || stack.numContours() == 0) throw InputError("contour.field: the contour stack is empty");
    for (size_t s = 1; s < stack.slices.size(); ++s)
      if (stack.slices[s].z - stack.slices[s - 1].z < 1e-9)
        throw InputError("contour.field: slices " + std::to_string(s - 1) + " and " + std::to_string(s) +
                         " are closer than 1e-9");
    if ((opt.nx > 0) == (opt.cell_size > 0))
      throw InputError("contour.field: give exactly one of 'grid' (nx, ny) and 'cell_size'");
    if (opt.cell_size <= 0 && (opt.nx < 2 || opt.ny < 2))
      throw InputError("contour.field: grid needs at least 2 x 2 points");
    if (opt.z_subdivisions < 1) throw InputError("contour.field: z_subdivisions must be at least 1");
  }
  /// The grid: its extent, size and spacing.
  void grid() {
    double bx0 = std::numeric_limits<double>::infinity(), by0 = bx0, bx1 = -bx0, by1 = -bx0;
    for (const auto& s : stack.slices)
      for (const auto& c : s.contours)
        for (const auto& p : c.points)
          bx0 = std::min(bx0, p.x), bx1 = std::max(bx1, p.x), by0 = std::min(by0, p.y), by1 = std::max(by1, p.y);
    if (opt.cell_size > 0) {
      double h = opt.cell_size;
      if (opt.has_extent) {
        x0 = opt.x0, y0 = opt.y0, x1 = opt.x1, y1 = opt.y1;
      } else {
        x0 = (std::floor(bx0 / h) - opt.margin_cells) * h, y0 = (std::floor(by0 / h) - opt.margin_cells) * h;
        x1 = (std::ceil(bx1 / h) + opt.margin_cells) * h, y1 = (std::ceil(by1 / h) + opt.margin_cells) * h;
      }
      nx = int(std::floor((x1 - x0) / h + 1e-9)) + 1, ny = int(std::floor((y1 - y0) / h + 1e-9)) + 1;
      hx = hy = h;
    } else {
      nx = opt.nx, ny = opt.ny;
      if (opt.has_extent) {
        x0 = opt.x0, y0 = opt.y0, x1 = opt.x1, y1 = opt.y1;
        hx = (x1 - x0) / (nx - 1), hy = (y1 - y0) / (ny - 1);
      } else {
        double m = opt.margin_cells;
        if (nx - 1 - 2 * m <= 0 || ny - 1 - 2 * m <= 0)
          throw InputError("contour.field: grid too small for its margin");
        hx = std::max(bx1 - bx0, 1e-9) / (nx - 1 - 2 * m), hy = std::max(by1 - by0, 1e-9) / (ny - 1 - 2 * m);
        x0 = bx0 - m * hx, y0 = by0 - m * hy;
        x1 = x0 + (nx - 1) * hx, y1 = y0 + (ny - 1) * hy;
      }
    }
    if (!(hx > 0 && hy > 0) || nx < 2 || ny < 2) throw InputError("contour.field: empty grid extent");
    if (double(nx) * ny > 4e8)
      throw InputError("contour.field: grid of " + std::to_string(nx) + " x " + std::to_string(ny) +
                       " points is too large");
    st.nx = nx, st.ny = ny, st.hx = hx, st.hy = hy;
  }
  /// The z planes: optional cap planes a slice gap beyond each end.
  void planes() {
    ns = stack.slices.size();
    caps = opt.caps != FieldOptions::Caps::none;
    gapLo = ns > 1 ? stack.slices[1].z - stack.slices[0].z : 4 * std::max(hx, hy);
    gapHi = ns > 1 ? stack.slices[ns - 1].z - stack.slices[ns - 2].z : gapLo;
    if (caps) Z.push_back(stack.slices[0].z - gapLo), sliceOf.push_back(-1);
    for (size_t s = 0; s < ns; ++s) Z.push_back(stack.slices[s].z), sliceOf.push_back(int(s));
    if (caps) Z.push_back(stack.slices[ns - 1].z + gapHi), sliceOf.push_back(-1);
    P = Z.size();
    plane = size_t(nx) * ny;
    st.slices = ns;
    st.grid_points = plane * P;
  }
  /// Per slice: segments (channels cancelled), sectors, states.
  void slices() {
    work.resize(ns);
    state.assign(plane * P, -1);
    tbb::parallel_for(size_t(0), ns, [&](size_t s) {
      auto& w = work[s];
      w.segs = sliceSegments(stack.slices[s], opt.cancel_channels, &w.cancelled);
      if (opt.sectors > 0) w.sectors.build(w.segs, opt.sectors, x0, y0, x1 + 1e-9 * hx, y1 + 1e-9 * hy);
      size_t p = s + (caps ? 1 : 0);
      fillStates(w.segs, nx, ny, x0, y0, hx, hy, state.data() + p * plane);
    });
    for (const auto& w : work) st.segments += w.segs.size(), st.segments_cancelled += w.cancelled;
  }
  /// The narrow band (eq. 6.4).
  void band() {
    need.assign(plane * P, 0);
    if (opt.function == FieldOptions::Function::distance) {
      if (opt.narrow_band) {
        // Plane by plane, from the 27-neighbour sums of the planes around it (clamped borders):
        // five planes of sums per task instead of three whole volumes of them.
        tbb::enumerable_thread_specific<BandSums> sums;
        tbb::parallel_for(size_t(0), P, [&](size_t p) {
          if (sliceOf[p] >= 0) bandPlane(p, sums.local());
        });
      } else {
        for (size_t p = 0; p < P; ++p)
          if (sliceOf[p] >= 0)
            for (size_t q = 0; q < plane; ++q) need[p * plane + q] = state[p * plane + q] != 0;
      }
    }
  }
  /// Scratch of one band plane: x+y sums of planes p - 2 .. p + 2, 27-sums of p - 1 .. p + 1.
  struct BandSums {
    std::vector<int16_t> sx, sy[5], s27[3];
  };
  /// Plane q's sums over x then y (clamped borders) into sy.
  void xySums(size_t q, std::vector<int16_t>& sx, std::vector<int16_t>& sy) const {
    sx.resize(plane);
    sy.resize(plane);
    const int8_t* st8 = state.data() + q * plane;
    for (int j = 0; j < ny; ++j)
      for (int i = 0; i < nx; ++i)
        sx[size_t(j) * nx + i] = int16_t(st8[size_t(j) * nx + std::max(i - 1, 0)] + st8[size_t(j) * nx + i] +
                                         st8[size_t(j) * nx + std::min(i + 1, nx - 1)]);
    for (int j = 0; j < ny; ++j)
      for (int i = 0; i < nx; ++i)
        sy[size_t(j) * nx + i] = int16_t(sx[size_t(std::max(j - 1, 0)) * nx + i] + sx[size_t(j) * nx + i] +
                                         sx[size_t(std::min(j + 1, ny - 1)) * nx + i]);
  }
  /// The band of slice plane p (eq. 6.4): a point needs its distance unless it is on a contour
  /// or it and its 6 neighbours have uniform 27-neighbourhoods.
  void bandPlane(size_t p, BandSums& b) {
    auto clampP = [&](int64_t q) { return size_t(std::clamp<int64_t>(q, 0, int64_t(P) - 1)); };
    for (int d = 0; d < 5; ++d) xySums(clampP(int64_t(p) + d - 2), b.sx, b.sy[d]);
    for (int d = 0; d < 3; ++d) {
      b.s27[d].resize(plane);
      for (size_t q = 0; q < plane; ++q) b.s27[d][q] = int16_t(b.sy[d][q] + b.sy[d + 1][q] + b.sy[d + 2][q]);
    }
    auto uni = [&](int64_t i, int64_t j, int d) {
      i = std::clamp<int64_t>(i, 0, nx - 1), j = std::clamp<int64_t>(j, 0, ny - 1);
      return std::abs(b.s27[d][size_t(j) * nx + size_t(i)]) == 27;
    };
    // Clamping in z: at the first plane the plane below is itself (s27 of d = 0 is p's own).
    const int dlo = p == 0 ? 1 : 0, dhi = p + 1 == P ? 1 : 2;
    for (int j = 0; j < ny; ++j)
      for (int i = 0; i < nx; ++i) {
        const size_t v = idx(i, j, int64_t(p));
        if (state[v] == 0) continue;
        const bool skip = uni(i, j, 1) && uni(i - 1, j, 1) && uni(i + 1, j, 1) && uni(i, j - 1, 1) &&
                          uni(i, j + 1, 1) && uni(i, j, dlo) && uni(i, j, dhi);
        need[v] = !skip;
      }
  }

  /// The values of the slice planes' band points (in point order, per plane); every other
  /// point's value follows from its state (planeValues).
  void values() {
    dist.assign(P, {});
    std::vector<uint64_t> evals(P, 0), dvox(P, 0), onc(P, 0);
    tbb::parallel_for(size_t(0), P, [&](size_t p) {
      int s = sliceOf[p];
      if (s < 0) return;
      const SliceWork& w = work[size_t(s)];
      std::vector<uint32_t> stamp(w.segs.size(), 0);
      uint32_t tag = 0;
      for (int j = 0; j < ny; ++j)
        for (int i = 0; i < nx; ++i) {
          size_t v = idx(i, j, p);
          int8_t sg = state[v];
          if (sg == 0) {
            ++onc[p];
            continue;
          }
          if (opt.function == FieldOptions::Function::decision) continue;
          if (!need[v] || w.segs.empty()) {
            need[v] = 0;
            continue;
          }
          ++dvox[p];
          if (++tag == 0) std::fill(stamp.begin(), stamp.end(), 0), tag = 1;
          double d = nearest(x0 + i * hx, y0 + j * hy, w, stamp, tag, evals[p]);
          dist[p].push_back(float(sg * d));
        }
    });
    for (size_t p = 0; p < P; ++p)
      st.distance_computations += evals[p], st.distance_voxels += dvox[p], st.on_contour += onc[p];

    // Outside the band: the sign times a value at least as large as every distance in the band.
    B = opt.function == FieldOptions::Function::decision ? 1.0 : 3 * std::max(hx, hy);
    for (const auto& d : dist)
      for (float f : d) B = std::max(B, double(std::fabs(f)));
    st.band_value = B;
  }
  /// Plane p's value at every point: a band point its distance, a point on a contour 0, any
  /// other its state times the band value (the decision function's ±1: B is 1).
  void planeValues(size_t p, float* out) const {
    if (sliceOf[p] < 0) {
      const std::vector<float>& c = capVal[p == 0 ? 0 : 1];
      if (c.empty()) std::fill(out, out + plane, 0.f);
      else std::copy(c.begin(), c.end(), out);
      return;
    }
    const int8_t* sg = state.data() + p * plane;
    const char* nd = need.data() + p * plane;
    const float* d = dist[p].data();
    for (size_t q = 0; q < plane; ++q) out[q] = nd[q] ? *d++ : (sg[q] == 0 ? 0.f : float(sg[q] * B));
  }
  /// The cap planes' values.
  void capPlanes() {
    if (caps) {
      std::vector<float> from_val(plane);
      for (size_t p : {size_t(0), P - 1}) {
        size_t from = p == 0 ? 1 : P - 2;
        planeValues(from, from_val.data());
        double dmax = 0;
        for (size_t q = 0; q < plane; ++q) dmax = std::max(dmax, double(from_val[q]));
        std::vector<float> c(plane);
        for (size_t q = 0; q < plane; ++q) {
          double f = from_val[q];
          if (opt.caps == FieldOptions::Caps::half) c[q] = float(dmax > 0 ? f - 2 * dmax : -B);
          else c[q] = float(-(std::fabs(f) + 1000 * std::max(dmax, std::max(hx, hy))));
          need[p * plane + q] = need[from * plane + q];
        }
        capVal[p == 0 ? 0 : 1] = std::move(c);
      }
    }
  }
  /// The z planes of the output volume: their number and spacing (evenly spaced slices get
  /// z_subdivisions planes per gap, uneven ones planes at the smallest gap / z_subdivisions).
  void outputPlanes() {
    const double Z0 = Z.front(), Z1 = Z.back();
    even = true;
    double gap0 = P > 1 ? Z[1] - Z[0] : 1.0;
    for (size_t p = 1; p < P; ++p)
      if (std::fabs((Z[p] - Z[p - 1]) - gap0) > 1e-6 * std::max(1.0, std::fabs(gap0))) even = false;
    if (P == 1) {
      NZ = 1, dz = gapLo;
    } else if (even) {
      NZ = (P - 1) * size_t(opt.z_subdivisions) + 1, dz = (Z1 - Z0) / double(NZ - 1);
    } else {
      double mg = std::numeric_limits<double>::infinity();
      for (size_t p = 1; p < P; ++p) mg = std::min(mg, Z[p] - Z[p - 1]);
      double want = mg / opt.z_subdivisions;
      NZ = size_t(std::llround((Z1 - Z0) / want)) + 1, dz = (Z1 - Z0) / double(NZ - 1);
    }
    st.planes = NZ;
    st.dz = dz;
  }
  /// Output plane k: its values into out and which of them hold distances into act (plane points each).
  void outputPlane(size_t k, float* out, char* act) const {
    // The stack interval [Z[s], Z[s+1]] holding plane k, and the position t in it.
    const size_t sub = size_t(opt.z_subdivisions);
    size_t s = 0;
    double t = 0;
    bool exact = P == 1;
    if (P > 1 && even) {
      s = std::min(k / sub, P - 1);
      t = double(k - s * sub) / double(sub);
      exact = k % sub == 0;
    } else if (P > 1) {
      double z = Z.front() + double(k) * dz;
      s = size_t(std::upper_bound(Z.begin(), Z.end(), z) - Z.begin());
      s = std::min(s == 0 ? 0 : s - 1, P - 2);
      t = (z - Z[s]) / (Z[s + 1] - Z[s]);
      if (std::fabs(t) <= 1e-9) exact = true, t = 0;
      if (std::fabs(t - 1) <= 1e-9) exact = true, s += 1, t = 0;
    }
    if (exact) {
      planeValues(s, out);
      for (size_t q = 0; q < plane; ++q) act[q] = need[s * plane + q];
      return;
    }
    bool capInterval = caps && (s == 0 || s + 2 == P);
    bool cubic = opt.between == FieldOptions::Between::cubic && !capInterval;
    bool has0 = s > 0 && !(caps && s == 1), has3 = s + 2 < P && !(caps && s + 3 == P);
    auto& v = scratch.local();  // the values of planes s - 1 .. s + 2
    for (auto& b : v) b.resize(plane);
    planeValues(s, v[1].data());
    planeValues(s + 1, v[2].data());
    if (cubic && has0) planeValues(s - 1, v[0].data());
    if (cubic && has3) planeValues(s + 2, v[3].data());
    for (size_t q = 0; q < plane; ++q) {
      double f1 = v[1][q], f2 = v[2][q];
      double f;
      if (cubic) {
        double f0 = has0 ? v[0][q] : f1, f3 = has3 ? v[3][q] : f2;
        double h0 = has0 ? Z[s] - Z[s - 1] : 1, h2 = has3 ? Z[s + 2] - Z[s + 1] : 1;
        f = pchip(f0, f1, f2, f3, h0, Z[s + 1] - Z[s], h2, t, has0, has3);
      } else {
        f = (1 - t) * f1 + t * f2;
      }
      out[q] = float(f);
      act[q] = need[s * plane + q] || need[(s + 1) * plane + q];
    }
  }
  /// The output volume, and which of its voxels hold distances (`active`).
  Volume<float> volume(std::vector<char>& active) {
    outputPlanes();
    Volume<float> vol(nx, ny, int64_t(NZ), {hx, hy, dz}, {x0, y0, Z.front()});
    active.assign(plane * NZ, 0);
    tbb::parallel_for(size_t(0), NZ,
                      [&](size_t k) { outputPlane(k, vol.data() + k * plane, active.data() + k * plane); });
    st.dense_bytes = vol.bytes();
    return vol;
  }
  /// The output as a sparse grid, a few planes at a time: never the dense volume.
  SparseVolume sparse() {
    outputPlanes();
    FieldGrid grid({hx, hy, dz}, {x0, y0, Z.front()}, nx, ny, float(B));
    // Planes computed in parallel, then written in order; a batch is one layer of leaves (8
    // planes), pruned once written, so uniform inside leaves become tiles before the next.
    constexpr size_t kBatch = 8;
    std::vector<float> out(plane * kBatch);
    std::vector<char> act(plane * kBatch);
    for (size_t k0 = 0; k0 < NZ; k0 += kBatch) {
      const size_t n = std::min(kBatch, NZ - k0);
      tbb::parallel_for(size_t(0), n,
                        [&](size_t d) { outputPlane(k0 + d, out.data() + d * plane, act.data() + d * plane); });
      for (size_t d = 0; d < n; ++d) grid.addPlane(int64_t(k0 + d), out.data() + d * plane, act.data() + d * plane);
      grid.prune();
    }
    const VdbFieldInfo info = grid.info();
    st.vdb_active_voxels = info.active_voxels;
    st.vdb_bytes = info.bytes;
    return grid.finish(opt.vdb_path);
  }

  size_t idx(int64_t i, int64_t j, int64_t p) const { return (size_t(p) * ny + size_t(j)) * nx + size_t(i); }

  const FieldOptions& opt;
  ContourStack stack;
  FieldStats st;
  double x0 = 0, y0 = 0, x1 = 0, y1 = 0, hx = 0, hy = 0;
  int nx = 0, ny = 0;
  size_t ns = 0, P = 0, plane = 0;
  bool caps = false;
  std::vector<double> Z;
  std::vector<int> sliceOf;  ///< plane -> slice index, -1 for a cap plane
  double gapLo = 0, gapHi = 0;
  std::vector<SliceWork> work;
  std::vector<int8_t> state;
  std::vector<char> need;
  std::vector<std::vector<float>> dist;  ///< per slice plane: its band points' values, in point order
  std::vector<float> capVal[2];          ///< the cap planes' values (every point)
  mutable tbb::enumerable_thread_specific<std::array<std::vector<float>, 4>> scratch;  ///< outputPlane's planes
  double B = 0;                                                                        ///< |value| outside the band
  bool even = true;                                                                    ///< slices evenly spaced
  size_t NZ = 0;                                                                       ///< output planes
  double dz = 0;
};

}  // namespace

namespace {

/// Every phase up to the values of the slice and cap planes.
void buildPlanes(FieldBuild& b) {
  b.checkInput();
  b.grid();
  b.planes();
  b.slices();
  b.band();
  b.values();
  b.capPlanes();
}

}  // namespace

Volume<float> buildField(const ContourStack& input, const FieldOptions& opt, FieldStats* stats_out) {
  FieldBuild b(input, opt);
  buildPlanes(b);
  std::vector<char> active;
  Volume<float> vol = b.volume(active);
  FieldStats& st = b.st;
  if (opt.vdb) {
    VdbFieldInfo info = storeThroughVdb(vol, active, float(b.B), opt.vdb_path);
    st.vdb_active_voxels = info.active_voxels;
    st.vdb_bytes = info.bytes;
  }
  if (stats_out) *stats_out = st;
  return vol;
}

SparseVolume buildSparseField(const ContourStack& input, const FieldOptions& opt, FieldStats* stats_out) {
  FieldBuild b(input, opt);
  buildPlanes(b);
  SparseVolume v = b.sparse();
  if (stats_out) *stats_out = b.st;
  return v;
}

}  // namespace voxlab::contour
