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

void TransverseBits::allocate(int64_t cx, int64_t cy, int64_t cz) {
  cx_ = cx;
  cy_ = cy;
  cz_ = cz;
  wpr_ = (cx_ + 63) / 64;
  bx_ = (cx_ + kBlock - 1) / kBlock;
  by_ = (cy_ + kBlock - 1) / kBlock;
  bz_ = (cz_ + kBlock - 1) / kBlock;
  if (layout_ == Traversal::plain) words_.assign(size_t(wpr_ * cy_ * cz_), 0);
}

void TransverseBits::finish() {
  count_ = 0;
  for (uint64_t w : words_) count_ += uint64_t(__builtin_popcountll(w));
  for (uint64_t w : lines_) count_ += uint64_t(__builtin_popcountll(w));
  blocks_.assign(size_t(bx_ * by_ * bz_), 0);
  if (layout_ == Traversal::blocks) {
    for (size_t b = 0; b < index_.size(); ++b) blocks_[b] = index_[b] != 0;
    return;
  }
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

bool TransverseBits::test(int64_t i, int64_t j, int64_t k) const {
  if (layout_ == Traversal::plain) return (words_[size_t((k * cy_ + j) * wpr_ + (i >> 6))] >> (i & 63)) & 1u;
  const size_t b = size_t(((k / kBlock) * by_ + j / kBlock) * bx_ + i / kBlock);
  if (!index_[b]) return false;
  const int64_t q = ((k & 7) << 6) | ((j & 7) << 3) | (i & 7);
  return (line(b)[q >> 6] >> (q & 63)) & 1u;
}

bool TransverseBits::operator==(const TransverseBits& o) const {
  return layout_ == o.layout_ && cx_ == o.cx_ && cy_ == o.cy_ && cz_ == o.cz_ && count_ == o.count_ &&
         words_ == o.words_ && lines_ == o.lines_ && index_ == o.index_ && blocks_ == o.blocks_;
}

TransverseBits::TransverseBits(const Volume<float>& v, const std::vector<double>& thresholds, Traversal layout)
    : layout_(layout) {
  checkVolume(v);
  allocate(v.nx() - 1, v.ny() - 1, v.nz() - 1);
  const DenseCells cells(v);
  if (layout_ == Traversal::blocks) {
    fillLines([&](int64_t bi, int64_t bj, int64_t bk, uint64_t w[8]) { blockLine(cells, bi, bj, bk, thresholds, w); });
    finish();
    return;
  }
  tbb::parallel_for(int64_t(0), cz_, [&](int64_t k) {
    double cv[8];
    for (int64_t j = 0; j < cy_; ++j) {
      uint64_t* row = &words_[size_t((k * cy_ + j) * wpr_)];
      for (int64_t i = 0; i < cx_; ++i) {
        cells.corners(i, j, k, cv);
        if (transverse(cv, thresholds)) row[i >> 6] |= uint64_t(1) << (i & 63);
      }
    }
  });
  finish();
}

RenderResult render(const Volume<float>& vol, const Camera& cam, const DsrOptions& opt, DsrStats* stats) {
  checkVolume(vol);
  TransverseBits bits(vol, {opt.threshold}, opt.traversal);
  return render(vol, bits, cam, opt, stats);
}

namespace direct_internal {

/// What every tile of one render reads: the voxels, their frame and bit volume, the view, the
/// depth cue and the cut's depth ranges. Cells is DenseCells or SparseCellsOf<T>: the same code
/// renders both, so the images agree bit for bit.
template <class Cells>
struct Scene {
  Scene(const Cells& c, const TransverseBits& b, const Camera& cm, const DsrOptions& o)
      : cells(c), f(c.frame), bits(b), cam(cm), opt(o), taus{o.threshold} {
    zmax = maxDepth(cam, f.worldMin(), f.worldMax());
    cue = depthCue(cam, f.worldMin(), f.worldMax());
    if (!opt.planes.empty()) ranges = depthBuffers(cam, opt.planes, zmax);
  }
  const Cells& cells;
  const CellFrame& f;
  const TransverseBits& bits;
  const Camera& cam;
  const DsrOptions& opt;
  std::vector<double> taus;
  double zmax = 0;
  DepthCue cue;
  std::vector<DepthRange> ranges;

  Vec3 surfaceColour(const Vec3& p_world, DsrStats& ts) const {
    if (!opt.texture) return opt.shading.colour;
    ++ts.texture_samples;
    const double span = opt.texture_hi - opt.texture_lo;
    const double t = span != 0 ? (opt.texture->sampleWorld(p_world) - opt.texture_lo) / span : 0.0;
    return cmul(colourMap(opt.colour_map, t), opt.shading.colour);
  }
  void reflect(const Ray& primary, const IRay& ir0, CellTracer<Cells>& tracer, DsrStats& ts, float* px) const;
  void pixel(int x, int y, CellTracer<Cells>& tracer, DsrStats& ts, float* img, float* geo) const;
};

/// The mirror on the face through which `r` leaves the box, or null.
inline const Mirror* exitMirror(const std::vector<Mirror>& mirrors, const Ray& r, Vec3 blo, Vec3 bhi, int& axis) {
  axis = -1;
  double best = kInf;
  for (int a = 0; a < 3; ++a) {
    if (r.dir[a] == 0) continue;
    const double te = ((r.dir[a] > 0 ? bhi[a] : blo[a]) - r.origin[a]) / r.dir[a];
    if (te < best) {
      best = te;
      axis = a;
    }
  }
  if (axis < 0) return nullptr;
  const int side = r.dir[axis] > 0 ? 1 : -1;
  const Mirror* m = nullptr;
  for (const Mirror& mm : mirrors)
    if (mm.axis == axis && mm.side == side) m = &mm;
  return m;
}

// A ray that leaves the box through a mirrored face is reflected back into it (§4.4.3).
template <class Cells>
void Scene<Cells>::reflect(const Ray& primary, const IRay& ir0, CellTracer<Cells>& tracer, DsrStats& ts,
                           float* px) const {
  const Vec3 blo = f.worldMin(), bhi = f.worldMax();
  Ray r = primary;
  IRay ir = ir0;
  Vec3 acc{0, 0, 0}, weight{1, 1, 1};
  bool any = false;
  for (int b = 0; b < opt.mirror_bounces; ++b) {
    int axis;
    const Mirror* m = exitMirror(opt.mirrors, r, blo, bhi, axis);
    if (!m) break;
    any = true;
    const int side = r.dir[axis] > 0 ? 1 : -1;
    Vec3 p = r.origin + r.dir * ir.t1;
    p[axis] = side > 0 ? bhi[axis] : blo[axis];
    const double base = std::clamp(opt.shading.light.Ia * opt.shading.light.ka, 0.0, 1.0);
    acc += cmul(weight, m->colour) * ((1 - m->reflectivity) * base);
    weight = cmul(weight, m->colour) * m->reflectivity;
    Vec3 d = r.dir;
    d[axis] = -d[axis];
    r = Ray{p, d, 0, kInf};
    ir = toIndex(f, r, 0, 0);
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
}

template <class Cells>
void Scene<Cells>::pixel(int x, int y, CellTracer<Cells>& tracer, DsrStats& ts, float* img, float* geo) const {
  const size_t pix = size_t(y) * size_t(cam.width()) + size_t(x);
  float* px = img + 5 * pix;
  float* gx = geo + 5 * pix;
  writeMiss(px);
  writeMiss(gx);
  ++ts.rays;
  const Ray ray = cam.ray(x, y);
  const IRay ir = toIndex(f, ray, 0, 0);
  if (!(ir.t0 <= ir.t1)) return;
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

template <class Cells>
RenderResult renderCells(const Cells& cells, const TransverseBits& bits, const Camera& cam, const DsrOptions& opt,
                         DsrStats* stats) {
  checkFrame(cells.frame);
  const int w = cam.width(), h = cam.height();
  RenderResult res{Image(w, h, true), Image(w, h, true)};
  const Scene<Cells> scene(cells, bits, cam, opt);
  float* img = res.image.pixel(0, 0);
  float* geo = res.geometry.pixel(0, 0);
  DsrStats st = forTiles<DsrStats>(w, h, opt.tile, [&](int x0, int y0, int x1, int y1, DsrStats& ts) {
    CellTracer<Cells> tracer(cells, bits, scene.taus, opt.intersection, opt.traversal);
    for (int y = y0; y < y1; ++y)
      for (int x = x0; x < x1; ++x) scene.pixel(x, y, tracer, ts, img, geo);
  });
  st.transverse_cells = bits.count();
  st.bit_volume_bytes = bits.bytes();
  if (stats) *stats = st;
  return res;
}

}  // namespace direct_internal

RenderResult render(const Volume<float>& vol, const TransverseBits& bits, const Camera& cam, const DsrOptions& opt,
                    DsrStats* stats) {
  checkVolume(vol);
  return direct_internal::renderCells(DenseCells(vol), bits, cam, opt, stats);
}

RenderResult render(const SparseCells& cells, const TransverseBits& bits, const Camera& cam, const DsrOptions& opt,
                    DsrStats* stats) {
  RenderResult r =
      std::visit([&](const auto& c) { return direct_internal::renderCells(c, bits, cam, opt, stats); }, cells.cells);
  if (stats) {
    stats->slot_table_bytes = cells.bytes();
    stats->leaf_slots = std::visit([](const auto& c) { return c.leaf_slots; }, cells.cells);
    stats->bit_blocks_examined = bits.blocksExamined();
  }
  return r;
}

}  // namespace voxlab::dsr
