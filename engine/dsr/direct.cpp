// Direct surface rendering (§4.4). See direct.h.
#include "dsr/direct.h"

#include "dsr/cutting.h"
#include "dsr/dsr_internal.h"

namespace voxlab::dsr {
using namespace dsr_internal;

DsrStats& DsrStats::operator+=(const DsrStats& o) {
  rays += o.rays;
  rays_in_box += o.rays_in_box;
  cells_visited += o.cells_visited;
  transverse_tested += o.transverse_tested;
  face_values += o.face_values;
  intersections += o.intersections;
  normals += o.normals;
  hit_pixels += o.hit_pixels;
  blocks_visited += o.blocks_visited;
  reflected_rays += o.reflected_rays;
  texture_samples += o.texture_samples;
  return *this;
}

TransverseBits::TransverseBits(const Volume<float>& v, const std::vector<double>& thresholds) {
  checkVolume(v);
  cx_ = v.nx() - 1;
  cy_ = v.ny() - 1;
  cz_ = v.nz() - 1;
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
        const float c[8] = {d[q],      d[q + 1],      d[q + sy],      d[q + sy + 1],
                            d[q + sz], d[q + sz + 1], d[q + sz + sy], d[q + sz + sy + 1]};
        float mn = c[0], mx = c[0];
        for (int e = 1; e < 8; ++e) {
          mn = std::min(mn, c[e]);
          mx = std::max(mx, c[e]);
        }
        bool t = false;
        for (double tau : thresholds) t = t || (double(mn) < tau && tau <= double(mx));
        if (t) {
          row[i >> 6] |= uint64_t(1) << (i & 63);
          ++cnt;
        }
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
        if (te < best) {
          best = te;
          axis = a;
        }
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
    px[0] = float(acc.x);
    px[1] = float(acc.y);
    px[2] = float(acc.z);
    px[3] = 1.0f;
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

}  // namespace voxlab::dsr
