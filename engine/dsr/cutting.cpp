// Cutting planes and the intersection buffer (§4.5.3). See cutting.h.
#include "dsr/cutting.h"

#include "dsr/dsr_internal.h"

namespace voxlab::dsr {
using namespace dsr_internal;

namespace {
struct DRange {
  double near, far;
};
}  // namespace

DepthRange depthRange(const std::vector<Plane>& planes, const Ray& ray, double max_depth) {
  DRange r{0, max_depth};
  for (const Plane& pl : planes) {
    const double rn = dot(ray.dir, pl.n);
    const double c0 = pl.eval(ray.origin);
    if (rn == 0) {
      if (c0 < 0) {
        r.near = max_depth;
        r.far = 0;
      }
      continue;
    }
    const double t = -c0 / rn;
    if (rn > 0) r.near = std::max(r.near, t);
    else r.far = std::min(r.far, t);
  }
  return {float(r.near), float(r.far)};
}

std::vector<DepthRange> depthBuffers(const Camera& cam, const std::vector<Plane>& planes, double max_depth) {
  const int w = cam.width(), h = cam.height();
  std::vector<DepthRange> out(size_t(w) * size_t(h), DepthRange{0, float(max_depth)});
  if (planes.empty()) return out;
  if (cam.projection() != Projection::Orthographic) {
    tbb::parallel_for(0, h, [&](int y) {
      for (int x = 0; x < w; ++x) out[size_t(y) * size_t(w) + size_t(x)] = depthRange(planes, cam.ray(x, y), max_depth);
    });
    return out;
  }
  // Orthographic: one direction; the origin of pixel (x, y) is o00 + x·ox + y·oy, so every plane's
  // C(origin) is affine in (x, y) and each plane's depth is a multiply-add per pixel.
  const Ray r00 = cam.ray(0, 0);
  const Vec3 ox = cam.ray(1, 0).origin - r00.origin, oy = cam.ray(0, 1).origin - r00.origin;
  struct P {
    double c0, cx, cy, rn;
  };
  std::vector<P> ps;
  for (const Plane& pl : planes) ps.push_back({pl.eval(r00.origin), dot(pl.n, ox), dot(pl.n, oy), dot(pl.n, r00.dir)});
  tbb::parallel_for(0, h, [&](int y) {
    for (int x = 0; x < w; ++x) {
      DRange r{0, max_depth};
      for (const P& p : ps) {
        const double c = p.c0 + double(x) * p.cx + double(y) * p.cy;
        if (p.rn == 0) {
          if (c < 0) {
            r.near = max_depth;
            r.far = 0;
          }
          continue;
        }
        const double t = -c / p.rn;
        if (p.rn > 0) r.near = std::max(r.near, t);
        else r.far = std::min(r.far, t);
      }
      out[size_t(y) * size_t(w) + size_t(x)] = {float(r.near), float(r.far)};
    }
  });
  return out;
}

namespace cutting_internal {

void checkThresholds(const BufferOptions& opt) {
  if (opt.thresholds.empty()) throw InputError("cut.buffer: at least one threshold is needed");
  if (opt.thresholds.size() > 65535) throw InputError("cut.buffer: at most 65535 thresholds");
}

/// The buffer cast through the voxels of `cells` (DenseCells or SparseCellsOf<T>): one code
/// for both, so a sparse volume's buffer equals its densified box's.
template <class Cells>
IntersectionBuffer castCells(const Cells& cells, const TransverseBits& bits, const Camera& cam,
                             const BufferOptions& opt, DsrStats* stats) {
  const CellFrame& frame = cells.frame;
  const int w = cam.width(), h = cam.height();
  const DepthCue cue = depthCue(cam, frame.worldMin(), frame.worldMax());
  const int tile = std::max(opt.tile, 1);
  const int tx = (w + tile - 1) / tile, ty = (h + tile - 1) / tile;
  struct TileOut {
    std::vector<BufferEntry> e;
    std::vector<uint32_t> count;  // per pixel of the tile, row-major within the tile
  };
  std::vector<TileOut> tiles(size_t(tx) * size_t(ty));
  DsrStats st = forTiles<DsrStats>(w, h, tile, [&](int x0, int y0, int x1, int y1, DsrStats& ts) {
    TileOut& out = tiles[size_t(y0 / tile) * size_t(tx) + size_t(x0 / tile)];
    out.count.assign(size_t(x1 - x0) * size_t(y1 - y0), 0);
    CellTracer<Cells> tracer(cells, bits, opt.thresholds, opt.intersection);
    size_t q = 0;
    for (int y = y0; y < y1; ++y)
      for (int x = x0; x < x1; ++x, ++q) {
        ++ts.rays;
        const Ray ray = cam.ray(x, y);
        const IRay ir = toIndex(frame, ray, 0, 0);
        if (!(ir.t0 <= ir.t1)) continue;
        ++ts.rays_in_box;
        uint32_t k = 0;
        tracer.trace(ir, ts, [&](const Crossing& c) {
          const Vec3 N = tracer.normal(c);
          ++ts.normals;
          BufferEntry e;
          e.depth = float(c.t);
          e.intensity = shadeIntensity(opt.shading, N, -ray.dir, double(e.depth) - cue.front, cue.span);
          for (int a = 0; a < 3; ++a) e.n[a] = int16_t(std::lround(std::clamp(N[a], -1.0, 1.0) * 32767));
          e.surface = c.surface;
          out.e.push_back(e);
          ++k;
          return false;
        });
        out.count[q] = k;
        if (k) ++ts.hit_pixels;
      }
  });
  IntersectionBuffer buf;
  buf.width = w;
  buf.height = h;
  buf.thresholds = opt.thresholds;
  buf.shading = opt.shading;
  buf.cue_front = cue.front;
  buf.cue_span = cue.span;
  buf.offsets.assign(size_t(w) * size_t(h) + 1, 0);
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      const TileOut& t = tiles[size_t(y / tile) * size_t(tx) + size_t(x / tile)];
      const int tw = std::min(tile, w - (x / tile) * tile);
      const size_t q = size_t(y % tile) * size_t(tw) + size_t(x % tile);
      buf.offsets[size_t(y) * size_t(w) + size_t(x) + 1] = t.count[q];
    }
  for (size_t i = 1; i < buf.offsets.size(); ++i) buf.offsets[i] += buf.offsets[i - 1];
  buf.entries.resize(buf.offsets.back());
  tbb::parallel_for(0, tx * ty, [&](int ti) {
    const TileOut& t = tiles[size_t(ti)];
    const int x0 = (ti % tx) * tile, y0 = (ti / tx) * tile;
    const int x1 = std::min(x0 + tile, w), y1 = std::min(y0 + tile, h);
    size_t src = 0, q = 0;
    for (int y = y0; y < y1; ++y)
      for (int x = x0; x < x1; ++x, ++q) {
        const size_t dst = buf.offsets[size_t(y) * size_t(w) + size_t(x)];
        std::copy(t.e.begin() + long(src), t.e.begin() + long(src + t.count[q]), buf.entries.begin() + long(dst));
        src += t.count[q];
      }
  });
  st.transverse_cells = bits.count();
  st.bit_volume_bytes = bits.bytes();
  if (stats) *stats = st;
  return buf;
}

}  // namespace cutting_internal

IntersectionBuffer castBuffer(const Volume<float>& vol, const Camera& cam, const BufferOptions& opt, DsrStats* stats) {
  checkVolume(vol);
  cutting_internal::checkThresholds(opt);
  const TransverseBits bits(vol, opt.thresholds);
  return cutting_internal::castCells(DenseCells(vol), bits, cam, opt, stats);
}

IntersectionBuffer castBuffer(const SparseCells& cells, const Camera& cam, const BufferOptions& opt, DsrStats* stats) {
  checkFrame(cells.frame());
  cutting_internal::checkThresholds(opt);
  const TransverseBits bits(cells, opt.thresholds);
  IntersectionBuffer b =
      std::visit([&](const auto& c) { return cutting_internal::castCells(c, bits, cam, opt, stats); }, cells.cells);
  if (stats) {
    stats->slot_table_bytes = cells.bytes();
    stats->leaf_slots = std::visit([](const auto& c) { return c.leaf_slots; }, cells.cells);
    stats->bit_blocks_examined = bits.blocksExamined();
  }
  return b;
}

namespace {
/// The comparisons of §4.5.3: the first entry with Dnear <= depth <= Dfar, or null.
template <class Draw, class Miss>
void extractLoop(const IntersectionBuffer& buf, const std::vector<DepthRange>* near_far, ExtractStats* stats,
                 Draw&& draw, Miss&& miss) {
  const uint32_t* off = buf.offsets.data();
  const BufferEntry* ent = buf.entries.data();
  const size_t npix = size_t(buf.width) * size_t(buf.height);
  ExtractStats es;
  if (!near_far) {
    for (size_t p = 0; p < npix; ++p) {
      if (off[p] != off[p + 1]) {
        draw(p, ent[off[p]]);
        ++es.drawn_pixels;
      } else miss(p);
    }
  } else {
    const DepthRange* nf = near_far->data();
    for (size_t p = 0; p < npix; ++p) {
      const float n = nf[p].near, f = nf[p].far;
      const BufferEntry* e = ent + off[p];
      const BufferEntry* end = ent + off[p + 1];
      for (; e != end; ++e) {
        ++es.comparisons;
        if (e->depth > f) {
          e = end;
          break;
        }
        ++es.comparisons;
        if (e->depth >= n) break;
      }
      if (e != end) {
        draw(p, *e);
        ++es.drawn_pixels;
      } else miss(p);
    }
  }
  if (stats) *stats = es;
}
}  // namespace

void extractInto(const IntersectionBuffer& buf, const std::vector<DepthRange>* near_far,
                 const std::vector<Vec3>& colours, Image& out, ExtractStats* stats) {
  if (out.width() != buf.width || out.height() != buf.height || !out.hasDepth())
    throw InputError("extractInto: the image must match the buffer's size and have depth");
  if (near_far && near_far->size() != size_t(buf.width) * size_t(buf.height))
    throw InputError("extractInto: depth buffers of the wrong size");
  float* o = out.pixel(0, 0);
  const Vec3 white{1, 1, 1};
  extractLoop(
      buf, near_far, stats,
      [&](size_t p, const BufferEntry& x) {
        writeHit(o + 5 * p, x.intensity, x.surface < colours.size() ? colours[x.surface] : white, x.depth);
      },
      [&](size_t p) { writeMiss(o + 5 * p); });
}

void extractRelit(const IntersectionBuffer& buf, const Camera& cam, const std::vector<DepthRange>* near_far,
                  const std::vector<Vec3>& colours, const Vec3& light, Image& out, ExtractStats* stats) {
  if (out.width() != buf.width || out.height() != buf.height || !out.hasDepth() || cam.width() != buf.width ||
      cam.height() != buf.height)
    throw InputError("extractRelit: the image and camera must match the buffer's size (image with depth)");
  if (near_far && near_far->size() != size_t(buf.width) * size_t(buf.height))
    throw InputError("extractRelit: depth buffers of the wrong size");
  const Vec3 L = normalize(light);
  if (L == Vec3{0, 0, 0}) throw InputError("extractRelit: the light direction is zero");
  float* o = out.pixel(0, 0);
  const Vec3 white{1, 1, 1};
  const bool ortho = cam.projection() == Projection::Orthographic;
  const Vec3 Vortho = -cam.forward();
  const int w = buf.width;
  extractLoop(
      buf, near_far, stats,
      [&](size_t p, const BufferEntry& x) {
        const Vec3 V = ortho ? Vortho : -cam.ray(double(p % size_t(w)), double(p / size_t(w))).dir;
        const Vec3 N = normalize(Vec3{double(x.n[0]), double(x.n[1]), double(x.n[2])});
        const float I = shadeIntensityLight(buf.shading, N, V, L, double(x.depth) - buf.cue_front, buf.cue_span);
        writeHit(o + 5 * p, I, x.surface < colours.size() ? colours[x.surface] : white, x.depth);
      },
      [&](size_t p) { writeMiss(o + 5 * p); });
}

void extractIntensity(const IntersectionBuffer& buf, const std::vector<DepthRange>* near_far, float* out,
                      ExtractStats* stats) {
  if (near_far && near_far->size() != size_t(buf.width) * size_t(buf.height))
    throw InputError("extractIntensity: depth buffers of the wrong size");
  extractLoop(
      buf, near_far, stats, [&](size_t p, const BufferEntry& x) { out[p] = x.intensity; },
      [&](size_t p) { out[p] = 0.0f; });
}

Image extractImage(const IntersectionBuffer& buf, const Camera& cam, const std::vector<Plane>& planes,
                   const std::vector<Vec3>& colours, ExtractStats* stats, const std::vector<DepthRange>* near_far) {
  if (cam.width() != buf.width || cam.height() != buf.height)
    throw InputError("extractImage: camera and buffer sizes differ");
  if (!near_far && !planes.empty())
    throw InputError("extractImage: pass the depth buffers (depthBuffers) for a non-empty plane set");
  Image img(buf.width, buf.height, true);
  extractInto(buf, planes.empty() ? nullptr : near_far, colours, img, stats);
  return img;
}

}  // namespace voxlab::dsr
