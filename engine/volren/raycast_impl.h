// Internal to engine/volren: the samplers (trilinear, jumps, bilinear on cell faces), per-sample
// classification/normal interpolation, shading and ray clipping that render() (raycast.cpp) and
// the adaptive renderer (adaptive.cpp) share, so a pixel traced by either is bit-identical.
// Include only from engine/volren/*.cpp (internal linkage: each includer gets its own copy).
#pragma once

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <string>
#include <vector>

#include "core/error.h"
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
  double d_vox = 1;       // interval in voxels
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
    if (L.face < 0) { ++st.value_trilinear; ++st.trilinear_interps; st.voxel_lookups += 8; }
    else { ++st.value_bilinear; ++st.bilinear_interps; st.voxel_lookups += 4; }
    const float* v = c.val;
    return interp(c, L, [v](size_t i) { return double(v[i]); });
  }
  V4 rgba(const Loc& L) {
    if (L.face < 0) { ++st.rgba_trilinear; st.trilinear_interps += 4; st.voxel_lookups += 8; }
    else { ++st.rgba_bilinear; st.bilinear_interps += 4; st.voxel_lookups += 4; }
    const RGBA* q = c.rgba;
    return interp(c, L, [q](size_t i) { const RGBA& e = q[i]; return V4{e.r, e.g, e.b, e.a}; });
  }
  Vec3 normal(const Loc& L) {
    const uint64_t k = L.face < 0 ? 8 : 4;
    if (L.face < 0) { ++st.normal_trilinear; st.trilinear_interps += 3; }
    else { ++st.normal_bilinear; st.bilinear_interps += 3; }
    st.normals_computed += k;
    st.voxel_lookups += 6 * k;
    const Ctx& cc = c;
    return normalize(interp(c, L, [&cc](size_t i) { return voxelNormal(cc, i); }));
  }
};

inline double phong(const Lighting& l, const Vec3& N, const Vec3& Ldir) {
  if (N == Vec3{0, 0, 0}) return std::clamp(l.Ia * l.ka + l.Ip * l.kd, 0.0, 1.0);
  const double ct = std::fabs(dot(N, Ldir));
  const double ca = std::max(0.0, 2 * ct * ct - 1);
  return std::clamp(l.Ia * l.ka + l.Ip * (l.kd * ct + l.ks * std::pow(ca, l.n)), 0.0, 1.0);
}

void hsvToRgb(double h_deg, double s, double v, float out[3]) {
  h_deg = std::fmod(std::max(h_deg, 0.0), 360.0);
  const double C = v * s, X = C * (1 - std::fabs(std::fmod(h_deg / 60.0, 2.0) - 1)), m = v - C;
  double r = 0, g = 0, b = 0;
  const int sector = int(h_deg / 60.0);
  switch (sector) {
    case 0: r = C; g = X; break;
    case 1: r = X; g = C; break;
    case 2: g = C; b = X; break;
    case 3: g = X; b = C; break;
    case 4: r = X; b = C; break;
    default: r = C; b = X; break;
  }
  out[0] = float(r + m); out[1] = float(g + m); out[2] = float(b + m);
}

Seg clipRay(const Ctx& c, const RenderOptions& opt, const Ray& ray, const Vec3& P0, const Vec3& D) {
  Seg s;
  double tn = ray.tmin, tf = ray.tmax;
  for (int a = 0; a < 3; ++a) {
    const double hiA = double(c.n[a] - 1);
    if (D[a] == 0) {
      if (P0[a] < 0 || P0[a] > hiA) return s;
      continue;
    }
    double t1 = (0 - P0[a]) / D[a], t2 = (hiA - P0[a]) / D[a];
    if (t1 > t2) std::swap(t1, t2);
    tn = std::max(tn, t1);
    tf = std::min(tf, t2);
  }
  if (!(tn <= tf)) return s;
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
    if (D[A] > 0) { f0 = int64_t(std::ceil(pa - tol)); s.dface = 1; }
    else { f0 = int64_t(std::floor(pa + tol)); s.dface = -1; }
    s.face0 = f0;
    s.axis = A;
    s.t0 = std::max(tn, (double(f0) - P0[A]) / D[A]);
  }
  const double span = tf - s.t0;
  s.K = span < -1e-12 * s.dt ? 0 : int64_t(std::floor(std::max(span, 0.0) / s.dt + 1e-9)) + 1;
  return s;
}

}  // namespace
}  // namespace voxlab::volren
