#include "metrics/mesh_distance.h"

#include <tbb/parallel_for.h>

#include <algorithm>
#include <cmath>
#include <vector>

#include "core/error.h"
#include "metrics/embree_render.h"

namespace voxlab::metrics {
namespace {

struct Directed {
  double mean = 0, p95 = 0, max = 0;
  uint64_t n = 0;
};

Directed directed(const Mesh& from, const EmbreeScene& to) {
  const size_t nv = from.numVertices(), nt = from.numTriangles();
  // samples: vertices (weight 0: they only enter the maximum), then 4 per triangle
  std::vector<Vec3> pts;
  std::vector<double> w;
  pts.reserve(nv + 4 * nt);
  w.reserve(nv + 4 * nt);
  for (size_t v = 0; v < nv; ++v) pts.push_back(from.vertex(v)), w.push_back(0);
  for (size_t t = 0; t < nt; ++t) {
    Vec3 a = from.vertex(from.triangles[3 * t]), b = from.vertex(from.triangles[3 * t + 1]),
         c = from.vertex(from.triangles[3 * t + 2]);
    double area = 0.5 * length(cross(b - a, c - a)) / 4;
    Vec3 ab = (a + b) * 0.5, bc = (b + c) * 0.5, ca = (c + a) * 0.5;
    for (const Vec3& p : {(a + ab + ca) / 3, (ab + b + bc) / 3, (ca + bc + c) / 3, (ab + bc + ca) / 3})
      pts.push_back(p), w.push_back(area);
  }
  std::vector<double> d(pts.size());
  tbb::parallel_for(size_t(0), pts.size(), [&](size_t i) { d[i] = to.closestDistance(pts[i]); });
  Directed r;
  r.n = pts.size();
  double sw = 0, swd = 0;
  for (size_t i = 0; i < d.size(); ++i) sw += w[i], swd += w[i] * d[i], r.max = std::max(r.max, d[i]);
  r.mean = sw > 0 ? swd / sw : 0;
  std::vector<size_t> order;
  for (size_t i = nv; i < d.size(); ++i) order.push_back(i);
  std::sort(order.begin(), order.end(), [&](size_t p, size_t q) { return d[p] < d[q] || (d[p] == d[q] && p < q); });
  double acc = 0;
  for (size_t i : order) {
    acc += w[i];
    r.p95 = d[i];
    if (acc >= 0.95 * sw) break;
  }
  return r;
}

}  // namespace

SurfaceDistance surfaceDistance(const Mesh& a, const EmbreeScene& sa, const Mesh& b, const EmbreeScene& sb) {
  if (a.empty() || b.empty()) throw InputError("surface distance: a mesh is empty");
  Directed ab = directed(a, sb), ba = directed(b, sa);
  SurfaceDistance r;
  r.mean_ab = ab.mean, r.mean_ba = ba.mean, r.max_ab = ab.max, r.max_ba = ba.max;
  r.mean = 0.5 * (ab.mean + ba.mean);
  r.hd95 = std::max(ab.p95, ba.p95);
  r.max = std::max(ab.max, ba.max);
  r.samples = ab.n + ba.n;
  return r;
}

double meshVolume(const Mesh& m) {
  double v = 0;
  for (size_t t = 0; t < m.numTriangles(); ++t) {
    Vec3 a = m.vertex(m.triangles[3 * t]), b = m.vertex(m.triangles[3 * t + 1]), c = m.vertex(m.triangles[3 * t + 2]);
    v += dot(a, cross(b, c));
  }
  return v / 6;
}

namespace {

/// Inside bits of a closed mesh on the grid: parity of crossings along z at every column centre.
std::vector<char> voxelise(const Mesh& m, Vec3 lo, double h, Index3 n) {
  const double ox = 0.5 * h + 1.2345e-7 * h, oy = 0.5 * h + 2.3456e-7 * h;  // off any vertex or edge
  std::vector<std::vector<float>> cols(size_t(n[0] * n[1]));
  for (size_t t = 0; t < m.numTriangles(); ++t) {
    Vec3 a = m.vertex(m.triangles[3 * t]), b = m.vertex(m.triangles[3 * t + 1]), c = m.vertex(m.triangles[3 * t + 2]);
    double xmin = std::min({a.x, b.x, c.x}), xmax = std::max({a.x, b.x, c.x});
    double ymin = std::min({a.y, b.y, c.y}), ymax = std::max({a.y, b.y, c.y});
    int64_t i0 = std::max<int64_t>(0, int64_t(std::ceil((xmin - lo.x - ox) / h))),
            i1 = std::min<int64_t>(n[0] - 1, int64_t(std::floor((xmax - lo.x - ox) / h)));
    int64_t j0 = std::max<int64_t>(0, int64_t(std::ceil((ymin - lo.y - oy) / h))),
            j1 = std::min<int64_t>(n[1] - 1, int64_t(std::floor((ymax - lo.y - oy) / h)));
    double det = (b.x - a.x) * (c.y - a.y) - (c.x - a.x) * (b.y - a.y);
    if (det == 0) continue;
    for (int64_t j = j0; j <= j1; ++j)
      for (int64_t i = i0; i <= i1; ++i) {
        double px = lo.x + ox + i * h, py = lo.y + oy + j * h;
        double u = ((b.x - px) * (c.y - py) - (c.x - px) * (b.y - py)) / det;
        double v = ((c.x - px) * (a.y - py) - (a.x - px) * (c.y - py)) / det;
        double w = 1 - u - v;
        if (u < 0 || v < 0 || w < 0) continue;
        cols[size_t(j * n[0] + i)].push_back(float(u * a.z + v * b.z + w * c.z));
      }
  }
  std::vector<char> in(size_t(n[0] * n[1] * n[2]), 0);
  tbb::parallel_for(size_t(0), cols.size(), [&](size_t q) {
    auto& c = cols[q];
    std::sort(c.begin(), c.end());
    size_t hit = 0;
    for (int64_t k = 0; k < n[2]; ++k) {
      double z = lo.z + (k + 0.5) * h;
      while (hit < c.size() && c[hit] < z) ++hit;
      if (hit % 2) in[size_t(k) * cols.size() + q] = 1;
    }
  });
  return in;
}

}  // namespace

Overlap solidOverlap(const Mesh& a, const Mesh& b, double voxel) {
  if (a.empty() || b.empty()) throw InputError("solid overlap: a mesh is empty");
  auto [alo, ahi] = a.bounds();
  auto [blo, bhi] = b.bounds();
  Vec3 lo = vmin(alo, blo), hi = vmax(ahi, bhi);
  if (!(voxel > 0)) voxel = std::max({hi.x - lo.x, hi.y - lo.y, hi.z - lo.z}) / 256;
  lo = lo - Vec3{voxel, voxel, voxel};
  Index3 n;
  for (int k = 0; k < 3; ++k) n[k] = int64_t(std::ceil((hi[k] - lo[k]) / voxel)) + 2;
  if (double(n[0]) * n[1] * n[2] > 2e9) throw InputError("solid overlap: voxel too small for the meshes' extent");
  auto ia = voxelise(a, lo, voxel, n), ib = voxelise(b, lo, voxel, n);
  Overlap o;
  o.voxel = voxel;
  for (size_t i = 0; i < ia.size(); ++i) o.voxels_a += ia[i], o.voxels_b += ib[i], o.voxels_both += ia[i] & ib[i];
  o.dice = (o.voxels_a + o.voxels_b) ? 2.0 * double(o.voxels_both) / double(o.voxels_a + o.voxels_b) : 1.0;
  return o;
}

}  // namespace voxlab::metrics
