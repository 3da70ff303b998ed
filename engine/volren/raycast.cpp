// The chapter 3 ray caster: samplers (trilinear, jumps, bilinear on cell faces), viewing models
// and the tile-parallel driver. See raycast.h for the formulas and thesis sections.
#include "volren/raycast.h"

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

const char* modelName(Model m) {
  switch (m) {
    case Model::levoy_f2b: return "levoy_f2b";
    case Model::levoy_b2f: return "levoy_b2f";
    case Model::unshaded: return "unshaded";
    case Model::depth_cue: return "depth_cue";
    case Model::mip: return "mip";
    case Model::depth_mip: return "depth_mip";
    case Model::xray_trapezium: return "xray_trapezium";
    case Model::xray_simpson: return "xray_simpson";
    case Model::sabella: return "sabella";
  }
  return "?";
}
const char* samplingName(Sampling s) {
  switch (s) {
    case Sampling::trilinear: return "trilinear";
    case Sampling::jumps: return "jumps";
    case Sampling::bilinear: return "bilinear";
  }
  return "?";
}
Model parseModel(const std::string& s) {
  for (Model m : {Model::levoy_f2b, Model::levoy_b2f, Model::unshaded, Model::depth_cue, Model::mip, Model::depth_mip,
                  Model::xray_trapezium, Model::xray_simpson, Model::sabella})
    if (s == modelName(m)) return m;
  throw InputError("volren: unknown model '" + s + "'");
}
Sampling parseSampling(const std::string& s) {
  for (Sampling m : {Sampling::trilinear, Sampling::jumps, Sampling::bilinear})
    if (s == samplingName(m)) return m;
  throw InputError("volren: unknown sampling '" + s + "'");
}

RenderStats& RenderStats::operator+=(const RenderStats& o) {
  rays += o.rays; rays_hit += o.rays_hit; samples += o.samples; terminated_rays += o.terminated_rays;
  normals_computed += o.normals_computed; normal_trilinear += o.normal_trilinear; normal_bilinear += o.normal_bilinear;
  rgba_trilinear += o.rgba_trilinear; rgba_bilinear += o.rgba_bilinear;
  value_trilinear += o.value_trilinear; value_bilinear += o.value_bilinear;
  trilinear_interps += o.trilinear_interps; bilinear_interps += o.bilinear_interps;
  voxel_lookups += o.voxel_lookups; classified_voxels += o.classified_voxels;
  return *this;
}
bool RenderStats::sameCounts(const RenderStats& o) const {
  return rays == o.rays && rays_hit == o.rays_hit && samples == o.samples && terminated_rays == o.terminated_rays &&
         normals_computed == o.normals_computed && normal_trilinear == o.normal_trilinear &&
         normal_bilinear == o.normal_bilinear && rgba_trilinear == o.rgba_trilinear &&
         rgba_bilinear == o.rgba_bilinear && value_trilinear == o.value_trilinear &&
         value_bilinear == o.value_bilinear && trilinear_interps == o.trilinear_interps &&
         bilinear_interps == o.bilinear_interps && voxel_lookups == o.voxel_lookups &&
         classified_voxels == o.classified_voxels;
}

OpCounts thesisOperations(const RenderStats& s) {
  // Table 3.1 (trilinear) and 3.2 (bilinear): columns normal, rgba, value.
  OpCounts c;
  auto add = [&](uint64_t n, uint64_t a, uint64_t su, uint64_t d, uint64_t m, uint64_t r, uint64_t vl, uint64_t tl) {
    c.add += n * a; c.sub += n * su; c.div += n * d; c.mul += n * m; c.sqrt += n * r;
    c.voxel_lookups += n * vl; c.table_lookups += n * tl;
  };
  add(s.normal_trilinear, 51, 45, 45, 66, 15, 48, 0);
  add(s.rgba_trilinear, 28, 28, 0, 28, 0, 8, 32);
  add(s.value_trilinear, 7, 7, 0, 7, 0, 8, 0);
  add(s.normal_bilinear, 23, 21, 21, 30, 7, 24, 0);
  add(s.rgba_bilinear, 12, 12, 0, 12, 0, 4, 16);
  add(s.value_bilinear, 3, 3, 0, 3, 0, 8, 0);  // Table 3.2 prints 8 voxel look-ups for value
  return c;
}

Image render(const AnyVolume& vol, const TransferFunction& tf, const Camera& cam, const RenderOptions& opt,
             RenderStats* stats) {
  const auto t_start = std::chrono::steady_clock::now();
  if (!(opt.step > 0) || !std::isfinite(opt.step)) throw InputError("volren: step must be > 0");
  if (opt.opacity_correction && !(opt.opacity_reference > 0)) throw InputError("volren: opacity_reference must be > 0");
  if (opt.tile < 1) throw InputError("volren: tile must be >= 1");
  const Index3 dims = dimsOf(vol);
  if (dims[0] < 2 || dims[1] < 2 || dims[2] < 2) throw InputError("volren: every volume dimension must be >= 2");

  const Model m = opt.model;
  const bool levoy = m == Model::levoy_f2b || m == Model::levoy_b2f || m == Model::unshaded || m == Model::depth_cue;
  Ctx c;
  c.opt = &opt;
  c.shaded = m == Model::levoy_f2b || m == Model::levoy_b2f;
  c.uses_rgba = levoy;
  Volume<float> fv = toFloat(vol);
  std::vector<RGBA> classified;
  uint64_t classified_n = 0;
  if (levoy) {
    classified = classifyVoxels(vol, tf);
    classified_n = classified.size();
    c.rgba = classified.data();
  }
  c.val = fv.data();
  const Vec3 sp = fv.spacing();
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
  {  // Z: the largest distance from the ray origin to the box (§3.2.3 depth cue).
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

  const int W = cam.width(), H = cam.height();
  const bool with_depth = m == Model::mip || m == Model::depth_mip;
  Image img(W, H, with_depth);
  const bool xray = m == Model::xray_trapezium || m == Model::xray_simpson;
  std::vector<double> xraw(xray ? size_t(W) * size_t(H) : 0, 0.0);
  std::vector<char> xhit(xray ? size_t(W) * size_t(H) : 0, 0);

  const int T = opt.tile;
  const int tx = (W + T - 1) / T, ty = (H + T - 1) / T;
  std::vector<RenderStats> tile_stats(size_t(tx) * size_t(ty));
  const RGBA bg = opt.background;
  const double corr = opt.opacity_correction ? 1.0 / opt.opacity_reference : 0.0;

  auto pixel = [&](int px, int py, RenderStats& st) {
    float* out = img.pixel(px, py);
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
      const size_t pi = size_t(py) * size_t(W) + size_t(px);
      xraw[pi] = I;
      xhit[pi] = 1;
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
  };

  tbb::parallel_for(tbb::blocked_range<int>(0, tx * ty), [&](const tbb::blocked_range<int>& r) {
    for (int ti = r.begin(); ti != r.end(); ++ti) {
      RenderStats& st = tile_stats[size_t(ti)];
      const int x0 = (ti % tx) * T, y0 = (ti / tx) * T;
      for (int y = y0; y < std::min(H, y0 + T); ++y)
        for (int x = x0; x < std::min(W, x0 + T); ++x) pixel(x, y, st);
    }
  });

  if (xray) {
    double scale = opt.xray_scale;
    if (!(scale > 0)) {
      double mx = 0;
      for (double v : xraw) mx = std::max(mx, v);
      scale = mx > 0 ? 1.0 / mx : 1.0;
    }
    for (int y = 0; y < H; ++y)
      for (int x = 0; x < W; ++x) {
        const size_t pi = size_t(y) * size_t(W) + size_t(x);
        if (!xhit[pi]) continue;
        double g = scale * xraw[pi];
        if (opt.xray_invert) g = 1.0 - g;
        float* out = img.pixel(x, y);
        out[0] = out[1] = out[2] = float(g);
        out[3] = 1;
      }
  }

  if (stats) {
    RenderStats total;
    for (const RenderStats& st : tile_stats) total += st;
    total.classified_voxels = classified_n;
    total.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t_start).count();
    *stats = total;
  }
  return img;
}

Image referenceRender(const AnyVolume& vol, const TransferFunction& tf, const Camera& cam, const RenderOptions& opt,
                      RenderStats* stats, double ref_step) {
  RenderOptions r = opt;
  r.sampling = Sampling::trilinear;
  r.step = std::min(ref_step, opt.step);
  r.epsilon = 0;
  r.opacity_correction = true;
  return render(vol, tf, cam, r, stats);
}

}  // namespace voxlab::volren
