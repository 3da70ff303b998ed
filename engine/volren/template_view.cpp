// Template-based volume viewing (thesis §3.5.2). See template_view.h.
#include "volren/template_view.h"

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <string>

#include "core/error.h"
#include "core/ray_box.h"

namespace voxlab::volren {

RayTemplate buildRayTemplate(const Vec3& dir_index, const Index3& dims) {
  for (int a = 0; a < 3; ++a)
    if (!std::isfinite(dir_index[a])) throw InputError("volren: template direction must be finite");
  if (dir_index == Vec3{0, 0, 0}) throw InputError("volren: template direction must be non-zero");
  if (dims[0] < 1 || dims[1] < 1 || dims[2] < 1) throw InputError("volren: template needs a non-empty grid");
  RayTemplate t;
  int A = 0;
  for (int a = 1; a < 3; ++a)
    if (std::fabs(dir_index[a]) > std::fabs(dir_index[A])) A = a;
  t.axis = A;
  t.axis_u = A == 0 ? 1 : 0;
  t.axis_v = A == 2 ? 1 : 2;
  t.sign = dir_index[A] > 0 ? 1 : -1;
  t.a0 = t.sign > 0 ? 0 : dims[size_t(A)] - 1;
  const double dA = std::fabs(dir_index[A]);
  t.slope_u = dir_index[t.axis_u] / dA;
  t.slope_v = dir_index[t.axis_v] / dA;
  t.step_length = length(dir_index) / dA;
  const int64_t n = dims[size_t(A)];
  t.du.resize(size_t(n));
  t.dv.resize(size_t(n));
  for (int64_t k = 0; k < n; ++k) {  // DDA: nearest voxel to the continuous line at each step
    t.du[size_t(k)] = int64_t(std::floor(double(k) * t.slope_u + 0.5));
    t.dv[size_t(k)] = int64_t(std::floor(double(k) * t.slope_v + 0.5));
  }
  return t;
}

namespace {

/// Writes a traced pixel: the windowed (depth-weighted) maximum for the MIP models, else the
/// composited colour over the background. z_far normalises the depth weight.
void storePixel(float* out, bool mipm, Model m, double best, double lo, double inv_win, double zbest, double z_far,
                const double C[3], double o, const RGBA& bg) {
  if (mipm) {
    double g = std::clamp((best - lo) * inv_win, 0.0, 1.0);
    if (m == Model::depth_mip) g *= std::max(0.0, 1.0 - zbest / z_far);
    out[0] = out[1] = out[2] = float(g);
    out[3] = 1;
    out[4] = float(zbest);
  } else {
    out[0] = float(C[0] + o * bg.r);
    out[1] = float(C[1] + o * bg.g);
    out[2] = float(C[2] + o * bg.b);
    out[3] = float(1 - o + o * bg.a);
  }
}

/// What both projections share: the volume as floats and classified colours, its strides and
/// value window, the depth range, the shading flags and the voxel normal.
struct TemplateScene {
  TemplateScene(const AnyVolume& vol, const TransferFunction& tf, const Camera& cam, const RenderOptions& opt)
      : m(opt.model), fv(toFloat(vol)), bg(opt.background) {
    levoy = m == Model::levoy_f2b || m == Model::unshaded || m == Model::depth_cue;
    mipm = m == Model::mip || m == Model::depth_mip;
    if (levoy) classified = classifyVoxels(vol, tf);
    val = fv.data();
    rgba = classified.data();
    sp = fv.spacing();
    const Index3 dims = dimsOf(vol);
    for (int a = 0; a < 3; ++a) n[a] = dims[size_t(a)];
    stride[0] = 1, stride[1] = dims[0], stride[2] = dims[0] * dims[1];
    for (int a = 0; a < 3; ++a) {
      inv2h[a][0] = 1.0 / (2.0 * sp[a]);
      inv2h[a][1] = 1.0 / sp[a];
    }
    if (opt.value_lo < opt.value_hi) {
      lo = opt.value_lo;
      hi = opt.value_hi;
    } else {
      auto r = rangeOf(vol);
      lo = r.first;
      hi = r.second > r.first ? r.second : r.first + 1;
    }
    fwd = cam.forward(), eye = cam.eye();
    Z = farthestCorner([&](const Vec3& p) { return dot(p - eye, fwd); });
    shaded = m == Model::levoy_f2b;
    cue = m == Model::depth_cue || (shaded && opt.depth_cue);
    inv_win = 1.0 / (hi - lo);
  }

  /// The largest depth(corner) over the volume's eight corners (1 when none is positive).
  template <class F>
  double farthestCorner(F&& depth) const {
    double z = 0;
    const Vec3 bmin = fv.worldMin(), bmax = fv.worldMax();
    for (int corner = 0; corner < 8; ++corner) {
      const Vec3 p((corner & 1) ? bmax.x : bmin.x, (corner & 2) ? bmax.y : bmin.y, (corner & 4) ? bmax.z : bmin.z);
      z = std::max(z, depth(p));
    }
    return z > 0 ? z : 1;
  }
  Vec3 voxelNormal(int64_t idx, const int64_t ijk[3]) const {
    Vec3 g;
    for (int a = 0; a < 3; ++a) {
      const bool has_lo = ijk[a] > 0, has_hi = ijk[a] < n[a] - 1;
      const int64_t l = has_lo ? idx - stride[a] : idx, h = has_hi ? idx + stride[a] : idx;
      g[a] = (double(val[h]) - double(val[l])) * inv2h[a][(has_lo && has_hi) ? 0 : 1];
    }
    return normalize(g);
  }
  void clearPixel(float* out) const {
    out[0] = bg.r;
    out[1] = bg.g;
    out[2] = bg.b;
    out[3] = bg.a;
    if (mipm) out[4] = std::numeric_limits<float>::infinity();
  }

  Model m;
  bool levoy = false, mipm = false, shaded = false, cue = false;
  Volume<float> fv;
  std::vector<RGBA> classified;
  const float* val = nullptr;
  const RGBA* rgba = nullptr;
  Vec3 sp, fwd, eye;
  int64_t n[3], stride[3];
  double inv2h[3][2];
  double lo = 0, hi = 1, inv_win = 1, Z = 1;
  RGBA bg;
};

/// The sum of the per-row counters.
TemplateStats sumRows(const std::vector<TemplateStats>& rows) {
  TemplateStats s;
  for (const TemplateStats& r : rows) {
    s.rays += r.rays;
    s.rays_hit += r.rays_hit;
    s.samples += r.samples;
    s.normals_computed += r.normals_computed;
    s.terminated_rays += r.terminated_rays;
  }
  return s;
}

/// One ray's accumulation: the maximum and its depth for the MIP models, else front-to-back
/// compositing of classified, opacity-corrected, shaded voxels (both projections trace with it).
struct RayAccum {
  double C[3] = {0, 0, 0}, o = 1, best = -std::numeric_limits<double>::infinity(), zbest = 0;
  bool any = false;

  void keepMax(double f, double z) {
    if (f > best) {
      best = f;
      zbest = z;
    }
  }
  /// Voxel q's opacity, corrected for a step of `expo` reference lengths.
  static double alpha(const RGBA& q, const RenderOptions& opt, double expo) {
    double a = std::clamp(double(q.a), 0.0, 1.0);
    if (opt.opacity_correction && a > 0 && a < 1) a = 1.0 - std::pow(1.0 - a, expo);
    return a;
  }
  /// Adds q with opacity a and shade sh; true when adaptive termination ends the ray.
  bool composite(const RGBA& q, double a, double sh, double epsilon) {
    const double w = o * a * sh;
    C[0] += w * q.r;
    C[1] += w * q.g;
    C[2] += w * q.b;
    o *= 1 - a;
    return epsilon > 0 && o < epsilon;
  }
  void store(float* out, const TemplateScene& s, double z_far) const {
    storePixel(out, s.mipm, s.m, best, s.lo, s.inv_win, zbest, z_far, C, o, s.bg);
  }
};

/// One perspective ray (beyond the thesis's parallel templates): its own 26-connected voxel
/// path by the same DDA (one voxel per step along the ray's own principal axis, the nearest
/// voxel across it), sampled and composited as the parallel case.
void tracePerspectiveRay(const TemplateScene& s, const Camera& cam, const RenderOptions& opt, double Zp, int px, int py,
                         float* out, TemplateStats& st) {
  ++st.rays;
  s.clearPixel(out);
  const Ray ray = cam.ray(px, py);
  const Vec3 P0 = s.fv.worldToIndex(ray.origin), Dd = cdiv(ray.dir, s.sp);
  double tn = ray.tmin, tf = ray.tmax;
  if (!clipToBox(P0, Dd, Vec3{0, 0, 0}, Vec3{double(s.n[0] - 1), double(s.n[1] - 1), double(s.n[2] - 1)}, tn, tf))
    return;
  int A = 0;
  for (int a = 1; a < 3; ++a)
    if (std::fabs(Dd[a]) > std::fabs(Dd[A])) A = a;
  const int sgn = Dd[A] > 0 ? 1 : -1;
  const double pa = P0[A] + tn * Dd[A];
  const int64_t a_first = sgn > 0 ? int64_t(std::ceil(pa - 1e-9)) : int64_t(std::floor(pa + 1e-9));
  const double expo = opt.opacity_correction ? length(Dd) / std::fabs(Dd[A]) / opt.opacity_reference : 1.0;
  const Vec3 Ldir = -ray.dir;
  RayAccum acc;
  for (int64_t a_idx = a_first;; a_idx += sgn) {
    if (a_idx < 0 || a_idx >= s.n[A]) break;
    const double t = (double(a_idx) - P0[A]) / Dd[A];
    if (t > tf + 1e-9) break;
    int64_t ijk[3];
    for (int a = 0; a < 3; ++a)
      ijk[a] = a == A ? a_idx : std::clamp<int64_t>(int64_t(std::floor(P0[a] + t * Dd[a] + 0.5)), 0, s.n[a] - 1);
    acc.any = true;
    ++st.samples;
    const int64_t idx = ijk[0] * s.stride[0] + ijk[1] * s.stride[1] + ijk[2] * s.stride[2];
    if (s.mipm) {
      acc.keepMax(s.val[idx], t);
      continue;
    }
    const RGBA& q = s.rgba[idx];
    const double al = RayAccum::alpha(q, opt, expo);
    if (al <= 0) continue;
    double sh = 1.0;
    if (s.shaded) {
      ++st.normals_computed;
      sh = phongHeadlight(opt.light, s.voxelNormal(idx, ijk), Ldir);
    }
    if (s.cue) sh *= std::max(0.0, 1.0 - t / Zp);
    if (acc.composite(q, al, sh, opt.epsilon)) {
      const int64_t nxt = a_idx + sgn;
      if (nxt >= 0 && nxt < s.n[A] && (double(nxt) - P0[A]) / Dd[A] <= tf + 1e-9) ++st.terminated_rays;
      break;
    }
  }
  if (!acc.any) return;
  ++st.rays_hit;
  acc.store(out, s, Zp);
}

/// Perspective: the rays diverge, so no template is shared; every pixel traces its own path. No
/// base plane and no warp.
Image renderPerspective(const TemplateScene& s, const Camera& cam, const RenderOptions& opt,
                        std::vector<TemplateStats>& row_stats) {
  const Vec3 eye = s.eye;
  const double Zp = s.farthestCorner([&](const Vec3& p) { return length(p - eye); });
  const int W = cam.width(), H = cam.height();
  Image img(W, H, s.mipm);
  row_stats.assign(static_cast<size_t>(H), TemplateStats{});
  tbb::parallel_for(tbb::blocked_range<int>(0, H), [&](const tbb::blocked_range<int>& r) {
    for (int py = r.begin(); py != r.end(); ++py)
      for (int px = 0; px < W; ++px)
        tracePerspectiveRay(s, cam, opt, Zp, px, py, img.pixel(px, py), row_stats[size_t(py)]);
  });
  return img;
}

/// The parallel projection's template (1., once for the view) and the extended base plane it is
/// cast from: offsets of the template voxels from a ray's base voxel, the plane's extent, and
/// the depth of template step k for the ray through base voxel (i, j), affine in (i, j, k).
struct BasePlane {
  explicit BasePlane(const TemplateScene& s) : T(buildRayTemplate(cdiv(s.fwd, s.sp), s.fv.dims())) {
    A = T.axis, U = T.axis_u, V = T.axis_v;
    K = T.length();
    off.resize(static_cast<size_t>(K));
    for (int64_t k = 0; k < K; ++k)
      off[size_t(k)] =
          T.du[size_t(k)] * s.stride[U] + T.dv[size_t(k)] * s.stride[V] + (T.a0 + T.sign * k) * s.stride[A];
    const auto [du_min, du_max] = std::minmax_element(T.du.begin(), T.du.end());
    const auto [dv_min, dv_max] = std::minmax_element(T.dv.begin(), T.dv.end());
    iu0 = -*du_max, iv0 = -*dv_max;  // extended base plane, inclusive
    const int64_t iu1 = s.n[U] - 1 - *du_min, iv1 = s.n[V] - 1 - *dv_min;
    BW = int(iu1 - iu0 + 1), BH = int(iv1 - iv0 + 1);
    // z = dot(world(voxel) - eye, fwd)
    auto worldDepth = [&](double i, double j, double a) {
      Vec3 ijk;
      ijk[U] = i;
      ijk[V] = j;
      ijk[A] = a;
      return dot(s.fv.indexToWorld(ijk) - s.eye, s.fwd);
    };
    z00 = worldDepth(0, 0, double(T.a0));
    dz_i = worldDepth(1, 0, double(T.a0)) - z00, dz_j = worldDepth(0, 1, double(T.a0)) - z00;
    dz_k.resize(static_cast<size_t>(K));
    for (int64_t k = 0; k < K; ++k)
      dz_k[size_t(k)] = worldDepth(double(T.du[size_t(k)]), double(T.dv[size_t(k)]), double(T.a0 + T.sign * k)) - z00;
  }

  RayTemplate T;
  int A = 0, U = 0, V = 0;
  int64_t K = 0;
  std::vector<int64_t> off;
  int64_t iu0 = 0, iv0 = 0;
  int BW = 0, BH = 0;
  double z00 = 0, dz_i = 0, dz_j = 0;
  std::vector<double> dz_k;
};

/// 2./3. The template cast from base-plane pixel (bi, bj) and composited.
void castTemplate(const TemplateScene& s, const BasePlane& b, const RenderOptions& opt, double expo, int bi, int bj,
                  float* out, TemplateStats& st) {
  const int64_t i = b.iu0 + bi, j = b.iv0 + bj;
  const int U = b.U, V = b.V, A = b.A;
  const RayTemplate& T = b.T;
  ++st.rays;
  s.clearPixel(out);
  const int64_t base_idx = i * s.stride[U] + j * s.stride[V];
  const double zij = b.z00 + double(i) * b.dz_i + double(j) * b.dz_j;
  const Vec3 Ldir = -s.fwd;
  RayAccum acc;
  for (int64_t k = 0; k < b.K; ++k) {
    const int64_t u = i + T.du[size_t(k)], v = j + T.dv[size_t(k)];
    if (u < 0 || u >= s.n[U] || v < 0 || v >= s.n[V]) continue;
    acc.any = true;
    ++st.samples;
    const int64_t idx = base_idx + b.off[size_t(k)];
    if (s.mipm) {
      acc.keepMax(s.val[idx], zij + b.dz_k[size_t(k)]);
      continue;
    }
    const RGBA& q = s.rgba[idx];
    const double a = RayAccum::alpha(q, opt, expo);
    if (a <= 0) continue;
    double sh = 1.0;
    if (s.shaded) {
      int64_t ijk[3];
      ijk[U] = u;
      ijk[V] = v;
      ijk[A] = T.a0 + T.sign * k;
      ++st.normals_computed;
      sh = phongHeadlight(opt.light, s.voxelNormal(idx, ijk), Ldir);
    }
    if (s.cue) sh *= std::max(0.0, 1.0 - (zij + b.dz_k[size_t(k)]) / s.Z);
    if (acc.composite(q, a, sh, opt.epsilon)) {
      if (k + 1 < b.K) ++st.terminated_rays;
      break;
    }
  }
  if (!acc.any) return;
  ++st.rays_hit;
  acc.store(out, s, s.Z);
}

Image castBasePlane(const TemplateScene& s, const BasePlane& b, const RenderOptions& opt,
                    std::vector<TemplateStats>& row_stats) {
  const double expo = opt.opacity_correction ? b.T.step_length / opt.opacity_reference : 1.0;
  Image base(b.BW, b.BH, s.mipm);
  row_stats.assign(static_cast<size_t>(b.BH), TemplateStats{});
  tbb::parallel_for(tbb::blocked_range<int>(0, b.BH), [&](const tbb::blocked_range<int>& r) {
    for (int bj = r.begin(); bj != r.end(); ++bj)
      for (int bi = 0; bi < b.BW; ++bi)
        castTemplate(s, b, opt, expo, bi, bj, base.pixel(bi, bj), row_stats[size_t(bj)]);
  });
  return base;
}

/// 4. Warp: output pixel -> base-plane coordinates (affine), bilinear resampling.
Image warpToImage(const TemplateScene& s, const BasePlane& b, const Image& base, const Camera& cam) {
  const int W = cam.width(), H = cam.height();
  Image img(W, H, s.mipm);
  auto toBase = [&](double px, double py, double& bu, double& bv) {
    const Ray ray = cam.ray(px, py);
    const Vec3 P0 = s.fv.worldToIndex(ray.origin), Dd = cdiv(ray.dir, s.sp);
    const double t = (double(b.T.a0) - P0[b.A]) / Dd[b.A];
    bu = P0[b.U] + t * Dd[b.U] - double(b.iu0);
    bv = P0[b.V] + t * Dd[b.V] - double(b.iv0);
  };
  double u00, v00, u10, v10, u01, v01;
  toBase(0, 0, u00, v00);
  toBase(1, 0, u10, v10);
  toBase(0, 1, u01, v01);
  const double dudx = u10 - u00, dvdx = v10 - v00, dudy = u01 - u00, dvdy = v01 - v00;
  const float bgc[5] = {s.bg.r, s.bg.g, s.bg.b, s.bg.a, std::numeric_limits<float>::infinity()};
  const int nch = s.mipm ? 5 : 4;
  const int BW = b.BW, BH = b.BH;
  tbb::parallel_for(tbb::blocked_range<int>(0, H), [&](const tbb::blocked_range<int>& r) {
    for (int py = r.begin(); py != r.end(); ++py)
      for (int px = 0; px < W; ++px) {
        const double bu = u00 + px * dudx + py * dudy, bv = v00 + px * dvdx + py * dvdy;
        float* out = img.pixel(px, py);
        const double fu = std::floor(bu), fvv = std::floor(bv);
        const int i0 = int(fu), j0 = int(fvv);
        const double tu = bu - fu, tv = bv - fvv;
        if (!(bu > -1 && bu < BW && bv > -1 && bv < BH)) {
          for (int ch = 0; ch < nch; ++ch) out[ch] = bgc[ch];
          continue;
        }
        const float* q[4];
        int idx = 0;
        for (int dj = 0; dj < 2; ++dj)
          for (int di = 0; di < 2; ++di) {
            const int ii = i0 + di, jj = j0 + dj;
            q[idx++] = (ii >= 0 && ii < BW && jj >= 0 && jj < BH) ? base.pixel(ii, jj) : bgc;
          }
        for (int ch = 0; ch < nch; ++ch) {
          if (ch == 4) {
            const bool fin =
                std::isfinite(q[0][4]) && std::isfinite(q[1][4]) && std::isfinite(q[2][4]) && std::isfinite(q[3][4]);
            if (!fin) {
              out[4] = bgc[4];
              continue;
            }
          }
          const double top = q[0][ch] + (double(q[1][ch]) - q[0][ch]) * tu;
          const double bot = q[2][ch] + (double(q[3][ch]) - q[2][ch]) * tu;
          out[ch] = float(top + (bot - top) * tv);
        }
      }
  });
  return img;
}

double secondsSince(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

}  // namespace

Image renderTemplate(const AnyVolume& vol, const TransferFunction& tf, const Camera& cam, const RenderOptions& opt,
                     TemplateStats* stats, Image* base_plane) {
  const auto t_start = std::chrono::steady_clock::now();
  const Model m = opt.model;
  const bool levoy = m == Model::levoy_f2b || m == Model::unshaded || m == Model::depth_cue;
  const bool mipm = m == Model::mip || m == Model::depth_mip;
  if (!levoy && !mipm)
    throw InputError(std::string("volren: template-based viewing does not support model ") + modelName(m));
  if (opt.opacity_correction && !(opt.opacity_reference > 0)) throw InputError("volren: opacity_reference must be > 0");
  const Index3 dims = dimsOf(vol);
  if (dims[0] < 2 || dims[1] < 2 || dims[2] < 2) throw InputError("volren: every volume dimension must be >= 2");
  const TemplateScene s(vol, tf, cam, opt);
  std::vector<TemplateStats> row_stats;

  if (cam.projection() == Projection::Perspective) {
    Image img = renderPerspective(s, cam, opt, row_stats);
    if (stats) {
      *stats = sumRows(row_stats);  // no shared template, no base plane
      stats->seconds = secondsSince(t_start);
    }
    if (base_plane) *base_plane = Image();
    return img;
  }

  const BasePlane b(s);
  Image base = castBasePlane(s, b, opt, row_stats);
  const auto t_warp = std::chrono::steady_clock::now();
  Image img = warpToImage(s, b, base, cam);
  if (stats) {
    TemplateStats st = sumRows(row_stats);
    st.template_length = uint64_t(b.K);
    st.base_plane_pixels = uint64_t(b.BW) * uint64_t(b.BH);
    st.base_w = b.BW;
    st.base_h = b.BH;
    st.axis = b.A;
    st.warp_seconds = secondsSince(t_warp);
    st.seconds = secondsSince(t_start);
    *stats = st;
  }
  if (base_plane) *base_plane = std::move(base);
  return img;
}

}  // namespace voxlab::volren
