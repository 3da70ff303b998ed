// Internal to engine/volren: the samplers (trilinear, jumps, bilinear on cell faces), per-sample
// classification/normal interpolation, shading and ray clipping that render() (raycast.cpp) and
// the adaptive renderer (adaptive.cpp) share, so a pixel traced by either is bit-identical.
// Include only from engine/volren/*.cpp (internal linkage: each includer gets its own copy).
#pragma once

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <limits>
#include <string>
#include <vector>

#include "core/error.h"
#include "core/ray_box.h"
#include "volren/raycast.h"

namespace voxlab::volren {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

/// A sample location: cell base indices, fractions, and the face axis (-1: trilinear).
struct Loc {
  int64_t i[3];
  double r[3];
  int face;
  size_t base;
};

struct Ctx {
  const float* val = nullptr;
  const RGBA* rgba = nullptr;
  int64_t n[3];
  size_t stride[3];
  double inv2h[3][3];  // [axis][case]: 1/(h*spacing), case 0: interior (h=2), 1: border (h=1)
  const RenderOptions* opt = nullptr;
  double lo = 0, hi = 1;  // value window
  bool xwindow = false;   // X-ray: integrate clamp(v, lo, hi) - lo instead of the raw values
  double Z = 1;           // largest depth
  bool shaded = false, uses_rgba = false;
};

inline Loc locateTri(const Ctx& c, const Vec3& p) {
  Loc L;
  L.face = -1;
  for (int a = 0; a < 3; ++a) {
    const double f = std::clamp(p[a], 0.0, double(c.n[a] - 1));
    int64_t i = std::min<int64_t>(int64_t(f), c.n[a] - 2);
    L.i[a] = i;
    L.r[a] = f - double(i);
  }
  L.base = size_t(L.i[0]) * c.stride[0] + size_t(L.i[1]) * c.stride[1] + size_t(L.i[2]) * c.stride[2];
  return L;
}

inline Loc locateFace(const Ctx& c, const Vec3& p, int axis, int64_t face) {
  Loc L = locateTri(c, p);
  L.face = axis;
  L.i[axis] = std::clamp<int64_t>(face, 0, c.n[axis] - 1);
  L.r[axis] = 0;
  L.base = size_t(L.i[0]) * c.stride[0] + size_t(L.i[1]) * c.stride[1] + size_t(L.i[2]) * c.stride[2];
  return L;
}

/// Interpolates any per-voxel quantity get(linear index) -> T (T with +, -, * double).
template <class Get>
inline auto interp(const Ctx& c, const Loc& L, Get get) {
  if (L.face < 0) {  // §3.4.1: t0..t5, 7 lerps
    const size_t sx = c.stride[0], sy = c.stride[1], sz = c.stride[2], b = L.base;
    const double rx = L.r[0], ry = L.r[1], rz = L.r[2];
    auto v0 = get(b), v1 = get(b + sx), v2 = get(b + sy), v3 = get(b + sx + sy);
    auto v4 = get(b + sz), v5 = get(b + sx + sz), v6 = get(b + sy + sz), v7 = get(b + sx + sy + sz);
    auto t0 = (v1 - v0) * rx + v0;
    auto t1 = (v3 - v2) * rx + v2;
    auto t2 = (t1 - t0) * ry + t0;
    auto t3 = (v5 - v4) * rx + v4;
    auto t4 = (v7 - v6) * rx + v6;
    auto t5 = (t4 - t3) * ry + t3;
    return (t5 - t2) * rz + t2;
  }
  // §3.4.2 / Figure 3.5: bilinear in the face, 3 lerps.
  const int ai = L.face == 0 ? 1 : 0, aj = L.face == 2 ? 1 : 2;
  const size_t si = c.stride[ai], sj = c.stride[aj], b = L.base;
  const double ri = L.r[ai], rj = L.r[aj];
  auto v0 = get(b), v1 = get(b + si), v2 = get(b + sj), v3 = get(b + si + sj);
  auto t0 = (v1 - v0) * ri + v0;
  auto t1 = (v3 - v2) * ri + v2;
  return (t1 - t0) * rj + t0;
}

struct V4 {
  double x, y, z, w;
  V4 operator+(const V4& o) const { return {x + o.x, y + o.y, z + o.z, w + o.w}; }
  V4 operator-(const V4& o) const { return {x - o.x, y - o.y, z - o.z, w - o.w}; }
  V4 operator*(double s) const { return {x * s, y * s, z * s, w * s}; }
};

/// Normalised central-difference normal at a voxel (eq. 3.10 / 3.11, spacing-aware, one-sided
/// on the border as Volume::gradient).
inline Vec3 voxelNormal(const Ctx& c, size_t idx) {
  int64_t ijk[3];
  ijk[2] = int64_t(idx / c.stride[2]);
  const size_t rem = idx - size_t(ijk[2]) * c.stride[2];
  ijk[1] = int64_t(rem / c.stride[1]);
  ijk[0] = int64_t(rem - size_t(ijk[1]) * c.stride[1]);
  Vec3 g;
  for (int a = 0; a < 3; ++a) {
    const bool has_lo = ijk[a] > 0, has_hi = ijk[a] < c.n[a] - 1;
    const size_t lo = has_lo ? idx - c.stride[a] : idx, hi = has_hi ? idx + c.stride[a] : idx;
    g[a] = (double(c.val[hi]) - double(c.val[lo])) * c.inv2h[a][(has_lo && has_hi) ? 0 : 1];
  }
  return normalize(g);
}

struct Seg {
  bool hit = false;
  double tnear = 0, tfar = 0;
  double t0 = 0, dt = 1;  // first sample and interval
  int64_t K = 0;          // samples
  int axis = -1;          // bilinear face axis
  int64_t face0 = 0, dface = 0;
  double d_vox = 1;  // interval in voxels
};

struct Tracer {
  const Ctx& c;
  RenderStats& st;
  Vec3 P0, D;
  Seg s;

  Loc at(int64_t n) const {
    const double t = s.t0 + double(n) * s.dt;
    const Vec3 p = P0 + D * t;
    if (s.axis >= 0) return locateFace(c, p, s.axis, s.face0 + n * s.dface);
    return locateTri(c, p);
  }
  double value(const Loc& L) {
    if (L.face < 0) {
      ++st.value_trilinear;
      ++st.trilinear_interps;
      st.voxel_lookups += 8;
    } else {
      ++st.value_bilinear;
      ++st.bilinear_interps;
      st.voxel_lookups += 4;
    }
    const float* v = c.val;
    return interp(c, L, [v](size_t i) { return double(v[i]); });
  }
  V4 rgba(const Loc& L) {
    if (L.face < 0) {
      ++st.rgba_trilinear;
      st.trilinear_interps += 4;
      st.voxel_lookups += 8;
    } else {
      ++st.rgba_bilinear;
      st.bilinear_interps += 4;
      st.voxel_lookups += 4;
    }
    const RGBA* q = c.rgba;
    return interp(c, L, [q](size_t i) {
      const RGBA& e = q[i];
      return V4{e.r, e.g, e.b, e.a};
    });
  }
  Vec3 normal(const Loc& L) {
    const uint64_t k = L.face < 0 ? 8 : 4;
    if (L.face < 0) {
      ++st.normal_trilinear;
      st.trilinear_interps += 3;
    } else {
      ++st.normal_bilinear;
      st.bilinear_interps += 3;
    }
    st.normals_computed += k;
    st.voxel_lookups += 6 * k;
    const Ctx& cc = c;
    return normalize(interp(c, L, [&cc](size_t i) { return voxelNormal(cc, i); }));
  }
};

inline double phong(const Lighting& l, const Vec3& N, const Vec3& Ldir) { return phongHeadlight(l, N, Ldir); }

void hsvToRgb(double h_deg, double s, double v, float out[3]) {
  h_deg = std::fmod(std::max(h_deg, 0.0), 360.0);
  const double C = v * s, X = C * (1 - std::fabs(std::fmod(h_deg / 60.0, 2.0) - 1)), m = v - C;
  double r = 0, g = 0, b = 0;
  const int sector = int(h_deg / 60.0);
  switch (sector) {
    case 0:
      r = C;
      g = X;
      break;
    case 1:
      r = X;
      g = C;
      break;
    case 2:
      g = C;
      b = X;
      break;
    case 3:
      g = X;
      b = C;
      break;
    case 4:
      r = X;
      b = C;
      break;
    default:
      r = C;
      b = X;
      break;
  }
  out[0] = float(r + m);
  out[1] = float(g + m);
  out[2] = float(b + m);
}

Seg clipRay(const Ctx& c, const RenderOptions& opt, const Ray& ray, const Vec3& P0, const Vec3& D) {
  Seg s;
  double tn = ray.tmin, tf = ray.tmax;
  const Vec3 hi{double(c.n[0] - 1), double(c.n[1] - 1), double(c.n[2] - 1)};
  if (!clipToBox(P0, D, Vec3{0, 0, 0}, hi, tn, tf)) return s;
  s.hit = true;
  s.tnear = tn;
  s.tfar = tf;
  const double dlen = length(D);
  int A = 0;
  for (int a = 1; a < 3; ++a)
    if (std::fabs(D[a]) > std::fabs(D[A])) A = a;
  if (opt.sampling == Sampling::trilinear) s.dt = opt.step / dlen;
  else s.dt = 1.0 / std::fabs(D[A]);
  s.d_vox = dlen * s.dt;
  s.t0 = tn;
  if (opt.sampling == Sampling::bilinear) {
    const double pa = P0[A] + tn * D[A];
    const double tol = 1e-9;
    int64_t f0;
    if (D[A] > 0) {
      f0 = int64_t(std::ceil(pa - tol));
      s.dface = 1;
    } else {
      f0 = int64_t(std::floor(pa + tol));
      s.dface = -1;
    }
    s.face0 = f0;
    s.axis = A;
    s.t0 = std::max(tn, (double(f0) - P0[A]) / D[A]);
  }
  const double span = tf - s.t0;
  s.K = span < -1e-12 * s.dt ? 0 : int64_t(std::floor(std::max(span, 0.0) / s.dt + 1e-9)) + 1;
  return s;
}

/// Per-ray evaluation with render()'s set-up (the code of render() before its tile loop).
struct Caster {
  const Camera& cam;
  const RenderOptions& opt;
  const TransferFunction& tf;
  Ctx c;
  Volume<float> fv;
  std::vector<RGBA> classified;
  uint64_t classified_n = 0;
  Vec3 sp;
  Model m;
  bool levoy = false, with_depth = false, xray = false;
  RGBA bg;
  double corr = 0;

  /// @param raw_xray true if the caller collects the raw X-ray integrals (trace's xray_raw) and
  ///        normalises them over the image itself, as render() does; else xray_scale must be > 0.
  Caster(const AnyVolume& vol, const TransferFunction& tf_, const Camera& cam_, const RenderOptions& opt_,
         bool raw_xray = false)
      : cam(cam_), opt(opt_), tf(tf_) {
    if (!(opt.step > 0) || !std::isfinite(opt.step)) throw InputError("volren: step must be > 0");
    if (opt.opacity_correction && !(opt.opacity_reference > 0))
      throw InputError("volren: opacity_reference must be > 0");
    if (opt.tile < 1) throw InputError("volren: tile must be >= 1");
    const Index3 dims = dimsOf(vol);
    if (dims[0] < 2 || dims[1] < 2 || dims[2] < 2) throw InputError("volren: every volume dimension must be >= 2");
    m = opt.model;
    xray = m == Model::xray_trapezium || m == Model::xray_simpson;
    if (xray && !raw_xray && !(opt.xray_scale > 0))
      throw InputError("volren: adaptive rendering of X-ray models needs xray_scale > 0 (no image-wide normalisation)");
    levoy = m == Model::levoy_f2b || m == Model::levoy_b2f || m == Model::unshaded || m == Model::depth_cue;
    c.opt = &opt;
    c.shaded = m == Model::levoy_f2b || m == Model::levoy_b2f;
    c.uses_rgba = levoy;
    if (levoy && opt.post_classification && tf.gradientScaling())
      throw InputError("volren: post-classification does not support gradient opacity scaling");
    fv = toFloat(vol);
    if (levoy && !opt.post_classification) {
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
    if (opt.value_lo < opt.value_hi) {
      c.lo = opt.value_lo;
      c.hi = opt.value_hi;
      c.xwindow = true;
    } else {
      auto r = rangeOf(vol);
      c.lo = r.first;
      c.hi = r.second > r.first ? r.second : r.first + 1;
    }
    {
      const Vec3 bmin = fv.worldMin(), bmax = fv.worldMax();
      double Z = 0;
      for (int corner = 0; corner < 8; ++corner) {
        const Vec3 p((corner & 1) ? bmax.x : bmin.x, (corner & 2) ? bmax.y : bmin.y, (corner & 4) ? bmax.z : bmin.z);
        const double z =
            cam.projection() == Projection::Orthographic ? dot(p - cam.eye(), cam.forward()) : length(p - cam.eye());
        Z = std::max(Z, z);
      }
      c.Z = Z > 0 ? Z : 1;
    }
    with_depth = m == Model::mip || m == Model::depth_mip;
    bg = opt.background;
    corr = opt.opacity_correction ? 1.0 / opt.opacity_reference : 0.0;
  }

  /// Traces pixel (px, py) into out (RGBA, + depth for MIP). X-ray: with xray_raw the integral
  /// is stored there (and out left as background) for the caller's image-wide scale; returns
  /// true iff the ray met the volume.
  bool trace(int px, int py, float* out, RenderStats& st, double* xray_raw = nullptr) const {
    ++st.rays;
    const Ray ray = cam.ray(px, py);
    Tracer tr{c, st, fv.worldToIndex(ray.origin), cdiv(ray.dir, sp), Seg{}};
    tr.s = clipRay(c, opt, ray, tr.P0, tr.D);
    const Seg& s = tr.s;
    out[0] = bg.r;
    out[1] = bg.g;
    out[2] = bg.b;
    out[3] = bg.a;
    if (with_depth) out[4] = std::numeric_limits<float>::infinity();
    if (!s.hit) return false;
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
    const bool post = opt.post_classification;
    auto rgbaAt = [&](const Loc& L) {
      if (!post) return tr.rgba(L);
      ++st.classified_samples;
      const RGBA e = tf.evaluate(tr.value(L));
      return V4{e.r, e.g, e.b, e.a};
    };
    if (levoy) {
      if (m == Model::levoy_b2f) {
        double C[3] = {bg.r, bg.g, bg.b}, A = bg.a;
        for (int64_t n = s.K - 1; n >= 0; --n) {
          const Loc L = tr.at(n);
          ++st.samples;
          const V4 q = rgbaAt(L);
          const double a = alphaOf(q.w);
          if (a <= 0) continue;
          const double sh = shadeOf(L, s.t0 + double(n) * s.dt);
          C[0] = (1 - a) * C[0] + a * sh * q.x;
          C[1] = (1 - a) * C[1] + a * sh * q.y;
          C[2] = (1 - a) * C[2] + a * sh * q.z;
          A = (1 - a) * A + a;
        }
        out[0] = float(C[0]);
        out[1] = float(C[1]);
        out[2] = float(C[2]);
        out[3] = float(A);
      } else {
        double C[3] = {0, 0, 0}, o = 1;
        for (int64_t n = 0; n < s.K; ++n) {
          const Loc L = tr.at(n);
          ++st.samples;
          const V4 q = rgbaAt(L);
          const double a = alphaOf(q.w);
          if (a <= 0) continue;
          const double sh = shadeOf(L, s.t0 + double(n) * s.dt);
          const double w = o * a * sh;
          C[0] += w * q.x;
          C[1] += w * q.y;
          C[2] += w * q.z;
          o *= 1 - a;
          if (opt.epsilon > 0 && o < opt.epsilon) {
            if (n + 1 < s.K) ++st.terminated_rays;
            break;
          }
        }
        out[0] = float(C[0] + o * bg.r);
        out[1] = float(C[1] + o * bg.g);
        out[2] = float(C[2] + o * bg.b);
        out[3] = float(1 - o + o * bg.a);
      }
      return true;
    }
    const double inv_win = 1.0 / (c.hi - c.lo);
    if (m == Model::mip || m == Model::depth_mip) {
      if (s.K == 0) return true;
      double best = -kInf, tbest = 0;
      for (int64_t n = 0; n < s.K; ++n) {
        ++st.samples;
        const double v = tr.value(tr.at(n));
        if (v > best) {
          best = v;
          tbest = s.t0 + double(n) * s.dt;
        }
      }
      double g = std::clamp((best - c.lo) * inv_win, 0.0, 1.0);
      if (m == Model::depth_mip) g *= std::max(0.0, 1.0 - tbest / c.Z);
      out[0] = out[1] = out[2] = float(g);
      out[3] = 1;
      out[4] = float(tbest);
      return true;
    }
    if (xray) {
      auto att = [&](double v) { return c.xwindow ? std::clamp(v, c.lo, c.hi) - c.lo : v; };
      auto triValue = [&](double t) {
        ++st.samples;
        return att(tr.value(locateTri(c, tr.P0 + tr.D * t)));
      };
      double I = 0;
      const double tiny = 1e-9 * s.dt;
      if (s.K == 0) {
        I = 0.5 * (s.tfar - s.tnear) * (triValue(s.tnear) + triValue(s.tfar));
      } else {
        std::vector<double> y(size_t(s.K));
        for (int64_t n = 0; n < s.K; ++n) {
          ++st.samples;
          y[size_t(n)] = att(tr.value(tr.at(n)));
        }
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
      if (xray_raw) {
        *xray_raw = I;
        return true;
      }
      // render()'s post-pass with the fixed scale (checked > 0 in Caster's constructor).
      double g = opt.xray_scale * I;
      if (opt.xray_invert) g = 1.0 - g;
      out[0] = out[1] = out[2] = float(g);
      out[3] = 1;
      return true;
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
      if (p > peak) {
        peak = p;
        tpeak = t;
      }
      wsum += q;
      tw += q * t;
    }
    if (s.K == 0) return true;
    const double zsat = opt.sabella_centroid ? (wsum > 0 ? tw / wsum : 0) : tpeak;
    const double sat = std::clamp(1.0 - zsat / c.Z, 0.0, 1.0);
    const double val = std::clamp(tau * B, 0.0, 1.0);
    hsvToRgb((1.0 - std::max(peak, 0.0)) * 240.0, sat, val, out);
    out[3] = 1;
    return true;
  }
};

}  // namespace
}  // namespace voxlab::volren
