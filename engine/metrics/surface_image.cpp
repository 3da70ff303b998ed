// Surface render accuracy against ground truth. See surface_image.h.
#include "metrics/surface_image.h"

#include <tbb/parallel_for.h>

#include <algorithm>
#include <cmath>
#include <string>

#include "core/error.h"
#include "core/ray_box.h"

#include "metrics/embree_render.h"

namespace voxlab::metrics {
namespace surface_image_internal {

/// The ray's span inside the box [lo, hi] (slabs), from [tmin, tmax].
bool clip(const Ray& r, Vec3 lo, Vec3 hi, double& t0, double& t1) {
  t0 = r.tmin;
  t1 = r.tmax;
  return clipToBox(r.origin, r.dir, lo, hi, t0, t1);
}

SurfaceTruth emptyTruth(const Camera& cam) {
  SurfaceTruth tr;
  tr.hit.assign(size_t(cam.width()) * size_t(cam.height()), 0);
  tr.t.assign(tr.hit.size(), 0);
  tr.n.assign(tr.hit.size(), Vec3{});
  return tr;
}

template <class Value, class Grad>
SurfaceTruth marchTruth(Value&& value, Grad&& grad, double tau, const Camera& cam, Vec3 lo, Vec3 hi, double step) {
  const int w = cam.width(), h = cam.height();
  SurfaceTruth tr = emptyTruth(cam);
  tbb::parallel_for(0, h, [&](int y) {
    for (int x = 0; x < w; ++x) {
      const size_t q = size_t(y) * size_t(w) + size_t(x);
      const Ray r = cam.ray(x, y);
      double t0, t1;
      if (!clip(r, lo, hi, t0, t1)) continue;
      double ta = t0;
      bool ina = value(r.origin + r.dir * ta) >= tau;
      for (;;) {
        const double tb = std::min(ta + step, t1);
        const bool inb = value(r.origin + r.dir * tb) >= tau;
        if (inb != ina) {
          double a = ta, b = tb;
          for (int it = 0; it < 60; ++it) {
            const double m = 0.5 * (a + b);
            if ((value(r.origin + r.dir * m) >= tau) == ina) a = m;
            else b = m;
          }
          const double tt = 0.5 * (a + b);
          tr.hit[q] = 1;
          tr.t[q] = tt;
          tr.n[q] = -normalize(grad(r.origin + r.dir * tt));
          break;
        }
        if (tb >= t1) break;
        ta = tb;
      }
    }
  });
  return tr;
}

/// Mean, 95th percentile, largest and RMS of the errors (sorts v).
struct Summary {
  double mean, p95, max, rms;
};
Summary summarise(std::vector<double>& v) {
  double s = 0, s2 = 0;
  for (double e : v) {
    s += e;
    s2 += e * e;
  }
  std::sort(v.begin(), v.end());
  return {s / double(v.size()), v[std::min(v.size() - 1, size_t(0.95 * double(v.size())))], v.back(),
          std::sqrt(s2 / double(v.size()))};
}

}  // namespace surface_image_internal

using namespace surface_image_internal;

SurfaceTruth fieldTruth(const AnalyticField& f, double tau, const Camera& cam, Vec3 lo, Vec3 hi, double step) {
  return marchTruth([&](const Vec3& q) { return f.value(q); }, [&](const Vec3& q) { return f.gradient(q); }, tau, cam,
                    lo, hi, step);
}

SurfaceTruth trilinearTruth(const Volume<float>& vol, double tau, const Camera& cam, Vec3 lo, Vec3 hi, double step) {
  auto value = [&](const Vec3& q) { return vol.sampleWorld(q); };
  auto grad = [&](const Vec3& q) {
    const Vec3 ijk = vol.worldToIndex(q);
    const double e = 1e-5;
    Vec3 g;
    for (int a = 0; a < 3; ++a) {
      Vec3 lo2 = ijk, hi2 = ijk;
      lo2[a] -= e;
      hi2[a] += e;
      g[a] = (vol.sample(hi2) - vol.sample(lo2)) / (2 * e * vol.spacing()[a]);
    }
    return g;
  };
  return marchTruth(value, grad, tau, cam, lo, hi, step);
}

SurfaceTruth meshTruth(const Mesh& m, const Camera& cam, Vec3 lo, Vec3 hi) {
  EmbreeScene scene(m);
  const int w = cam.width(), h = cam.height();
  SurfaceTruth tr = emptyTruth(cam);
  tbb::parallel_for(0, h, [&](int y) {
    for (int x = 0; x < w; ++x) {
      const size_t q = size_t(y) * size_t(w) + size_t(x);
      Ray r = cam.ray(x, y);
      double t0, t1;
      if (!clip(r, lo, hi, t0, t1)) continue;
      r.tmin = t0;
      r.tmax = t1;
      const auto hit = scene.intersect(r);
      if (!hit.hit) continue;
      tr.hit[q] = 1;
      tr.t[q] = hit.t;
      tr.n[q] = hit.ng;
    }
  });
  return tr;
}

SurfaceImageStats compareSurfaceImage(const Image& g, const SurfaceTruth& truth, double voxel, bool has_normals,
                                      bool unsigned_normals) {
  const int w = g.width(), h = g.height();
  if (truth.hit.size() != size_t(w) * size_t(h))
    throw InputError("metric.surface_image: the geometry image is " + std::to_string(w) + "x" + std::to_string(h) +
                     ", its truth has " + std::to_string(truth.hit.size()) + " pixels");
  SurfaceImageStats st;
  std::vector<double> de, ne;
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      const size_t q = size_t(y) * size_t(w) + size_t(x);
      const float* px = g.pixel(x, y);
      const bool m = px[3] > 0, tr = truth.hit[q] != 0;
      st.truth_hits += tr;
      st.method_hits += m;
      if (tr && !m) ++st.holes;
      if (m && !tr) ++st.false_hits;
      if (!(m && tr)) continue;
      ++st.compared;
      de.push_back(std::fabs(double(px[4]) - truth.t[q]) / voxel);
      if (has_normals) {
        const Vec3 N{px[0], px[1], px[2]};
        double ang = 90;
        if (length(N) > 0) {
          double c = dot(normalize(N), truth.n[q]);
          if (unsigned_normals) c = std::fabs(c);
          ang = std::acos(std::clamp(c, -1.0, 1.0)) * 180 / M_PI;
        }
        ne.push_back(ang);
        ++st.normals_compared;
      }
    }
  st.pixels = uint64_t(w) * uint64_t(h);
  st.hole_fraction = st.truth_hits ? double(st.holes) / double(st.truth_hits) : 0;
  if ((st.has_depth = !de.empty())) {
    const Summary s = summarise(de);
    st.depth_mean = s.mean;
    st.depth_p95 = s.p95;
    st.depth_max = s.max;
    st.depth_rms = s.rms;
  }
  if ((st.has_normal = !ne.empty())) {
    const Summary s = summarise(ne);
    st.normal_mean = s.mean;
    st.normal_p95 = s.p95;
    st.normal_max = s.max;
  }
  return st;
}

}  // namespace voxlab::metrics
