// The DSR family's shared shading model, depth cue and colour maps. See shading.h.
#include "dsr/shading.h"

#include "dsr/dsr_internal.h"

namespace voxlab::dsr {
using namespace dsr_internal;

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
std::pair<double, double> depthSpan(const Camera& cam, const Vec3& lo, const Vec3& hi) {
  double mn = kInf, mx = 0;
  for (int q = 0; q < 8; ++q) {
    const Vec3 p{(q & 1) ? hi.x : lo.x, (q & 2) ? hi.y : lo.y, (q & 4) ? hi.z : lo.z};
    const double d =
        cam.projection() == Projection::Orthographic ? dot(p - cam.eye(), cam.forward()) : length(p - cam.eye());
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

}  // namespace voxlab::dsr
