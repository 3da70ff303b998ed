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

#include "core/cancel.h"
#include "core/progress.h"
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
  rays += o.rays;
  rays_hit += o.rays_hit;
  samples += o.samples;
  terminated_rays += o.terminated_rays;
  normals_computed += o.normals_computed;
  normal_trilinear += o.normal_trilinear;
  normal_bilinear += o.normal_bilinear;
  rgba_trilinear += o.rgba_trilinear;
  rgba_bilinear += o.rgba_bilinear;
  value_trilinear += o.value_trilinear;
  value_bilinear += o.value_bilinear;
  trilinear_interps += o.trilinear_interps;
  bilinear_interps += o.bilinear_interps;
  voxel_lookups += o.voxel_lookups;
  classified_voxels += o.classified_voxels;
  classified_samples += o.classified_samples;
  return *this;
}
bool RenderStats::sameCounts(const RenderStats& o) const {
  return rays == o.rays && rays_hit == o.rays_hit && samples == o.samples && terminated_rays == o.terminated_rays &&
         normals_computed == o.normals_computed && normal_trilinear == o.normal_trilinear &&
         normal_bilinear == o.normal_bilinear && rgba_trilinear == o.rgba_trilinear &&
         rgba_bilinear == o.rgba_bilinear && value_trilinear == o.value_trilinear &&
         value_bilinear == o.value_bilinear && trilinear_interps == o.trilinear_interps &&
         bilinear_interps == o.bilinear_interps && voxel_lookups == o.voxel_lookups &&
         classified_voxels == o.classified_voxels && classified_samples == o.classified_samples;
}

OpCounts thesisOperations(const RenderStats& s) {
  // Table 3.1 (trilinear) and 3.2 (bilinear): columns normal, rgba, value.
  OpCounts c;
  auto add = [&](uint64_t n, uint64_t a, uint64_t su, uint64_t d, uint64_t m, uint64_t r, uint64_t vl, uint64_t tl) {
    c.add += n * a;
    c.sub += n * su;
    c.div += n * d;
    c.mul += n * m;
    c.sqrt += n * r;
    c.voxel_lookups += n * vl;
    c.table_lookups += n * tl;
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

  const Caster caster(vol, tf, cam, opt, /*raw_xray=*/true);
  const int W = cam.width(), H = cam.height();
  Image img(W, H, caster.with_depth);
  const bool xray = caster.xray;
  std::vector<double> xraw(xray ? size_t(W) * size_t(H) : 0, 0.0);
  std::vector<char> xhit(xray ? size_t(W) * size_t(H) : 0, 0);

  const int T = opt.tile;
  const int tx = (W + T - 1) / T, ty = (H + T - 1) / T;
  std::vector<RenderStats> tile_stats(size_t(tx) * size_t(ty));
  const uint64_t classified_n = caster.classified_n;
  auto pixel = [&](int px, int py, RenderStats& st) {
    const size_t pi = size_t(py) * size_t(W) + size_t(px);
    const bool hit = caster.trace(px, py, img.pixel(px, py), st, xray ? &xraw[pi] : nullptr);
    if (xray) xhit[pi] = hit ? 1 : 0;
  };

  ProgressTask progress("tiles", uint64_t(tx) * uint64_t(ty));
  tbb::parallel_for(tbb::blocked_range<int>(0, tx * ty), [&](const tbb::blocked_range<int>& r) {
    for (int ti = r.begin(); ti != r.end(); ++ti) {
      checkCancelled();
      progress.tick();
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
