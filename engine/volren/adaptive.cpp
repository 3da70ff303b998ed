// Image-space adaptive rendering (thesis §3.5.1). See adaptive.h.
//
// The samplers, tracer, shading and clipping are raycast.cpp's (volren/raycast_impl.h);
// Caster::trace repeats render()'s per-pixel set-up with the same floating-point operations, so
// a traced pixel is bit-identical to render()'s (VolRenAdaptive.EpsilonZeroEqualsRender checks).
#include "volren/adaptive.h"

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <limits>
#include <string>
#include <vector>

#include "core/error.h"
#include "volren/raycast_impl.h"

namespace voxlab::volren {

namespace {

/// Per-ray evaluation with render()'s set-up (the code of render() before its tile loop).
struct Caster {
  const Camera& cam;
  const RenderOptions& opt;
  Ctx c;
  Volume<float> fv;
  std::vector<RGBA> classified;
  uint64_t classified_n = 0;
  Vec3 sp;
  Model m;
  bool levoy = false, with_depth = false, xray = false;
  RGBA bg;
  double corr = 0;

  Caster(const AnyVolume& vol, const TransferFunction& tf, const Camera& cam_, const RenderOptions& opt_)
      : cam(cam_), opt(opt_) {
    if (!(opt.step > 0) || !std::isfinite(opt.step)) throw InputError("volren: step must be > 0");
    if (opt.opacity_correction && !(opt.opacity_reference > 0)) throw InputError("volren: opacity_reference must be > 0");
    if (opt.tile < 1) throw InputError("volren: tile must be >= 1");
    const Index3 dims = dimsOf(vol);
    if (dims[0] < 2 || dims[1] < 2 || dims[2] < 2) throw InputError("volren: every volume dimension must be >= 2");
    m = opt.model;
    xray = m == Model::xray_trapezium || m == Model::xray_simpson;
    if (xray && !(opt.xray_scale > 0))
      throw InputError("volren: adaptive rendering of X-ray models needs xray_scale > 0 (no image-wide normalisation)");
    levoy = m == Model::levoy_f2b || m == Model::levoy_b2f || m == Model::unshaded || m == Model::depth_cue;
    c.opt = &opt;
    c.shaded = m == Model::levoy_f2b || m == Model::levoy_b2f;
    c.uses_rgba = levoy;
    fv = toFloat(vol);
    if (levoy) {
      classified = classifyVoxels(vol, tf);
      classified_n = classified.size();
      c.rgba = classified.data();
    }
    c.val = fv.data();
    sp = fv.spacing();
    for (int a = 0; a < 3; ++a) {
      c.n[a] = dims[size_t(a)];
      c.inv2h[a][0] = 1.0 / (2.0 * sp[a]);
      c.inv2h[a][1] = 1.0 / sp[a];
    }
    c.stride[0] = 1;
    c.stride[1] = size_t(dims[0]);
    c.stride[2] = size_t(dims[0] * dims[1]);
    if (opt.value_lo < opt.value_hi) { c.lo = opt.value_lo; c.hi = opt.value_hi; }
    else {
      auto r = rangeOf(vol);
      c.lo = r.first;
      c.hi = r.second > r.first ? r.second : r.first + 1;
    }
    {
      const Vec3 bmin = fv.worldMin(), bmax = fv.worldMax();
      double Z = 0;
      for (int corner = 0; corner < 8; ++corner) {
        const Vec3 p((corner & 1) ? bmax.x : bmin.x, (corner & 2) ? bmax.y : bmin.y, (corner & 4) ? bmax.z : bmin.z);
        const double z = cam.projection() == Projection::Orthographic ? dot(p - cam.eye(), cam.forward())
                                                                        : length(p - cam.eye());
        Z = std::max(Z, z);
      }
      c.Z = Z > 0 ? Z : 1;
    }
    with_depth = m == Model::mip || m == Model::depth_mip;
    bg = opt.background;
    corr = opt.opacity_correction ? 1.0 / opt.opacity_reference : 0.0;
  }

  void trace(int px, int py, float* out, RenderStats& st) const {
    ++st.rays;
    const Ray ray = cam.ray(px, py);
    Tracer tr{c, st, fv.worldToIndex(ray.origin), cdiv(ray.dir, sp), Seg{}};
    tr.s = clipRay(c, opt, ray, tr.P0, tr.D);
    const Seg& s = tr.s;
    out[0] = bg.r; out[1] = bg.g; out[2] = bg.b; out[3] = bg.a;
    if (with_depth) out[4] = std::numeric_limits<float>::infinity();
    if (!s.hit) return;
    ++st.rays_hit;
    const double expo = opt.opacity_correction ? s.d_vox * corr : 1.0;
    auto alphaOf = [&](double a) {
      a = std::clamp(a, 0.0, 1.0);
      if (opt.opacity_correction && a > 0 && a < 1) a = 1.0 - std::pow(1.0 - a, expo);
      return a;
    };
    const Vec3 Ldir = -ray.dir;  // headlight (L = V); normals are world-space (spacing-aware)
    auto shadeOf = [&](const Loc& L, double t) {
      double sh = 1.0;
      if (c.shaded) {
        Vec3 N = tr.normal(L);
        sh = phong(opt.light, N, Ldir);
      }
      if (m == Model::depth_cue || (c.shaded && opt.depth_cue)) sh *= std::max(0.0, 1.0 - t / c.Z);
      return sh;
    };
    if (levoy) {
      if (m == Model::levoy_b2f) {
        double C[3] = {bg.r, bg.g, bg.b}, A = bg.a;
        for (int64_t n = s.K - 1; n >= 0; --n) {
          const Loc L = tr.at(n);
          ++st.samples;
          const V4 q = tr.rgba(L);
          const double a = alphaOf(q.w);
          if (a <= 0) continue;
          const double sh = shadeOf(L, s.t0 + double(n) * s.dt);
          C[0] = (1 - a) * C[0] + a * sh * q.x;
          C[1] = (1 - a) * C[1] + a * sh * q.y;
          C[2] = (1 - a) * C[2] + a * sh * q.z;
          A = (1 - a) * A + a;
        }
        out[0] = float(C[0]); out[1] = float(C[1]); out[2] = float(C[2]); out[3] = float(A);
      } else {
        double C[3] = {0, 0, 0}, o = 1;
        for (int64_t n = 0; n < s.K; ++n) {
          const Loc L = tr.at(n);
          ++st.samples;
          const V4 q = tr.rgba(L);
          const double a = alphaOf(q.w);
          if (a <= 0) continue;
          const double sh = shadeOf(L, s.t0 + double(n) * s.dt);
          const double w = o * a * sh;
          C[0] += w * q.x; C[1] += w * q.y; C[2] += w * q.z;
          o *= 1 - a;
          if (opt.epsilon > 0 && o < opt.epsilon) {
            if (n + 1 < s.K) ++st.terminated_rays;
            break;
          }
        }
        out[0] = float(C[0] + o * bg.r); out[1] = float(C[1] + o * bg.g); out[2] = float(C[2] + o * bg.b);
        out[3] = float(1 - o + o * bg.a);
      }
      return;
    }
    const double inv_win = 1.0 / (c.hi - c.lo);
    if (m == Model::mip || m == Model::depth_mip) {
      if (s.K == 0) return;
      double best = -kInf, tbest = 0;
      for (int64_t n = 0; n < s.K; ++n) {
        ++st.samples;
        const double v = tr.value(tr.at(n));
        if (v > best) { best = v; tbest = s.t0 + double(n) * s.dt; }
      }
      double g = std::clamp((best - c.lo) * inv_win, 0.0, 1.0);
      if (m == Model::depth_mip) g *= std::max(0.0, 1.0 - tbest / c.Z);
      out[0] = out[1] = out[2] = float(g);
      out[3] = 1;
      out[4] = float(tbest);
      return;
    }
    if (xray) {
      auto triValue = [&](double t) { ++st.samples; return tr.value(locateTri(c, tr.P0 + tr.D * t)); };
      double I = 0;
      const double tiny = 1e-9 * s.dt;
      if (s.K == 0) {
        I = 0.5 * (s.tfar - s.tnear) * (triValue(s.tnear) + triValue(s.tfar));
      } else {
        std::vector<double> y(size_t(s.K));
        for (int64_t n = 0; n < s.K; ++n) { ++st.samples; y[size_t(n)] = tr.value(tr.at(n)); }
        const double d = s.dt;
        const int64_t mI = s.K - 1;
        if (m == Model::xray_trapezium || mI == 1) {
          for (int64_t n = 0; n < mI; ++n) I += 0.5 * d * (y[size_t(n)] + y[size_t(n + 1)]);
        } else if (mI >= 2) {
          const int64_t simp = (mI % 2 == 0) ? mI : mI - 3;
          for (int64_t n = 0; n + 2 <= simp; n += 2)
            I += d / 3.0 * (y[size_t(n)] + 4 * y[size_t(n + 1)] + y[size_t(n + 2)]);
          if (simp != mI) {
            const size_t b = size_t(simp);
            I += 3.0 * d / 8.0 * (y[b] + 3 * y[b + 1] + 3 * y[b + 2] + y[b + 3]);
          }
        }
        if (s.t0 - s.tnear > tiny) I += 0.5 * (s.t0 - s.tnear) * (triValue(s.tnear) + y.front());
        const double tl = s.t0 + double(mI) * d;
        if (s.tfar - tl > tiny) I += 0.5 * (s.tfar - tl) * (y.back() + triValue(s.tfar));
      }
      // render()'s post-pass with the fixed scale (checked > 0 in Caster's constructor).
      double g = opt.xray_scale * I;
      if (opt.xray_invert) g = 1.0 - g;
      out[0] = out[1] = out[2] = float(g);
      out[3] = 1;
      return;
    }
    // Sabella (§3.3.4)
    double B = 0, o = 1, peak = -1, tpeak = 0, wsum = 0, tw = 0;
    const double gam = opt.sabella_gamma, tau = opt.sabella_tau, d = s.d_vox;
    for (int64_t n = 0; n < s.K; ++n) {
      ++st.samples;
      const double t = s.t0 + double(n) * s.dt;
      const double p = std::clamp((tr.value(tr.at(n)) - c.lo) * inv_win, 0.0, 1.0);
      const double q = gam == 1.0 ? p : std::pow(p, gam);
      B += q * d * o;
      o *= std::exp(-tau * q * d);
      if (p > peak) { peak = p; tpeak = t; }
      wsum += q;
      tw += q * t;
    }
    if (s.K == 0) return;
    const double zsat = opt.sabella_centroid ? (wsum > 0 ? tw / wsum : 0) : tpeak;
    const double sat = std::clamp(1.0 - zsat / c.Z, 0.0, 1.0);
    const double val = std::clamp(tau * B, 0.0, 1.0);
    hsvToRgb((1.0 - std::max(peak, 0.0)) * 240.0, sat, val, out);
    out[3] = 1;
  }
};

/// A square of the refinement: corners (x0, y0) .. (x1, y1) inclusive pixel coordinates.
struct Square {
  int x0, y0, x1, y1;
};

}  // namespace

Image renderAdaptive(const AnyVolume& vol, const TransferFunction& tf, const Camera& cam, const RenderOptions& opt,
                     const AdaptiveOptions& aopt, AdaptiveStats* stats, std::vector<uint8_t>* traced_mask) {
  const auto t_start = std::chrono::steady_clock::now();
  if (aopt.initial_size < 1) throw InputError("volren: adaptive initial_size must be >= 1");
  if (std::isnan(aopt.epsilon)) throw InputError("volren: adaptive epsilon must not be NaN");
  const Caster caster(vol, tf, cam, opt);
  const int W = cam.width(), H = cam.height();
  const bool with_depth = caster.with_depth;
  Image img(W, H, with_depth);
  const size_t npix = size_t(W) * size_t(H);
  std::vector<uint8_t> traced(npix, 0);
  const int S = aopt.initial_size;
  const bool trace_all = !(aopt.epsilon > 0);

  // Lattice of the initial squares: 0, S, 2S, ... and the last pixel.
  auto lattice = [S](int n) {
    std::vector<int> v;
    for (int x = 0; x < n - 1; x += S) v.push_back(x);
    v.push_back(n - 1);
    return v;
  };
  const std::vector<int> xs = lattice(W), ys = lattice(H);
  std::vector<Square> level;
  for (size_t j = 0; j + 1 < std::max<size_t>(ys.size(), 2); ++j)
    for (size_t i = 0; i + 1 < std::max<size_t>(xs.size(), 2); ++i) {
      const int x0 = xs[i], y0 = ys[j];
      const int x1 = i + 1 < xs.size() ? xs[i + 1] : x0, y1 = j + 1 < ys.size() ? ys[j + 1] : y0;
      level.push_back({x0, y0, x1, y1});
    }

  RenderStats total;
  std::vector<Square> leaves;
  AdaptiveStats as;
  std::vector<int> todo;          // pixel indices to cast at this level, in square order
  std::vector<RenderStats> ray_stats;

  auto castPending = [&](const std::vector<Square>& sq) {
    todo.clear();
    auto want = [&](int x, int y) {
      const size_t p = size_t(y) * size_t(W) + size_t(x);
      if (!traced[p]) { traced[p] = 1; todo.push_back(int(p)); }
    };
    for (const Square& s : sq) { want(s.x0, s.y0); want(s.x1, s.y0); want(s.x0, s.y1); want(s.x1, s.y1); }
    ray_stats.assign(todo.size(), RenderStats{});
    tbb::parallel_for(tbb::blocked_range<size_t>(0, todo.size(), 64), [&](const tbb::blocked_range<size_t>& r) {
      for (size_t k = r.begin(); k != r.end(); ++k) {
        const int x = todo[k] % W, y = todo[k] / W;
        caster.trace(x, y, img.pixel(x, y), ray_stats[k]);
      }
    });
    for (const RenderStats& st : ray_stats) total += st;
  };

  auto cornerDiff = [&](const Square& s) {
    const float* q[4] = {img.pixel(s.x0, s.y0), img.pixel(s.x1, s.y0), img.pixel(s.x0, s.y1), img.pixel(s.x1, s.y1)};
    double d = 0;
    for (int ch = 0; ch < 4; ++ch) {
      float lo = q[0][ch], hi = q[0][ch];
      for (int k = 1; k < 4; ++k) { lo = std::min(lo, q[k][ch]); hi = std::max(hi, q[k][ch]); }
      d = std::max(d, double(hi) - double(lo));
    }
    return d;
  };

  while (!level.empty()) {
    ++as.levels;
    as.squares += level.size();
    castPending(level);
    // Test every square; children in square order (deterministic).
    std::vector<std::array<Square, 4>> kids(level.size());
    std::vector<int> nkids(level.size(), 0);
    tbb::parallel_for(tbb::blocked_range<size_t>(0, level.size(), 16), [&](const tbb::blocked_range<size_t>& r) {
      for (size_t k = r.begin(); k != r.end(); ++k) {
        const Square& s = level[k];
        const int w = s.x1 - s.x0, h = s.y1 - s.y0;
        if (w <= 1 && h <= 1) continue;  // every pixel of the square is a corner
        if (!trace_all && !(cornerDiff(s) > aopt.epsilon)) continue;
        const int xm = w > 1 ? s.x0 + w / 2 : -1, ym = h > 1 ? s.y0 + h / 2 : -1;
        int n = 0;
        if (xm >= 0 && ym >= 0) {
          kids[k][n++] = {s.x0, s.y0, xm, ym};
          kids[k][n++] = {xm, s.y0, s.x1, ym};
          kids[k][n++] = {s.x0, ym, xm, s.y1};
          kids[k][n++] = {xm, ym, s.x1, s.y1};
        } else if (xm >= 0) {
          kids[k][n++] = {s.x0, s.y0, xm, s.y1};
          kids[k][n++] = {xm, s.y0, s.x1, s.y1};
        } else {
          kids[k][n++] = {s.x0, s.y0, s.x1, ym};
          kids[k][n++] = {s.x0, ym, s.x1, s.y1};
        }
        nkids[k] = n;
      }
    });
    std::vector<Square> next;
    for (size_t k = 0; k < level.size(); ++k) {
      if (nkids[k] == 0) { leaves.push_back(level[k]); continue; }
      ++as.squares_subdivided;
      for (int n = 0; n < nkids[k]; ++n) next.push_back(kids[k][size_t(n)]);
    }
    level.swap(next);
  }

  // Interpolate the non-traced pixels each leaf owns: [x0, x1) x [y0, y1), closed on the
  // image's last column/row. Leaves partition the image, so no pixel is written twice.
  const float kInfF = std::numeric_limits<float>::infinity();
  tbb::parallel_for(tbb::blocked_range<size_t>(0, leaves.size(), 16), [&](const tbb::blocked_range<size_t>& r) {
    for (size_t k = r.begin(); k != r.end(); ++k) {
      const Square& s = leaves[k];
      const int xe = (s.x1 == W - 1) ? s.x1 : s.x1 - 1, ye = (s.y1 == H - 1) ? s.y1 : s.y1 - 1;
      const float* c00 = img.pixel(s.x0, s.y0);
      const float* c10 = img.pixel(s.x1, s.y0);
      const float* c01 = img.pixel(s.x0, s.y1);
      const float* c11 = img.pixel(s.x1, s.y1);
      const double iw = s.x1 > s.x0 ? 1.0 / double(s.x1 - s.x0) : 0.0;
      const double ih = s.y1 > s.y0 ? 1.0 / double(s.y1 - s.y0) : 0.0;
      const int nch = with_depth ? 5 : 4;
      const bool depth_ok = with_depth && std::isfinite(c00[4]) && std::isfinite(c10[4]) && std::isfinite(c01[4]) &&
                            std::isfinite(c11[4]);
      for (int y = s.y0; y <= ye; ++y)
        for (int x = s.x0; x <= xe; ++x) {
          if (traced[size_t(y) * size_t(W) + size_t(x)]) continue;
          const double tx = double(x - s.x0) * iw, ty = double(y - s.y0) * ih;
          float* out = img.pixel(x, y);
          for (int ch = 0; ch < nch; ++ch) {
            if (ch == 4 && !depth_ok) { out[4] = kInfF; continue; }
            // a + (b - a) t: exact when the corners agree.
            const double top = double(c00[ch]) + (double(c10[ch]) - double(c00[ch])) * tx;
            const double bot = double(c01[ch]) + (double(c11[ch]) - double(c01[ch])) * tx;
            out[ch] = float(top + (bot - top) * ty);
          }
        }
    }
  });

  as.squares_interpolated = leaves.size();
  as.pixels = npix;
  as.rays_traced = total.rays;
  as.pixels_interpolated = npix - total.rays;
  total.classified_voxels = caster.classified_n;
  as.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t_start).count();
  total.seconds = as.seconds;
  as.render = total;
  if (stats) *stats = as;
  if (traced_mask) *traced_mask = std::move(traced);
  return img;
}

}  // namespace voxlab::volren
