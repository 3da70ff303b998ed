// The voxel shading methods (§4.2–4.3). See voxel_shading.h.
#include "dsr/voxel_shading.h"

#include "dsr/dsr_internal.h"

namespace voxlab::dsr {
using namespace dsr_internal;

VoxelStats& VoxelStats::operator+=(const VoxelStats& o) {
  rays += o.rays;
  voxels_visited += o.voxels_visited;
  hit_pixels += o.hit_pixels;
  normals += o.normals;
  return *this;
}

namespace {

struct VoxelHit {
  bool hit = false;
  double t = 0;
  int64_t v[3] = {0, 0, 0};
  int face = -1;     // axis of the face the ray entered through
  int face_dir = 0;  // sign of the ray direction along that axis
};

/// Höhne: every voxel the ray passes (cuberille voxels [i − ½, i + ½]), Amanatides–Woo.
VoxelHit firstVoxel(const Volume<float>& vol, const IRay& r, double tau, uint64_t& visited) {
  VoxelHit hit;
  if (!(r.t0 <= r.t1)) return hit;
  const int64_t n[3] = {vol.nx(), vol.ny(), vol.nz()};
  const float* d = vol.data();
  const size_t sy = size_t(n[0]), sz = size_t(n[0] * n[1]);
  int64_t c[3];
  int step[3];
  double tmax[3], tdelta[3];
  for (int a = 0; a < 3; ++a) {
    const double p = r.o[a] + r.d[a] * r.t0;
    c[a] = std::clamp<int64_t>(int64_t(std::floor(p + 0.5)), 0, n[a] - 1);
    if (r.d[a] > 0) {
      step[a] = 1;
      tmax[a] = (double(c[a]) + 0.5 - r.o[a]) / r.d[a];
      tdelta[a] = 1 / r.d[a];
    } else if (r.d[a] < 0) {
      step[a] = -1;
      tmax[a] = (double(c[a]) - 0.5 - r.o[a]) / r.d[a];
      tdelta[a] = -1 / r.d[a];
    } else {
      step[a] = 0;
      tmax[a] = kInf;
      tdelta[a] = kInf;
    }
  }
  // register-resident stepping, as traverseCells
  int64_t i = c[0], j = c[1], k = c[2];
  const int64_t si = step[0], sj = step[1], sk = step[2];
  double tx = tmax[0], ty = tmax[1], tz = tmax[2];
  const double dx = tdelta[0], dy = tdelta[1], dz = tdelta[2];
  const int64_t djs = int64_t(sy) * sj, dks = int64_t(sz) * sk;
  int64_t q = i + j * int64_t(sy) + k * int64_t(sz);
  const float ftau = float(tau);
  const bool exact_tau = double(ftau) == tau;
  double t_in = r.t0;
  int entry = r.entry_axis;
  uint64_t count = 0;
  for (;;) {
    ++count;
    const float v = d[size_t(q)];
    if (exact_tau ? v >= ftau : double(v) >= tau) {
      hit.hit = true;
      hit.t = t_in;
      hit.v[0] = i;
      hit.v[1] = j;
      hit.v[2] = k;
      hit.face = entry;
      hit.face_dir = entry >= 0 ? step[entry] : 0;
      break;
    }
    const int ax = tx < ty ? (tx < tz ? 0 : 2) : (ty < tz ? 1 : 2);
    const double tnext = ax == 0 ? tx : (ax == 1 ? ty : tz);
    if (tnext >= r.t1) break;
    t_in = tnext;
    entry = ax;
    if (ax == 0) {
      i += si;
      if (i < 0 || i >= n[0]) break;
      q += si;
      tx += dx;
    } else if (ax == 1) {
      j += sj;
      if (j < 0 || j >= n[1]) break;
      q += djs;
      ty += dy;
    } else {
      k += sk;
      if (k < 0 || k >= n[2]) break;
      q += dks;
      tz += dz;
    }
  }
  visited += count;
  return hit;
}

/// Tuy & Tuy: samples every `step` voxels (index-space length), nearest voxel.
VoxelHit firstSample(const Volume<float>& vol, const IRay& r, double tau, double step, uint64_t& visited) {
  VoxelHit hit;
  if (!(r.t0 <= r.t1)) return hit;
  const double dl = std::sqrt(r.d[0] * r.d[0] + r.d[1] * r.d[1] + r.d[2] * r.d[2]);
  const double dt = step / dl;
  const int64_t n[3] = {vol.nx(), vol.ny(), vol.nz()};
  int64_t prev[3] = {-1, -1, -1};
  for (int64_t m = 0;; ++m) {
    const double t = r.t0 + double(m) * dt;
    if (t > r.t1) return hit;
    int64_t c[3];
    for (int a = 0; a < 3; ++a) c[a] = std::clamp<int64_t>(int64_t(std::floor(r.o[a] + r.d[a] * t + 0.5)), 0, n[a] - 1);
    ++visited;
    if (double(vol.at(c[0], c[1], c[2])) >= tau) {
      hit.hit = true;
      hit.t = t;
      for (int a = 0; a < 3; ++a) hit.v[a] = c[a];
      if (m == 0) {
        hit.face = r.entry_axis;
      } else {
        int best = -1;
        int64_t bd = 0;
        for (int a = 0; a < 3; ++a)
          if (std::llabs(c[a] - prev[a]) > bd) {
            bd = std::llabs(c[a] - prev[a]);
            best = a;
          }
        hit.face = best;
      }
      hit.face_dir = hit.face >= 0 ? (r.d[hit.face] > 0 ? 1 : -1) : 0;
      return hit;
    }
    for (int a = 0; a < 3; ++a) prev[a] = c[a];
  }
}

/// Grey-level gradient at a voxel (eqs. 4.11, 4.12, §4.3.6 adaptive), per world unit.
Vec3 greyGradient(const Volume<float>& v, const int64_t c[3], VoxelNormal m) {
  const Vec3 s = v.spacing();
  auto at = [&](int64_t i, int64_t j, int64_t k) { return double(v.clampedAt(i, j, k)); };
  const int64_t i = c[0], j = c[1], k = c[2];
  if (m == VoxelNormal::grey6) return v.gradient(i, j, k);
  if (m == VoxelNormal::grey26) {
    double g[3] = {0, 0, 0};
    for (int b = -1; b <= 1; ++b)
      for (int a = -1; a <= 1; ++a) {
        g[0] += at(i + 1, j + a, k + b) - at(i - 1, j + a, k + b);
        g[1] += at(i + a, j + 1, k + b) - at(i + a, j - 1, k + b);
        g[2] += at(i + a, j + b, k + 1) - at(i + a, j + b, k - 1);
      }
    return {g[0] / (18 * s.x), g[1] / (18 * s.y), g[2] / (18 * s.z)};
  }
  // adaptive: per axis central, or the forward/backward difference towards the lower (both
  // neighbours smaller) or higher (both larger) neighbour.
  Vec3 g;
  const double cv = at(i, j, k);
  for (int a = 0; a < 3; ++a) {
    int64_t lo[3] = {i, j, k}, hi[3] = {i, j, k};
    lo[a] -= 1;
    hi[a] += 1;
    const double vb = at(lo[0], lo[1], lo[2]), vf = at(hi[0], hi[1], hi[2]);
    double d;
    if (vb < cv && vf < cv) d = vf < vb ? vf - cv : cv - vb;
    else if (vb > cv && vf > cv) d = vf > vb ? vf - cv : cv - vb;
    else d = (vf - vb) / 2;
    g[a] = d / s[a];
  }
  return g;
}

}  // namespace

RenderResult renderVoxels(const Volume<float>& vol, const Camera& cam, const VoxelOptions& opt, VoxelStats* stats) {
  if (opt.cast == VoxelCast::sample && !(opt.step > 0)) throw InputError("voxel ray casting: step must be > 0");
  const int w = cam.width(), h = cam.height();
  RenderResult res{Image(w, h, true), Image(w, h, true)};
  const DepthCue cue = depthCue(cam, vol.worldMin(), vol.worldMax());
  std::vector<VoxelHit> hits(size_t(w) * size_t(h));
  std::vector<Ray> rays(size_t(w) * size_t(h));
  VoxelStats st = forTiles<VoxelStats>(w, h, opt.tile, [&](int x0, int y0, int x1, int y1, VoxelStats& ts) {
    for (int y = y0; y < y1; ++y)
      for (int x = x0; x < x1; ++x) {
        const size_t pix = size_t(y) * size_t(w) + size_t(x);
        ++ts.rays;
        rays[pix] = cam.ray(x, y);
        const IRay ir = toIndex(vol, rays[pix], -0.5, 0.5);
        hits[pix] = opt.cast == VoxelCast::voxel ? firstVoxel(vol, ir, opt.threshold, ts.voxels_visited)
                                                 : firstSample(vol, ir, opt.threshold, opt.step, ts.voxels_visited);
        if (hits[pix].hit) ++ts.hit_pixels;
      }
  });
  auto point = [&](int x, int y, Vec3& p) {
    if (x < 0 || y < 0 || x >= w || y >= h) return false;
    const size_t q = size_t(y) * size_t(w) + size_t(x);
    if (!hits[q].hit) return false;
    p = rays[q].origin + rays[q].dir * hits[q].t;
    return true;
  };
  float* img = res.image.pixel(0, 0);
  float* geo = res.geometry.pixel(0, 0);
  std::vector<uint64_t> row_normals(size_t(h), 0);
  tbb::parallel_for(0, h, [&](int y) {
    for (int x = 0; x < w; ++x) {
      const size_t pix = size_t(y) * size_t(w) + size_t(x);
      float* px = img + 5 * pix;
      float* gx = geo + 5 * pix;
      writeMiss(px);
      writeMiss(gx);
      const VoxelHit& hv = hits[pix];
      if (!hv.hit) continue;
      const Vec3 V = -rays[pix].dir;
      Vec3 N;
      bool none = false;
      switch (opt.normal) {
        case VoxelNormal::depth: none = true; break;
        case VoxelNormal::constant:
          if (hv.face >= 0) N[hv.face] = -double(hv.face_dir);
          else N = V;
          break;
        case VoxelNormal::contextual: {
          if (hv.face < 0) {
            N = V;
            break;
          }
          const int a = hv.face;
          const int64_t nf = -hv.face_dir;  // the face's outward normal along axis a
          auto inside = [&](int64_t i, int64_t j, int64_t k) {
            if (i < 0 || j < 0 || k < 0 || i >= vol.nx() || j >= vol.ny() || k >= vol.nz()) return false;
            return double(vol.at(i, j, k)) >= opt.threshold;
          };
          N[a] = double(nf);
          for (int u = 0; u < 3; ++u) {
            if (u == a) continue;
            int g = 0;
            for (int sgn = -1; sgn <= 1; sgn += 2) {
              int64_t w[3] = {hv.v[0], hv.v[1], hv.v[2]};
              w[u] += sgn;
              int64_t f[3] = {w[0], w[1], w[2]};
              f[a] += nf;
              int state;
              if (!inside(w[0], w[1], w[2])) state = 1;       // falls away across this edge
              else if (inside(f[0], f[1], f[2])) state = -1;  // rises: the neighbour in front is inside
              else state = 0;                                 // coplanar neighbouring face
              g += sgn * state;
            }
            N[u] = 0.5 * double(g);
          }
          N = normalize(N);
          break;
        }
        case VoxelNormal::zgradient: {
          Vec3 p0, pl, pr, pu, pd;
          point(x, y, p0);
          const bool l = point(x - 1, y, pl), r = point(x + 1, y, pr), u = point(x, y - 1, pu),
                     dn = point(x, y + 1, pd);
          auto diff = [&](bool hb, const Vec3& b, bool hf, const Vec3& f, Vec3& out) {
            ZDiff m = opt.zdiff;
            if (m == ZDiff::central && !(hb && hf)) m = hf ? ZDiff::forward : ZDiff::backward;
            if (m == ZDiff::forward && !hf) m = ZDiff::backward;
            if (m == ZDiff::backward && !hb) m = hf ? ZDiff::forward : ZDiff::central;
            if (m == ZDiff::central && !(hb && hf)) return false;
            out = m == ZDiff::central ? (f - b) * 0.5 : (m == ZDiff::forward ? f - p0 : p0 - b);
            return true;
          };
          Vec3 tx, ty;
          if (diff(l, pl, r, pr, tx) && diff(u, pu, dn, pd, ty)) {
            N = normalize(cross(tx, ty));
            if (dot(N, V) < 0) N = -N;
          }
          break;
        }
        default: {
          const Vec3 g = greyGradient(vol, hv.v, opt.normal);
          N = -normalize(cmul(g, Vec3{1, 1, 1}));
          break;
        }
      }
      if (!none) ++row_normals[size_t(y)];
      const float depth = float(hv.t);
      const float I = shadeIntensity(opt.shading, N, V, double(depth) - cue.front, cue.span, none);
      writeHit(px, I, opt.shading.colour, depth);
      writeGeometry(gx, none ? Vec3{} : N, depth);
    }
  });
  for (uint64_t n : row_normals) st.normals += n;
  if (stats) *stats = st;
  return res;
}

}  // namespace voxlab::dsr
