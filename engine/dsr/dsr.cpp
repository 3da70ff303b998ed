// Direct surface rendering (§4.4), the intersection buffer and cutting (§4.5), and the voxel
// shading methods (§4.2–4.3). See dsr.h.
#include "dsr/dsr.h"

#include <tbb/parallel_for.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>

#include "core/cancel.h"
#include "core/progress.h"
#include "core/error.h"

namespace voxlab::dsr {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

/// A ray in index space: p(t) = o + d t, t the world distance of the camera ray.
struct IRay {
  double o[3], d[3];
  double t0 = 0, t1 = -1;
  int entry_axis = -1;  // slab axis that set t0 (-1: the ray starts inside)
};

IRay toIndex(const Volume<float>& vol, const Ray& r, double lo_off, double hi_off) {
  IRay ir;
  const Vec3 o = vol.worldToIndex(r.origin);
  const Vec3 s = vol.spacing();
  const double n[3] = {double(vol.nx()), double(vol.ny()), double(vol.nz())};
  ir.t0 = r.tmin;
  ir.t1 = r.tmax;
  for (int a = 0; a < 3; ++a) {
    ir.o[a] = o[a];
    ir.d[a] = r.dir[a] / s[a];
    const double lo = lo_off, hi = n[a] - 1 + hi_off;
    if (ir.d[a] == 0) {
      if (ir.o[a] < lo || ir.o[a] > hi) { ir.t1 = -1; ir.t0 = 0; return ir; }
      continue;
    }
    double ta = (lo - ir.o[a]) / ir.d[a], tb = (hi - ir.o[a]) / ir.d[a];
    if (ta > tb) std::swap(ta, tb);
    if (ta > ir.t0) { ir.t0 = ta; ir.entry_axis = a; }
    ir.t1 = std::min(ir.t1, tb);
  }
  return ir;
}

/// Trilinear value at local (u, v, w) of a cell's corners (bit 0 = x, 1 = y, 2 = z).
inline double trilin(const double c[8], double u, double v, double w) {
  const double c00 = c[0] * (1 - u) + c[1] * u, c10 = c[2] * (1 - u) + c[3] * u;
  const double c01 = c[4] * (1 - u) + c[5] * u, c11 = c[6] * (1 - u) + c[7] * u;
  const double c0 = c00 * (1 - v) + c10 * v, c1 = c01 * (1 - v) + c11 * v;
  return c0 * (1 - w) + c1 * w;
}

/// Sign changes of the cubic through y0..y3 at s = 0, 1/3, 2/3, 1 (g >= 0 inside), in order.
int cubicCrossings(const double y[4], double roots[3]) {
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
        if (fm == 0) { lo = hi = m; break; }
        if ((fm >= 0) == lo_in) {
          lo = m; flo = fm;
          if (side == -1) fhi *= 0.5;
          side = -1;
        } else {
          hi = m; fhi = fm;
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

/// Traverses the cells of the volume along `r` (Amanatides & Woo) with the transverse bit volume
/// (`words`, `cy` rows per slab, `wpr` words per row). A non-transverse cell costs the bit test and
/// the step (all state in registers: per axis the next boundary t, the step and the bit address
/// kept incrementally); for transverse cells calls
/// cell(c, t_in, t_out, entry_axis, exit_axis, step, contiguous) -> bool stop, `contiguous` telling
/// whether the previous cell was transverse too (its exit value is this cell's entry value).
template <class F>
bool traverseCells(const IRay& r, const int64_t lo[3], const int64_t hi[3], const uint64_t* words, int64_t cy, int64_t wpr,
                   uint64_t& cells_out, F&& cell) {
  if (!(r.t0 <= r.t1)) return false;
  int64_t c[3];
  int step[3];
  double tmax[3], tdelta[3];
  for (int a = 0; a < 3; ++a) {
    const double p = r.o[a] + r.d[a] * r.t0;
    c[a] = std::clamp<int64_t>(int64_t(std::floor(p)), lo[a], hi[a]);
    if (r.d[a] > 0) { step[a] = 1; tmax[a] = (double(c[a] + 1) - r.o[a]) / r.d[a]; tdelta[a] = 1 / r.d[a]; }
    else if (r.d[a] < 0) { step[a] = -1; tmax[a] = (double(c[a]) - r.o[a]) / r.d[a]; tdelta[a] = -1 / r.d[a]; }
    else { step[a] = 0; tmax[a] = kInf; tdelta[a] = kInf; }
  }
  int64_t i = c[0], j = c[1], k = c[2];
  const int64_t si = step[0], sj = step[1], sk = step[2];
  const int64_t l0i = lo[0], l0j = lo[1], l0k = lo[2], li = hi[0], lj = hi[1], lk = hi[2];
  double tx = tmax[0], ty = tmax[1], tz = tmax[2];
  const double dx = tdelta[0], dy = tdelta[1], dz = tdelta[2];
  int64_t row = (k * cy + j) * wpr;              // word index of the cell row (j, k)
  const int64_t drow_j = sj * wpr, drow_k = sk * cy * wpr;
  const double t1 = r.t1;
  double t_in = r.t0;
  int entry = r.entry_axis;
  bool contiguous = false, stopped = false;
  uint64_t cells = 0;
  for (;;) {
    const int ax = tx < ty ? (tx < tz ? 0 : 2) : (ty < tz ? 1 : 2);
    const double tnext = ax == 0 ? tx : (ax == 1 ? ty : tz);
    ++cells;
    if ((words[size_t(row + (i >> 6))] >> (i & 63)) & 1u) {
      double t_out = tnext;
      int exit_axis = ax;
      if (t_out >= t1) { t_out = t1; exit_axis = -1; }
      const int64_t cc[3] = {i, j, k};
      if (cell(cc, t_in, t_out, entry, exit_axis, step, contiguous)) { stopped = true; break; }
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
      tx += dx;
    } else if (ax == 1) {
      j += sj;
      if (j < l0j || j > lj) break;
      row += drow_j;
      ty += dy;
    } else {
      k += sk;
      if (k < l0k || k > lk) break;
      row += drow_k;
      tz += dz;
    }
  }
  cells_out += cells;
  return stopped;
}

/// The octree option, as a two-level hierarchy: Amanatides–Woo over blocks of B³ cells (a
/// block bit: any transverse cell inside), and in every non-empty block the cell traversal
/// restarted at the block's entry point and confined to the block.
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
    if (r.d[a] > 0) { step[a] = 1; tmax[a] = (double((b[a] + 1) * B) - r.o[a]) / r.d[a]; tdelta[a] = double(B) / r.d[a]; }
    else if (r.d[a] < 0) { step[a] = -1; tmax[a] = (double(b[a] * B) - r.o[a]) / r.d[a]; tdelta[a] = -double(B) / r.d[a]; }
    else { step[a] = 0; tmax[a] = kInf; tdelta[a] = kInf; }
  }
  double t_in = r.t0;
  int entry = r.entry_axis;
  uint64_t blocks = 0;
  for (;;) {
    const int ax = tmax[0] < tmax[1] ? (tmax[0] < tmax[2] ? 0 : 2) : (tmax[1] < tmax[2] ? 1 : 2);
    ++blocks;
    if (bits.block(b[0], b[1], b[2])) {
      IRay sub = r;
      sub.t0 = t_in;
      sub.t1 = std::min(tmax[ax], r.t1);
      sub.entry_axis = entry;
      int64_t lo[3], hi[3];
      for (int a = 0; a < 3; ++a) { lo[a] = b[a] * B; hi[a] = std::min(b[a] * B + B - 1, n[a] - 2); }
      if (traverseCells(sub, lo, hi, bits.words(), bits.rowsPerSlab(), bits.wordsPerRow(), cells_out, cell)) break;
    }
    if (tmax[ax] >= r.t1) break;
    b[ax] += step[ax];
    if (b[ax] < 0 || b[ax] >= nb[ax]) break;
    t_in = tmax[ax];
    tmax[ax] += tdelta[ax];
    entry = ax;
  }
  blocks_out += blocks;
}

/// One surface crossing found in a cell.
struct Crossing {
  double t;
  double u[3];     // local position in the cell
  uint16_t surface;
};

/// Finds the crossings of one ray with the iso-surfaces of `taus` (§4.4.2 linear rule or exact).
class CellTracer {
 public:
  CellTracer(const Volume<float>& vol, const TransverseBits& bits, const std::vector<double>& taus, Intersection mode,
             Traversal traversal = Traversal::plain)
      : vol_(vol), v_(vol.data()), bits_(bits), taus_(taus), mode_(mode), traversal_(traversal) {
    n_[0] = vol.nx(); n_[1] = vol.ny(); n_[2] = vol.nz();
    sy_ = size_t(vol.nx());
    sz_ = size_t(vol.nx() * vol.ny());
  }

  /// Calls hit(const Crossing&) -> bool stop for every crossing along the ray, front to back.
  template <class H>
  void trace(const IRay& r, DsrStats& st, H&& hit) {
    double fin = 0;
    const uint64_t* words = bits_.words();
    const int64_t cy = bits_.rowsPerSlab(), wpr = bits_.wordsPerRow();
    uint64_t tested = 0;
    auto body = [&](const int64_t c[3], double t_in, double t_out, int entry, int exit_axis, const int step[3], bool fin_valid) {
      ++tested;
      double cv[8];
      const size_t base = size_t(c[0]) + size_t(c[1]) * sy_ + size_t(c[2]) * sz_;
      for (int q = 0; q < 8; ++q)
        cv[q] = v_[base + ((q & 1) ? 1 : 0) + ((q & 2) ? sy_ : 0) + ((q & 4) ? sz_ : 0)];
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
      for (int q = 1; q < 8; ++q) { mn = std::min(mn, cv[q]); mx = std::max(mx, cv[q]); }
      for (size_t s = 0; s < taus_.size(); ++s) {
        const double tau = taus_[s];
        if (!(mn < tau && tau <= mx)) continue;  // not transverse for this threshold (inside: >= tau)
        if (mode_ == Intersection::linear) {
          if ((fa >= tau) == (fb >= tau)) continue;  // the span is not transverse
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
                                  (found[b].t == found[b - 1].t && found[b].surface < found[b - 1].surface)); --b)
          std::swap(found[b], found[b - 1]);
      for (int k = 0; k < nf; ++k) {
        ++st.intersections;
        cell_[0] = c[0]; cell_[1] = c[1]; cell_[2] = c[2];
        if (hit(found[k])) return true;
      }
      return false;
    };
    if (traversal_ == Traversal::blocks) {
      traverseBlocks(r, n_, bits_, st.blocks_visited, st.cells_visited, body);
    } else {
      const int64_t lo[3] = {0, 0, 0}, hi[3] = {n_[0] - 2, n_[1] - 2, n_[2] - 2};
      traverseCells(r, lo, hi, words, cy, wpr, st.cells_visited, body);
    }
    st.transverse_tested += tested;
  }

  /// Outward unit normal at a crossing of the last cell: −(trilinear blend of the eight
  /// central-difference gradients).
  Vec3 normal(const Crossing& x) const {
    Vec3 g;
    for (int q = 0; q < 8; ++q) {
      const int64_t a = cell_[0] + (q & 1), b = cell_[1] + ((q >> 1) & 1), e = cell_[2] + ((q >> 2) & 1);
      const double wt = ((q & 1) ? x.u[0] : 1 - x.u[0]) * (((q >> 1) & 1) ? x.u[1] : 1 - x.u[1]) *
                        (((q >> 2) & 1) ? x.u[2] : 1 - x.u[2]);
      g += vol_.gradient(a, b, e) * wt;
    }
    return -normalize(g);
  }

 private:
  const Volume<float>& vol_;
  const float* v_;
  const TransverseBits& bits_;
  const std::vector<double>& taus_;
  Intersection mode_;
  Traversal traversal_;
  int64_t n_[3];
  size_t sy_, sz_;
  int64_t cell_[3] = {0, 0, 0};
};

void checkVolume(const Volume<float>& vol) {
  if (vol.nx() < 2 || vol.ny() < 2 || vol.nz() < 2)
    throw InputError("direct surface rendering needs at least 2 voxels along every axis, got " +
                     std::to_string(vol.nx()) + "x" + std::to_string(vol.ny()) + "x" + std::to_string(vol.nz()));
}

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
  gx[0] = float(N.x); gx[1] = float(N.y); gx[2] = float(N.z); gx[3] = 1.0f; gx[4] = depth;
}

}  // namespace

float shadeIntensity(const Shading& s, const Vec3& N, const Vec3& V, double z0, double zmax, bool no_normal) {
  const volren::Lighting& l = s.light;
  double I;
  if (no_normal) {
    I = l.Ia * l.ka + l.Ip * (l.kd + l.ks);  // §4.3.2: cos θ = cosⁿα = 1
  } else {
    I = volren::phongHeadlight(l, N, V);
  }
  I = std::clamp(I, 0.0, 1.0);
  if (s.depth_cue && zmax > 0) {
    const double s0 = std::clamp((zmax - z0) / zmax, 0.0, 1.0);
    I = s0 * I + (1 - s0) * s.Idc;
  }
  return float(I);
}

float shadeIntensityLight(const Shading& s, const Vec3& N0, const Vec3& V, const Vec3& L, double z0, double zmax) {
  const volren::Lighting& l = s.light;
  double I;
  if (N0 == Vec3{0, 0, 0}) {
    I = l.Ia * l.ka + l.Ip * l.kd;
  } else {
    const Vec3 N = dot(N0, V) < 0 ? -N0 : N0;
    const double ct = std::max(0.0, dot(N, L));
    const Vec3 R = N * (2 * dot(N, L)) - L;
    const double ca = ct > 0 ? std::max(0.0, dot(R, V)) : 0.0;
    I = l.Ia * l.ka + l.Ip * (l.kd * ct + l.ks * std::pow(ca, l.n));
  }
  I = std::clamp(I, 0.0, 1.0);
  if (s.depth_cue && zmax > 0) {
    const double s0 = std::clamp((zmax - z0) / zmax, 0.0, 1.0);
    I = s0 * I + (1 - s0) * s.Idc;
  }
  return float(I);
}

namespace {
struct DRange {
  double near, far;
};
}  // namespace

DepthRange depthRange(const std::vector<Plane>& planes, const Ray& ray, double max_depth) {
  DRange r{0, max_depth};
  for (const Plane& pl : planes) {
    const double rn = dot(ray.dir, pl.n);
    const double c0 = pl.eval(ray.origin);
    if (rn == 0) {
      if (c0 < 0) { r.near = max_depth; r.far = 0; }
      continue;
    }
    const double t = -c0 / rn;
    if (rn > 0) r.near = std::max(r.near, t);
    else r.far = std::min(r.far, t);
  }
  return {float(r.near), float(r.far)};
}

std::vector<DepthRange> depthBuffers(const Camera& cam, const std::vector<Plane>& planes, double max_depth) {
  const int w = cam.width(), h = cam.height();
  std::vector<DepthRange> out(size_t(w) * size_t(h), DepthRange{0, float(max_depth)});
  if (planes.empty()) return out;
  if (cam.projection() != Projection::Orthographic) {
    tbb::parallel_for(0, h, [&](int y) {
      for (int x = 0; x < w; ++x) out[size_t(y) * size_t(w) + size_t(x)] = depthRange(planes, cam.ray(x, y), max_depth);
    });
    return out;
  }
  // Orthographic: one direction; the origin of pixel (x, y) is o00 + x·ox + y·oy, so every plane's
  // C(origin) is affine in (x, y) and each plane's depth is a multiply-add per pixel.
  const Ray r00 = cam.ray(0, 0);
  const Vec3 ox = cam.ray(1, 0).origin - r00.origin, oy = cam.ray(0, 1).origin - r00.origin;
  struct P {
    double c0, cx, cy, rn;
  };
  std::vector<P> ps;
  for (const Plane& pl : planes) ps.push_back({pl.eval(r00.origin), dot(pl.n, ox), dot(pl.n, oy), dot(pl.n, r00.dir)});
  tbb::parallel_for(0, h, [&](int y) {
    for (int x = 0; x < w; ++x) {
      DRange r{0, max_depth};
      for (const P& p : ps) {
        const double c = p.c0 + double(x) * p.cx + double(y) * p.cy;
        if (p.rn == 0) {
          if (c < 0) { r.near = max_depth; r.far = 0; }
          continue;
        }
        const double t = -c / p.rn;
        if (p.rn > 0) r.near = std::max(r.near, t);
        else r.far = std::min(r.far, t);
      }
      out[size_t(y) * size_t(w) + size_t(x)] = {float(r.near), float(r.far)};
    }
  });
  return out;
}

namespace {
std::pair<double, double> depthSpan(const Camera& cam, const Vec3& lo, const Vec3& hi) {
  double mn = kInf, mx = 0;
  for (int q = 0; q < 8; ++q) {
    const Vec3 p{(q & 1) ? hi.x : lo.x, (q & 2) ? hi.y : lo.y, (q & 4) ? hi.z : lo.z};
    const double d = cam.projection() == Projection::Orthographic ? dot(p - cam.eye(), cam.forward()) : length(p - cam.eye());
    mx = std::max(mx, d);
    mn = std::min(mn, d);
  }
  return {std::max(0.0, mn), mx};
}
}  // namespace

double maxDepth(const Camera& cam, const Vec3& lo, const Vec3& hi) { return depthSpan(cam, lo, hi).second; }

DepthCue depthCue(const Camera& cam, const Vec3& lo, const Vec3& hi) {
  const auto [mn, mx] = depthSpan(cam, lo, hi);
  return {mn, mx - mn};
}

Vec3 colourMap(ColourMap m, double t) {
  t = std::clamp(std::isfinite(t) ? t : 0.0, 0.0, 1.0);
  if (m == ColourMap::grey) return {t, t, t};
  const double h = (1 - t) * 240.0 / 60.0;  // hue sector, blue (240°) to red (0°)
  const int i = std::min(int(h), 3);
  const double f = h - i;
  switch (i) {
    case 0: return {1, f, 0};       // red -> yellow
    case 1: return {1 - f, 1, 0};   // yellow -> green
    case 2: return {0, 1, f};       // green -> cyan
    default: return {0, 1 - f, 1};  // cyan -> blue
  }
}

DsrStats& DsrStats::operator+=(const DsrStats& o) {
  rays += o.rays; rays_in_box += o.rays_in_box; cells_visited += o.cells_visited;
  transverse_tested += o.transverse_tested; face_values += o.face_values; intersections += o.intersections;
  normals += o.normals; hit_pixels += o.hit_pixels; blocks_visited += o.blocks_visited;
  reflected_rays += o.reflected_rays; texture_samples += o.texture_samples;
  return *this;
}

VoxelStats& VoxelStats::operator+=(const VoxelStats& o) {
  rays += o.rays; voxels_visited += o.voxels_visited; hit_pixels += o.hit_pixels; normals += o.normals;
  return *this;
}

TransverseBits::TransverseBits(const Volume<float>& v, const std::vector<double>& thresholds) {
  checkVolume(v);
  cx_ = v.nx() - 1; cy_ = v.ny() - 1; cz_ = v.nz() - 1;
  wpr_ = (cx_ + 63) / 64;
  words_.assign(size_t(wpr_ * cy_ * cz_), 0);
  const float* d = v.data();
  const size_t sy = size_t(v.nx()), sz = size_t(v.nx() * v.ny());
  std::vector<uint64_t> counts(size_t(cz_), 0);
  tbb::parallel_for(int64_t(0), cz_, [&](int64_t k) {
    uint64_t cnt = 0;
    for (int64_t j = 0; j < cy_; ++j) {
      uint64_t* row = &words_[size_t((k * cy_ + j) * wpr_)];
      const size_t b = size_t(j) * sy + size_t(k) * sz;
      for (int64_t i = 0; i < cx_; ++i) {
        const size_t q = b + size_t(i);
        const float c[8] = {d[q], d[q + 1], d[q + sy], d[q + sy + 1], d[q + sz], d[q + sz + 1], d[q + sz + sy], d[q + sz + sy + 1]};
        float mn = c[0], mx = c[0];
        for (int e = 1; e < 8; ++e) { mn = std::min(mn, c[e]); mx = std::max(mx, c[e]); }
        bool t = false;
        for (double tau : thresholds) t = t || (double(mn) < tau && tau <= double(mx));
        if (t) { row[i >> 6] |= uint64_t(1) << (i & 63); ++cnt; }
      }
    }
    counts[size_t(k)] = cnt;
  });
  for (uint64_t c : counts) count_ += c;
  bx_ = (cx_ + kBlock - 1) / kBlock;
  by_ = (cy_ + kBlock - 1) / kBlock;
  bz_ = (cz_ + kBlock - 1) / kBlock;
  blocks_.assign(size_t(bx_ * by_ * bz_), 0);
  for (int64_t k = 0; k < cz_; ++k)
    for (int64_t j = 0; j < cy_; ++j) {
      const uint64_t* row = &words_[size_t((k * cy_ + j) * wpr_)];
      for (int64_t w = 0; w < wpr_; ++w)
        for (uint64_t bitsw = row[w]; bitsw; bitsw &= bitsw - 1) {
          const int64_t i = w * 64 + __builtin_ctzll(bitsw);
          blocks_[size_t(((k / kBlock) * by_ + j / kBlock) * bx_ + i / kBlock)] = 1;
        }
    }
}

RenderResult render(const Volume<float>& vol, const Camera& cam, const DsrOptions& opt, DsrStats* stats) {
  checkVolume(vol);
  TransverseBits bits(vol, {opt.threshold});
  return render(vol, bits, cam, opt, stats);
}

RenderResult render(const Volume<float>& vol, const TransverseBits& bits, const Camera& cam, const DsrOptions& opt,
                    DsrStats* stats) {
  checkVolume(vol);
  const int w = cam.width(), h = cam.height();
  RenderResult res{Image(w, h, true), Image(w, h, true)};
  const double zmax = maxDepth(cam, vol.worldMin(), vol.worldMax());
  const DepthCue cue = depthCue(cam, vol.worldMin(), vol.worldMax());
  const std::vector<double> taus{opt.threshold};
  std::vector<DepthRange> ranges;
  if (!opt.planes.empty()) ranges = depthBuffers(cam, opt.planes, zmax);
  float* img = res.image.pixel(0, 0);
  float* geo = res.geometry.pixel(0, 0);
  const double tex_span = opt.texture_hi - opt.texture_lo;
  auto surfaceColour = [&](const Vec3& p_world, DsrStats& ts) {
    if (!opt.texture) return opt.shading.colour;
    ++ts.texture_samples;
    const double t = tex_span != 0 ? (opt.texture->sampleWorld(p_world) - opt.texture_lo) / tex_span : 0.0;
    return cmul(colourMap(opt.colour_map, t), opt.shading.colour);
  };
  const Vec3 blo = vol.worldMin(), bhi = vol.worldMax();
  // A ray that leaves the box through a mirrored face is reflected back into it (§4.4.3).
  auto reflect = [&](const Ray& primary, const IRay& ir0, CellTracer& tracer, DsrStats& ts, float* px) {
    Ray r = primary;
    IRay ir = ir0;
    Vec3 acc{0, 0, 0}, weight{1, 1, 1};
    bool any = false;
    for (int b = 0; b < opt.mirror_bounces; ++b) {
      // exit face: the slab that ends the clipped segment
      int axis = -1;
      double best = kInf;
      for (int a = 0; a < 3; ++a) {
        if (r.dir[a] == 0) continue;
        const double te = ((r.dir[a] > 0 ? bhi[a] : blo[a]) - r.origin[a]) / r.dir[a];
        if (te < best) { best = te; axis = a; }
      }
      if (axis < 0) break;
      const int side = r.dir[axis] > 0 ? 1 : -1;
      const Mirror* m = nullptr;
      for (const Mirror& mm : opt.mirrors)
        if (mm.axis == axis && mm.side == side) m = &mm;
      if (!m) break;
      any = true;
      const double te = ir.t1;
      Vec3 p = r.origin + r.dir * te;
      p[axis] = side > 0 ? bhi[axis] : blo[axis];
      const double base = std::clamp(opt.shading.light.Ia * opt.shading.light.ka, 0.0, 1.0);
      acc += cmul(weight, m->colour) * ((1 - m->reflectivity) * base);
      weight = cmul(weight, m->colour) * m->reflectivity;
      Vec3 d = r.dir;
      d[axis] = -d[axis];
      r = Ray{p, d, 0, kInf};
      ir = toIndex(vol, r, 0, 0);
      ++ts.reflected_rays;
      if (!(ir.t0 <= ir.t1)) break;
      bool hit = false;
      tracer.trace(ir, ts, [&](const Crossing& c) {
        const Vec3 N = tracer.normal(c);
        ++ts.normals;
        // depth-cued by the distance behind the mirror (a mirror shows what lies before it)
        const float I = shadeIntensity(opt.shading, N, -r.dir, c.t, cue.span);
        acc += cmul(weight, surfaceColour(r.origin + r.dir * c.t, ts)) * double(I);
        hit = true;
        return true;
      });
      if (hit) break;
    }
    if (!any) return;
    px[0] = float(acc.x); px[1] = float(acc.y); px[2] = float(acc.z); px[3] = 1.0f;
  };
  DsrStats st = forTiles<DsrStats>(w, h, opt.tile, [&](int x0, int y0, int x1, int y1, DsrStats& ts) {
    CellTracer tracer(vol, bits, taus, opt.intersection, opt.traversal);
    for (int y = y0; y < y1; ++y)
      for (int x = x0; x < x1; ++x) {
        const size_t pix = size_t(y) * size_t(w) + size_t(x);
        float* px = img + 5 * pix;
        float* gx = geo + 5 * pix;
        writeMiss(px);
        writeMiss(gx);
        ++ts.rays;
        const Ray ray = cam.ray(x, y);
        const IRay ir = toIndex(vol, ray, 0, 0);
        if (!(ir.t0 <= ir.t1)) continue;
        ++ts.rays_in_box;
        const DepthRange range = ranges.empty() ? DepthRange{0, float(zmax)} : ranges[pix];
        const bool cut = !ranges.empty();
        bool hit = false;
        tracer.trace(ir, ts, [&](const Crossing& c) {
          const float depth = float(c.t);
          if (cut) {
            if (depth > range.far) return true;
            if (!range.keeps(depth)) return false;
          }
          const Vec3 N = tracer.normal(c);
          ++ts.normals;
          const float I = shadeIntensity(opt.shading, N, -ray.dir, double(depth) - cue.front, cue.span);
          writeHit(px, I, surfaceColour(ray.origin + ray.dir * c.t, ts), depth);
          writeGeometry(gx, N, depth);
          ++ts.hit_pixels;
          hit = true;
          return true;
        });
        if (!hit && !opt.mirrors.empty()) reflect(ray, ir, tracer, ts, px);
      }
  });
  st.transverse_cells = bits.count();
  st.bit_volume_bytes = bits.bytes();
  if (stats) *stats = st;
  return res;
}

IntersectionBuffer castBuffer(const Volume<float>& vol, const Camera& cam, const BufferOptions& opt, DsrStats* stats) {
  checkVolume(vol);
  if (opt.thresholds.empty()) throw InputError("cut.buffer: at least one threshold is needed");
  if (opt.thresholds.size() > 65535) throw InputError("cut.buffer: at most 65535 thresholds");
  const int w = cam.width(), h = cam.height();
  TransverseBits bits(vol, opt.thresholds);
  const DepthCue cue = depthCue(cam, vol.worldMin(), vol.worldMax());
  const int tile = std::max(opt.tile, 1);
  const int tx = (w + tile - 1) / tile, ty = (h + tile - 1) / tile;
  struct TileOut {
    std::vector<BufferEntry> e;
    std::vector<uint32_t> count;  // per pixel of the tile, row-major within the tile
  };
  std::vector<TileOut> tiles(size_t(tx) * size_t(ty));
  DsrStats st = forTiles<DsrStats>(w, h, tile, [&](int x0, int y0, int x1, int y1, DsrStats& ts) {
    TileOut& out = tiles[size_t(y0 / tile) * size_t(tx) + size_t(x0 / tile)];
    out.count.assign(size_t(x1 - x0) * size_t(y1 - y0), 0);
    CellTracer tracer(vol, bits, opt.thresholds, opt.intersection);
    size_t q = 0;
    for (int y = y0; y < y1; ++y)
      for (int x = x0; x < x1; ++x, ++q) {
        ++ts.rays;
        const Ray ray = cam.ray(x, y);
        const IRay ir = toIndex(vol, ray, 0, 0);
        if (!(ir.t0 <= ir.t1)) continue;
        ++ts.rays_in_box;
        uint32_t k = 0;
        tracer.trace(ir, ts, [&](const Crossing& c) {
          const Vec3 N = tracer.normal(c);
          ++ts.normals;
          BufferEntry e;
          e.depth = float(c.t);
          e.intensity = shadeIntensity(opt.shading, N, -ray.dir, double(e.depth) - cue.front, cue.span);
          for (int a = 0; a < 3; ++a) e.n[a] = int16_t(std::lround(std::clamp(N[a], -1.0, 1.0) * 32767));
          e.surface = c.surface;
          out.e.push_back(e);
          ++k;
          return false;
        });
        out.count[q] = k;
        if (k) ++ts.hit_pixels;
      }
  });
  IntersectionBuffer buf;
  buf.width = w;
  buf.height = h;
  buf.thresholds = opt.thresholds;
  buf.shading = opt.shading;
  buf.cue_front = cue.front;
  buf.cue_span = cue.span;
  buf.offsets.assign(size_t(w) * size_t(h) + 1, 0);
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      const TileOut& t = tiles[size_t(y / tile) * size_t(tx) + size_t(x / tile)];
      const int tw = std::min(tile, w - (x / tile) * tile);
      const size_t q = size_t(y % tile) * size_t(tw) + size_t(x % tile);
      buf.offsets[size_t(y) * size_t(w) + size_t(x) + 1] = t.count[q];
    }
  for (size_t i = 1; i < buf.offsets.size(); ++i) buf.offsets[i] += buf.offsets[i - 1];
  buf.entries.resize(buf.offsets.back());
  tbb::parallel_for(0, tx * ty, [&](int ti) {
    const TileOut& t = tiles[size_t(ti)];
    const int x0 = (ti % tx) * tile, y0 = (ti / tx) * tile;
    const int x1 = std::min(x0 + tile, w), y1 = std::min(y0 + tile, h);
    size_t src = 0, q = 0;
    for (int y = y0; y < y1; ++y)
      for (int x = x0; x < x1; ++x, ++q) {
        const size_t dst = buf.offsets[size_t(y) * size_t(w) + size_t(x)];
        std::copy(t.e.begin() + long(src), t.e.begin() + long(src + t.count[q]), buf.entries.begin() + long(dst));
        src += t.count[q];
      }
  });
  st.transverse_cells = bits.count();
  st.bit_volume_bytes = bits.bytes();
  if (stats) *stats = st;
  return buf;
}

namespace {
/// The comparisons of §4.5.3: the first entry with Dnear <= depth <= Dfar, or null.
template <class Draw, class Miss>
void extractLoop(const IntersectionBuffer& buf, const std::vector<DepthRange>* near_far, ExtractStats* stats, Draw&& draw,
                 Miss&& miss) {
  const uint32_t* off = buf.offsets.data();
  const BufferEntry* ent = buf.entries.data();
  const size_t npix = size_t(buf.width) * size_t(buf.height);
  ExtractStats es;
  if (!near_far) {
    for (size_t p = 0; p < npix; ++p) {
      if (off[p] != off[p + 1]) { draw(p, ent[off[p]]); ++es.drawn_pixels; }
      else miss(p);
    }
  } else {
    const DepthRange* nf = near_far->data();
    for (size_t p = 0; p < npix; ++p) {
      const float n = nf[p].near, f = nf[p].far;
      const BufferEntry* e = ent + off[p];
      const BufferEntry* end = ent + off[p + 1];
      for (; e != end; ++e) {
        ++es.comparisons;
        if (e->depth > f) { e = end; break; }
        ++es.comparisons;
        if (e->depth >= n) break;
      }
      if (e != end) { draw(p, *e); ++es.drawn_pixels; }
      else miss(p);
    }
  }
  if (stats) *stats = es;
}
}  // namespace

void extractInto(const IntersectionBuffer& buf, const std::vector<DepthRange>* near_far, const std::vector<Vec3>& colours,
                 Image& out, ExtractStats* stats) {
  if (out.width() != buf.width || out.height() != buf.height || !out.hasDepth())
    throw InputError("extractInto: the image must match the buffer's size and have depth");
  if (near_far && near_far->size() != size_t(buf.width) * size_t(buf.height))
    throw InputError("extractInto: depth buffers of the wrong size");
  float* o = out.pixel(0, 0);
  const Vec3 white{1, 1, 1};
  extractLoop(buf, near_far, stats,
              [&](size_t p, const BufferEntry& x) {
                writeHit(o + 5 * p, x.intensity, x.surface < colours.size() ? colours[x.surface] : white, x.depth);
              },
              [&](size_t p) { writeMiss(o + 5 * p); });
}

void extractRelit(const IntersectionBuffer& buf, const Camera& cam, const std::vector<DepthRange>* near_far,
                  const std::vector<Vec3>& colours, const Vec3& light, Image& out, ExtractStats* stats) {
  if (out.width() != buf.width || out.height() != buf.height || !out.hasDepth() || cam.width() != buf.width ||
      cam.height() != buf.height)
    throw InputError("extractRelit: the image and camera must match the buffer's size (image with depth)");
  if (near_far && near_far->size() != size_t(buf.width) * size_t(buf.height))
    throw InputError("extractRelit: depth buffers of the wrong size");
  const Vec3 L = normalize(light);
  if (L == Vec3{0, 0, 0}) throw InputError("extractRelit: the light direction is zero");
  float* o = out.pixel(0, 0);
  const Vec3 white{1, 1, 1};
  const bool ortho = cam.projection() == Projection::Orthographic;
  const Vec3 Vortho = -cam.forward();
  const int w = buf.width;
  extractLoop(buf, near_far, stats,
              [&](size_t p, const BufferEntry& x) {
                const Vec3 V = ortho ? Vortho : -cam.ray(double(p % size_t(w)), double(p / size_t(w))).dir;
                const Vec3 N = normalize(Vec3{double(x.n[0]), double(x.n[1]), double(x.n[2])});
                const float I = shadeIntensityLight(buf.shading, N, V, L, double(x.depth) - buf.cue_front, buf.cue_span);
                writeHit(o + 5 * p, I, x.surface < colours.size() ? colours[x.surface] : white, x.depth);
              },
              [&](size_t p) { writeMiss(o + 5 * p); });
}

void extractIntensity(const IntersectionBuffer& buf, const std::vector<DepthRange>* near_far, float* out,
                      ExtractStats* stats) {
  if (near_far && near_far->size() != size_t(buf.width) * size_t(buf.height))
    throw InputError("extractIntensity: depth buffers of the wrong size");
  extractLoop(buf, near_far, stats, [&](size_t p, const BufferEntry& x) { out[p] = x.intensity; },
              [&](size_t p) { out[p] = 0.0f; });
}

Image extractImage(const IntersectionBuffer& buf, const Camera& cam, const std::vector<Plane>& planes,
                   const std::vector<Vec3>& colours, ExtractStats* stats, const std::vector<DepthRange>* near_far) {
  if (cam.width() != buf.width || cam.height() != buf.height) throw InputError("extractImage: camera and buffer sizes differ");
  if (!near_far && !planes.empty())
    throw InputError("extractImage: pass the depth buffers (depthBuffers) for a non-empty plane set");
  Image img(buf.width, buf.height, true);
  extractInto(buf, planes.empty() ? nullptr : near_far, colours, img, stats);
  return img;
}

// --- voxel shading methods ------------------------------------------------------------------

namespace {

struct VoxelHit {
  bool hit = false;
  double t = 0;
  int64_t v[3] = {0, 0, 0};
  int face = -1;     // axis of the face the ray entered through
  int face_dir = 0;  // sign of the ray direction along that axis
};

/// Höhne: every voxel the ray passes (cuberille voxels [i − ½, i + ½]), Amanatides–Woo.
VoxelHit firstVoxel(const Volume<float>& vol, const IRay& r, double tau, uint64_t& visited) {
  VoxelHit hit;
  if (!(r.t0 <= r.t1)) return hit;
  const int64_t n[3] = {vol.nx(), vol.ny(), vol.nz()};
  const float* d = vol.data();
  const size_t sy = size_t(n[0]), sz = size_t(n[0] * n[1]);
  int64_t c[3];
  int step[3];
  double tmax[3], tdelta[3];
  for (int a = 0; a < 3; ++a) {
    const double p = r.o[a] + r.d[a] * r.t0;
    c[a] = std::clamp<int64_t>(int64_t(std::floor(p + 0.5)), 0, n[a] - 1);
    if (r.d[a] > 0) { step[a] = 1; tmax[a] = (double(c[a]) + 0.5 - r.o[a]) / r.d[a]; tdelta[a] = 1 / r.d[a]; }
    else if (r.d[a] < 0) { step[a] = -1; tmax[a] = (double(c[a]) - 0.5 - r.o[a]) / r.d[a]; tdelta[a] = -1 / r.d[a]; }
    else { step[a] = 0; tmax[a] = kInf; tdelta[a] = kInf; }
  }
  // register-resident stepping, as traverseCells
  int64_t i = c[0], j = c[1], k = c[2];
  const int64_t si = step[0], sj = step[1], sk = step[2];
  double tx = tmax[0], ty = tmax[1], tz = tmax[2];
  const double dx = tdelta[0], dy = tdelta[1], dz = tdelta[2];
  const int64_t djs = int64_t(sy) * sj, dks = int64_t(sz) * sk;
  int64_t q = i + j * int64_t(sy) + k * int64_t(sz);
  const float ftau = float(tau);
  const bool exact_tau = double(ftau) == tau;
  double t_in = r.t0;
  int entry = r.entry_axis;
  uint64_t count = 0;
  for (;;) {
    ++count;
    const float v = d[size_t(q)];
    if (exact_tau ? v >= ftau : double(v) >= tau) {
      hit.hit = true;
      hit.t = t_in;
      hit.v[0] = i; hit.v[1] = j; hit.v[2] = k;
      hit.face = entry;
      hit.face_dir = entry >= 0 ? step[entry] : 0;
      break;
    }
    const int ax = tx < ty ? (tx < tz ? 0 : 2) : (ty < tz ? 1 : 2);
    const double tnext = ax == 0 ? tx : (ax == 1 ? ty : tz);
    if (tnext >= r.t1) break;
    t_in = tnext;
    entry = ax;
    if (ax == 0) {
      i += si;
      if (i < 0 || i >= n[0]) break;
      q += si;
      tx += dx;
    } else if (ax == 1) {
      j += sj;
      if (j < 0 || j >= n[1]) break;
      q += djs;
      ty += dy;
    } else {
      k += sk;
      if (k < 0 || k >= n[2]) break;
      q += dks;
      tz += dz;
    }
  }
  visited += count;
  return hit;
}

/// Tuy & Tuy: samples every `step` voxels (index-space length), nearest voxel.
VoxelHit firstSample(const Volume<float>& vol, const IRay& r, double tau, double step, uint64_t& visited) {
  VoxelHit hit;
  if (!(r.t0 <= r.t1)) return hit;
  const double dl = std::sqrt(r.d[0] * r.d[0] + r.d[1] * r.d[1] + r.d[2] * r.d[2]);
  const double dt = step / dl;
  const int64_t n[3] = {vol.nx(), vol.ny(), vol.nz()};
  int64_t prev[3] = {-1, -1, -1};
  for (int64_t m = 0;; ++m) {
    const double t = r.t0 + double(m) * dt;
    if (t > r.t1) return hit;
    int64_t c[3];
    for (int a = 0; a < 3; ++a) c[a] = std::clamp<int64_t>(int64_t(std::floor(r.o[a] + r.d[a] * t + 0.5)), 0, n[a] - 1);
    ++visited;
    if (double(vol.at(c[0], c[1], c[2])) >= tau) {
      hit.hit = true;
      hit.t = t;
      for (int a = 0; a < 3; ++a) hit.v[a] = c[a];
      if (m == 0) {
        hit.face = r.entry_axis;
      } else {
        int best = -1;
        int64_t bd = 0;
        for (int a = 0; a < 3; ++a)
          if (std::llabs(c[a] - prev[a]) > bd) { bd = std::llabs(c[a] - prev[a]); best = a; }
        hit.face = best;
      }
      hit.face_dir = hit.face >= 0 ? (r.d[hit.face] > 0 ? 1 : -1) : 0;
      return hit;
    }
    for (int a = 0; a < 3; ++a) prev[a] = c[a];
  }
}

/// Grey-level gradient at a voxel (eqs. 4.11, 4.12, §4.3.6 adaptive), per world unit.
Vec3 greyGradient(const Volume<float>& v, const int64_t c[3], VoxelNormal m) {
  const Vec3 s = v.spacing();
  auto at = [&](int64_t i, int64_t j, int64_t k) { return double(v.clampedAt(i, j, k)); };
  const int64_t i = c[0], j = c[1], k = c[2];
  if (m == VoxelNormal::grey6) return v.gradient(i, j, k);
  if (m == VoxelNormal::grey26) {
    double g[3] = {0, 0, 0};
    for (int b = -1; b <= 1; ++b)
      for (int a = -1; a <= 1; ++a) {
        g[0] += at(i + 1, j + a, k + b) - at(i - 1, j + a, k + b);
        g[1] += at(i + a, j + 1, k + b) - at(i + a, j - 1, k + b);
        g[2] += at(i + a, j + b, k + 1) - at(i + a, j + b, k - 1);
      }
    return {g[0] / (18 * s.x), g[1] / (18 * s.y), g[2] / (18 * s.z)};
  }
  // adaptive: per axis central, or the forward/backward difference towards the lower (both
  // neighbours smaller) or higher (both larger) neighbour.
  Vec3 g;
  const double cv = at(i, j, k);
  for (int a = 0; a < 3; ++a) {
    int64_t lo[3] = {i, j, k}, hi[3] = {i, j, k};
    lo[a] -= 1;
    hi[a] += 1;
    const double vb = at(lo[0], lo[1], lo[2]), vf = at(hi[0], hi[1], hi[2]);
    double d;
    if (vb < cv && vf < cv) d = vf < vb ? vf - cv : cv - vb;
    else if (vb > cv && vf > cv) d = vf > vb ? vf - cv : cv - vb;
    else d = (vf - vb) / 2;
    g[a] = d / s[a];
  }
  return g;
}

}  // namespace

RenderResult renderVoxels(const Volume<float>& vol, const Camera& cam, const VoxelOptions& opt, VoxelStats* stats) {
  if (opt.cast == VoxelCast::sample && !(opt.step > 0)) throw InputError("voxel ray casting: step must be > 0");
  const int w = cam.width(), h = cam.height();
  RenderResult res{Image(w, h, true), Image(w, h, true)};
  const DepthCue cue = depthCue(cam, vol.worldMin(), vol.worldMax());
  std::vector<VoxelHit> hits(size_t(w) * size_t(h));
  std::vector<Ray> rays(size_t(w) * size_t(h));
  VoxelStats st = forTiles<VoxelStats>(w, h, opt.tile, [&](int x0, int y0, int x1, int y1, VoxelStats& ts) {
    for (int y = y0; y < y1; ++y)
      for (int x = x0; x < x1; ++x) {
        const size_t pix = size_t(y) * size_t(w) + size_t(x);
        ++ts.rays;
        rays[pix] = cam.ray(x, y);
        const IRay ir = toIndex(vol, rays[pix], -0.5, 0.5);
        hits[pix] = opt.cast == VoxelCast::voxel ? firstVoxel(vol, ir, opt.threshold, ts.voxels_visited)
                                                 : firstSample(vol, ir, opt.threshold, opt.step, ts.voxels_visited);
        if (hits[pix].hit) ++ts.hit_pixels;
      }
  });
  auto point = [&](int x, int y, Vec3& p) {
    if (x < 0 || y < 0 || x >= w || y >= h) return false;
    const size_t q = size_t(y) * size_t(w) + size_t(x);
    if (!hits[q].hit) return false;
    p = rays[q].origin + rays[q].dir * hits[q].t;
    return true;
  };
  float* img = res.image.pixel(0, 0);
  float* geo = res.geometry.pixel(0, 0);
  std::vector<uint64_t> row_normals(size_t(h), 0);
  tbb::parallel_for(0, h, [&](int y) {
    for (int x = 0; x < w; ++x) {
      const size_t pix = size_t(y) * size_t(w) + size_t(x);
      float* px = img + 5 * pix;
      float* gx = geo + 5 * pix;
      writeMiss(px);
      writeMiss(gx);
      const VoxelHit& hv = hits[pix];
      if (!hv.hit) continue;
      const Vec3 V = -rays[pix].dir;
      Vec3 N;
      bool none = false;
      switch (opt.normal) {
        case VoxelNormal::depth: none = true; break;
        case VoxelNormal::constant:
          if (hv.face >= 0) N[hv.face] = -double(hv.face_dir);
          else N = V;
          break;
        case VoxelNormal::contextual: {
          if (hv.face < 0) { N = V; break; }
          const int a = hv.face;
          const int64_t nf = -hv.face_dir;  // the face's outward normal along axis a
          auto inside = [&](int64_t i, int64_t j, int64_t k) {
            if (i < 0 || j < 0 || k < 0 || i >= vol.nx() || j >= vol.ny() || k >= vol.nz()) return false;
            return double(vol.at(i, j, k)) >= opt.threshold;
          };
          N[a] = double(nf);
          for (int u = 0; u < 3; ++u) {
            if (u == a) continue;
            int g = 0;
            for (int sgn = -1; sgn <= 1; sgn += 2) {
              int64_t w[3] = {hv.v[0], hv.v[1], hv.v[2]};
              w[u] += sgn;
              int64_t f[3] = {w[0], w[1], w[2]};
              f[a] += nf;
              int state;
              if (!inside(w[0], w[1], w[2])) state = 1;       // falls away across this edge
              else if (inside(f[0], f[1], f[2])) state = -1;  // rises: the neighbour in front is inside
              else state = 0;                                 // coplanar neighbouring face
              g += sgn * state;
            }
            N[u] = 0.5 * double(g);
          }
          N = normalize(N);
          break;
        }
        case VoxelNormal::zgradient: {
          Vec3 p0, pl, pr, pu, pd;
          point(x, y, p0);
          const bool l = point(x - 1, y, pl), r = point(x + 1, y, pr), u = point(x, y - 1, pu), dn = point(x, y + 1, pd);
          auto diff = [&](bool hb, const Vec3& b, bool hf, const Vec3& f, Vec3& out) {
            ZDiff m = opt.zdiff;
            if (m == ZDiff::central && !(hb && hf)) m = hf ? ZDiff::forward : ZDiff::backward;
            if (m == ZDiff::forward && !hf) m = ZDiff::backward;
            if (m == ZDiff::backward && !hb) m = hf ? ZDiff::forward : ZDiff::central;
            if (m == ZDiff::central && !(hb && hf)) return false;
            out = m == ZDiff::central ? (f - b) * 0.5 : (m == ZDiff::forward ? f - p0 : p0 - b);
            return true;
          };
          Vec3 tx, ty;
          if (diff(l, pl, r, pr, tx) && diff(u, pu, dn, pd, ty)) {
            N = normalize(cross(tx, ty));
            if (dot(N, V) < 0) N = -N;
          }
          break;
        }
        default: {
          const Vec3 g = greyGradient(vol, hv.v, opt.normal);
          N = -normalize(cmul(g, Vec3{1, 1, 1}));
          break;
        }
      }
      if (!none) ++row_normals[size_t(y)];
      const float depth = float(hv.t);
      const float I = shadeIntensity(opt.shading, N, V, double(depth) - cue.front, cue.span, none);
      writeHit(px, I, opt.shading.colour, depth);
      writeGeometry(gx, none ? Vec3{} : N, depth);
    }
  });
  for (uint64_t n : row_normals) st.normals += n;
  if (stats) *stats = st;
  return res;
}

}  // namespace voxlab::dsr
