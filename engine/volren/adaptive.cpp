// Image-space adaptive rendering (thesis §3.5.1). See adaptive.h.
//
// The samplers, tracer, shading and clipping are raycast.cpp's (volren/raycast_impl.h);
// Caster::trace repeats render()'s per-pixel set-up with the same floating-point operations, so
// a traced pixel is bit-identical to render()'s (VolRenAdaptive.EpsilonZeroEqualsRender checks).
#include "volren/adaptive.h"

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

namespace {

/// A square of the refinement: corners (x0, y0) .. (x1, y1) inclusive pixel coordinates.
struct Square {
  int x0, y0, x1, y1;
};

}  // namespace

Image renderAdaptive(const AnyVolume& vol, const TransferFunction& tf, const Camera& cam, const RenderOptions& opt,
                     const AdaptiveOptions& aopt, AdaptiveStats* stats, std::vector<uint8_t>* traced_mask) {
  const auto t_start = std::chrono::steady_clock::now();
  if (aopt.initial_size < 1) throw InputError("volren: adaptive initial_size must be >= 1");
  if (std::isnan(aopt.epsilon)) throw InputError("volren: adaptive epsilon must not be NaN");
  // X-ray without a fixed xray_scale: trace raw integrals; the tolerance test uses the scale of
  // the initial lattice (1 / its largest integral), the final image the largest traced integral.
  const bool xray_model = opt.model == Model::xray_trapezium || opt.model == Model::xray_simpson;
  const bool xauto = xray_model && !(opt.xray_scale > 0);
  const Caster caster(vol, tf, cam, opt, /*raw_xray=*/xauto);
  const int W = cam.width(), H = cam.height();
  std::vector<double> xraw(xauto ? size_t(W) * size_t(H) : 0, 0.0);
  std::vector<uint8_t> xhit(xauto ? size_t(W) * size_t(H) : 0, 0);
  double xscale0 = 0;
  bool have_xscale = false;
  const bool with_depth = caster.with_depth;
  Image img(W, H, with_depth);
  const size_t npix = size_t(W) * size_t(H);
  std::vector<uint8_t> traced(npix, 0);
  const int S = aopt.initial_size;
  const bool trace_all = !(aopt.epsilon > 0);

  // Lattice of the initial squares: 0, S, 2S, ... and the last pixel.
  auto lattice = [S](int n) {
    std::vector<int> v;
    for (int x = 0; x < n - 1; x += S) v.push_back(x);
    v.push_back(n - 1);
    return v;
  };
  const std::vector<int> xs = lattice(W), ys = lattice(H);
  std::vector<Square> level;
  for (size_t j = 0; j + 1 < std::max<size_t>(ys.size(), 2); ++j)
    for (size_t i = 0; i + 1 < std::max<size_t>(xs.size(), 2); ++i) {
      const int x0 = xs[i], y0 = ys[j];
      const int x1 = i + 1 < xs.size() ? xs[i + 1] : x0, y1 = j + 1 < ys.size() ? ys[j + 1] : y0;
      level.push_back({x0, y0, x1, y1});
    }

  RenderStats total;
  std::vector<Square> leaves;
  AdaptiveStats as;
  std::vector<int> todo;  // pixel indices to cast at this level, in square order
  std::vector<RenderStats> ray_stats;

  auto castPending = [&](const std::vector<Square>& sq) {
    todo.clear();
    auto want = [&](int x, int y) {
      const size_t p = size_t(y) * size_t(W) + size_t(x);
      if (!traced[p]) {
        traced[p] = 1;
        todo.push_back(int(p));
      }
    };
    for (const Square& s : sq) {
      want(s.x0, s.y0);
      want(s.x1, s.y0);
      want(s.x0, s.y1);
      want(s.x1, s.y1);
    }
    ray_stats.assign(todo.size(), RenderStats{});
    tbb::parallel_for(tbb::blocked_range<size_t>(0, todo.size(), 64), [&](const tbb::blocked_range<size_t>& r) {
      for (size_t k = r.begin(); k != r.end(); ++k) {
        const int x = todo[k] % W, y = todo[k] / W;
        if (xauto) {
          const size_t p = size_t(todo[k]);
          xhit[p] = caster.trace(x, y, img.pixel(x, y), ray_stats[k], &xraw[p]) ? 1 : 0;
        } else {
          caster.trace(x, y, img.pixel(x, y), ray_stats[k]);
        }
      }
    });
    for (const RenderStats& st : ray_stats) total += st;
    if (xauto) {
      if (!have_xscale) {  // the initial lattice fixes the scale of the tolerance test
        double mx = 0;
        for (int p : todo)
          if (xhit[size_t(p)]) mx = std::max(mx, xraw[size_t(p)]);
        xscale0 = mx > 0 ? 1.0 / mx : 1.0;
        have_xscale = true;
      }
      for (int p : todo)
        if (xhit[size_t(p)]) {
          float* out = img.pixel(p % W, p / W);
          out[0] = out[1] = out[2] = float(xscale0 * xraw[size_t(p)]);
          out[3] = 1;
        }
    }
  };

  auto cornerDiff = [&](const Square& s) {
    const float* q[4] = {img.pixel(s.x0, s.y0), img.pixel(s.x1, s.y0), img.pixel(s.x0, s.y1), img.pixel(s.x1, s.y1)};
    double d = 0;
    for (int ch = 0; ch < 4; ++ch) {
      float lo = q[0][ch], hi = q[0][ch];
      for (int k = 1; k < 4; ++k) {
        lo = std::min(lo, q[k][ch]);
        hi = std::max(hi, q[k][ch]);
      }
      d = std::max(d, double(hi) - double(lo));
    }
    return d;
  };

  while (!level.empty()) {
    ++as.levels;
    as.squares += level.size();
    castPending(level);
    // Test every square; children in square order (deterministic).
    std::vector<std::array<Square, 4>> kids(level.size());
    std::vector<int> nkids(level.size(), 0);
    tbb::parallel_for(tbb::blocked_range<size_t>(0, level.size(), 16), [&](const tbb::blocked_range<size_t>& r) {
      for (size_t k = r.begin(); k != r.end(); ++k) {
        const Square& s = level[k];
        const int w = s.x1 - s.x0, h = s.y1 - s.y0;
        if (w <= 1 && h <= 1) continue;  // every pixel of the square is a corner
        if (!trace_all && !(cornerDiff(s) > aopt.epsilon)) continue;
        const int xm = w > 1 ? s.x0 + w / 2 : -1, ym = h > 1 ? s.y0 + h / 2 : -1;
        int n = 0;
        if (xm >= 0 && ym >= 0) {
          kids[k][n++] = {s.x0, s.y0, xm, ym};
          kids[k][n++] = {xm, s.y0, s.x1, ym};
          kids[k][n++] = {s.x0, ym, xm, s.y1};
          kids[k][n++] = {xm, ym, s.x1, s.y1};
        } else if (xm >= 0) {
          kids[k][n++] = {s.x0, s.y0, xm, s.y1};
          kids[k][n++] = {xm, s.y0, s.x1, s.y1};
        } else {
          kids[k][n++] = {s.x0, s.y0, s.x1, ym};
          kids[k][n++] = {s.x0, ym, s.x1, s.y1};
        }
        nkids[k] = n;
      }
    });
    std::vector<Square> next;
    for (size_t k = 0; k < level.size(); ++k) {
      if (nkids[k] == 0) {
        leaves.push_back(level[k]);
        continue;
      }
      ++as.squares_subdivided;
      for (int n = 0; n < nkids[k]; ++n) next.push_back(kids[k][size_t(n)]);
    }
    level.swap(next);
  }

  if (xauto) {  // final grey of the traced rays: normalised by the largest traced integral (as render())
    double mx = 0;
    for (size_t p = 0; p < npix; ++p)
      if (traced[p] && xhit[p]) mx = std::max(mx, xraw[p]);
    const double scale = mx > 0 ? 1.0 / mx : 1.0;
    for (size_t p = 0; p < npix; ++p)
      if (traced[p] && xhit[p]) {
        double g = scale * xraw[p];
        if (opt.xray_invert) g = 1.0 - g;
        float* out = img.pixel(int(p % size_t(W)), int(p / size_t(W)));
        out[0] = out[1] = out[2] = float(g);
        out[3] = 1;
      }
  }

  // Interpolate the non-traced pixels each leaf owns: [x0, x1) x [y0, y1), closed on the
  // image's last column/row. Leaves partition the image, so no pixel is written twice.
  const float kInfF = std::numeric_limits<float>::infinity();
  tbb::parallel_for(tbb::blocked_range<size_t>(0, leaves.size(), 16), [&](const tbb::blocked_range<size_t>& r) {
    for (size_t k = r.begin(); k != r.end(); ++k) {
      const Square& s = leaves[k];
      const int xe = (s.x1 == W - 1) ? s.x1 : s.x1 - 1, ye = (s.y1 == H - 1) ? s.y1 : s.y1 - 1;
      const float* c00 = img.pixel(s.x0, s.y0);
      const float* c10 = img.pixel(s.x1, s.y0);
      const float* c01 = img.pixel(s.x0, s.y1);
      const float* c11 = img.pixel(s.x1, s.y1);
      const double iw = s.x1 > s.x0 ? 1.0 / double(s.x1 - s.x0) : 0.0;
      const double ih = s.y1 > s.y0 ? 1.0 / double(s.y1 - s.y0) : 0.0;
      const int nch = with_depth ? 5 : 4;
      const bool depth_ok = with_depth && std::isfinite(c00[4]) && std::isfinite(c10[4]) && std::isfinite(c01[4]) &&
                            std::isfinite(c11[4]);
      for (int y = s.y0; y <= ye; ++y)
        for (int x = s.x0; x <= xe; ++x) {
          if (traced[size_t(y) * size_t(W) + size_t(x)]) continue;
          const double tx = double(x - s.x0) * iw, ty = double(y - s.y0) * ih;
          float* out = img.pixel(x, y);
          for (int ch = 0; ch < nch; ++ch) {
            if (ch == 4 && !depth_ok) {
              out[4] = kInfF;
              continue;
            }
            // a + (b - a) t: exact when the corners agree.
            const double top = double(c00[ch]) + (double(c10[ch]) - double(c00[ch])) * tx;
            const double bot = double(c01[ch]) + (double(c11[ch]) - double(c01[ch])) * tx;
            out[ch] = float(top + (bot - top) * ty);
          }
        }
    }
  });

  as.squares_interpolated = leaves.size();
  as.pixels = npix;
  as.rays_traced = total.rays;
  as.pixels_interpolated = npix - total.rays;
  total.classified_voxels = caster.classified_n;
  as.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t_start).count();
  total.seconds = as.seconds;
  as.render = total;
  if (stats) *stats = as;
  if (traced_mask) *traced_mask = std::move(traced);
  return img;
}

}  // namespace voxlab::volren
