// Phase 3 of voxeliseMesh: the distances of the band voxels (§5.5): the 3D or 2D method or an
// exact closest-point routine per (voxel, triangle) pair, plane culling (§5.5.5), every triangle
// per voxel (the thesis) or 4^3-voxel bricks listing the triangles within the cull radius.
#include <tbb/combinable.h>
#include <tbb/parallel_for.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>

#include "core/cancel.h"
#include "core/progress.h"
#include "voxelise/closest_packet.h"
#include "voxelise/voxel_search.h"
#include "voxelise/voxelise_internal.h"

namespace voxlab::voxelise::voxelise_internal {
namespace {

constexpr int64_t kB = 4;       // brick edge of the binned candidate lists
constexpr size_t kBlock = 256;  // band voxels per block of the distance loop

/// Bricks of 4^3 voxels listing the triangles whose box grown by R meets them (CSR), with the
/// triangles' bounding spheres in list order, so the lower-bound test streams through 32 bytes
/// per candidate instead of gathering whole prepared triangles.
struct Bricks {
  int64_t bx = 0, by = 0, bz = 0;
  std::vector<uint32_t> start, list;
  std::vector<CandidateSphere> spheres;
  size_t of(int64_t i, int64_t j, int64_t k) const { return size_t(((k / kB) * by + (j / kB)) * bx + (i / kB)); }
};

Bricks binTriangles(const std::vector<PreparedTriangle>& tris, const Grid& g, double R) {
  Bricks b;
  b.bx = (g.nx + kB - 1) / kB, b.by = (g.ny + kB - 1) / kB, b.bz = (g.nz + kB - 1) / kB;
  std::vector<std::array<int64_t, 6>> rng(tris.size());
  auto brick = [&](double w, double org, double h, int64_t nb) {
    return std::clamp<int64_t>(int64_t(std::floor((w - org) / h)) / kB, 0, nb - 1);
  };
  std::vector<uint8_t> valid(tris.size(), 1);
  const Vec3 gmax = g.pos(g.nx - 1, g.ny - 1, g.nz - 1);
  for (size_t f = 0; f < tris.size(); ++f) {
    const auto& t = tris[f];
    const Vec3 lo = vmin(vmin(t.p1, t.p2), t.p3) - Vec3(R, R, R), hi = vmax(vmax(t.p1, t.p2), t.p3) + Vec3(R, R, R);
    if (hi.x < g.origin.x || hi.y < g.origin.y || hi.z < g.origin.z || lo.x > gmax.x || lo.y > gmax.y ||
        lo.z > gmax.z) {
      valid[f] = 0;
      continue;
    }
    // Voxel i lies in brick i / kB; the box covers voxels ceil((lo-org)/h) .. floor((hi-org)/h).
    rng[f] = {brick(lo.x, g.origin.x, g.spacing.x, b.bx), brick(hi.x, g.origin.x, g.spacing.x, b.bx),
              brick(lo.y, g.origin.y, g.spacing.y, b.by), brick(hi.y, g.origin.y, g.spacing.y, b.by),
              brick(lo.z, g.origin.z, g.spacing.z, b.bz), brick(hi.z, g.origin.z, g.spacing.z, b.bz)};
  }
  auto forBricks = [&](size_t f, auto&& visit) {
    for (int64_t c = rng[f][4]; c <= rng[f][5]; ++c)
      for (int64_t y = rng[f][2]; y <= rng[f][3]; ++y)
        for (int64_t a = rng[f][0]; a <= rng[f][1]; ++a) visit(size_t((c * b.by + y) * b.bx + a));
  };
  b.start.assign(size_t(b.bx * b.by * b.bz) + 1, 0);
  for (size_t f = 0; f < tris.size(); ++f)
    if (valid[f]) forBricks(f, [&](size_t q) { ++b.start[q + 1]; });
  for (size_t q = 1; q < b.start.size(); ++q) b.start[q] += b.start[q - 1];
  b.list.resize(b.start.back());
  std::vector<uint32_t> fill(b.start.begin(), b.start.end() - 1);
  for (size_t f = 0; f < tris.size(); ++f)
    if (valid[f]) forBricks(f, [&](size_t q) { b.list[fill[q]++] = uint32_t(f); });
  b.spheres.resize(b.list.size());
  tbb::parallel_for(size_t(0), b.list.size(), [&](size_t q) {
    const PreparedTriangle& T = tris[b.list[q]];
    b.spheres[q] = {T.centre.x, T.centre.y, T.centre.z, T.radius};
  });
  return b;
}

/// Binned candidates: voxels with nothing within the cull radius get the method's own exact
/// query (the packet BVH of the dense far field), 64 voxels at a time in index order, instead of
/// a scan of every triangle. Not Embree: that is the independent ground truth the metrics
/// measure this voxeliser against.
void fallbackQueries(const Mesh& mesh, const Grid& g, const std::vector<uint32_t>& band, std::vector<uint32_t> fb,
                     std::vector<float>& dist) {
  if (fb.empty()) return;
  std::sort(fb.begin(), fb.end());
  const ClosestPacketBVH bvh(mesh, 8);
  const size_t packets = (fb.size() + 63) / 64;
  tbb::parallel_for(size_t(0), packets, [&](size_t pk) {
    alignas(64) double X[64], Y[64], Z[64], D[64];
    uint32_t T[64];
    const size_t b = pk * 64, n = std::min<size_t>(64, fb.size() - b);
    for (size_t m = 0; m < n; ++m) {
      const Vec3 p = g.posOf(band[fb[b + m]]);
      X[m] = p.x;
      Y[m] = p.y;
      Z[m] = p.z;
    }
    ClosestPacketBVH::Counters pc;  // work of a fallback: not a counter of its own
    bvh.query(int(n), X, Y, Z, nullptr, nullptr, 0, D, T, pc);
    for (size_t m = 0; m < n; ++m) dist[fb[b + m]] = float(D[m]);
  });
}

}  // namespace

std::vector<PreparedTriangle> prepareTriangles(const Mesh& mesh, VoxeliseStats& st) {
  std::vector<PreparedTriangle> tris(mesh.numTriangles());
  tbb::parallel_for(size_t(0), tris.size(), [&](size_t f) {
    tris[f] = PreparedTriangle::make(mesh.vertex(mesh.triangles[3 * f]), mesh.vertex(mesh.triangles[3 * f + 1]),
                                     mesh.vertex(mesh.triangles[3 * f + 2]));
  });
  for (const auto& t : tris) st.degenerate_triangles += t.degenerate;
  return tris;
}

std::vector<float> bandDistances(const Mesh& mesh, const VoxeliseOptions& o, const Grid& g,
                                 const std::vector<uint32_t>& band, VoxeliseStats& st) {
  const std::vector<PreparedTriangle> tris = prepareTriangles(mesh, st);
  const double R = o.cull_voxels * std::max({o.spacing.x, o.spacing.y, o.spacing.z});
  const bool binned = o.candidates == Candidates::Binned;
  const Bricks bricks = binned ? binTriangles(tris, g, R) : Bricks{};
  const VoxelSearch search(tris, o, R);
  std::vector<float> dist(band.size());
  tbb::combinable<DistanceCounts> counts;
  tbb::combinable<std::vector<uint32_t>> deferred;
  // Fixed blocks of band voxels (not the scheduler's chunks): the seed carries from voxel to
  // voxel within a block, so the counters are the same for any thread count.
  const size_t nblocks = (band.size() + kBlock - 1) / kBlock;
  ProgressTask distance_progress("distance", nblocks);
  tbb::parallel_for(size_t(0), nblocks, [&](size_t blk) {
    checkCancelled();
    distance_progress.tick();
    DistanceCounts n;
    uint32_t seed = 0xffffffffu;  // binned: the nearest triangle of the previous voxel, tried first
    for (size_t q = blk * kBlock, qe = std::min(band.size(), q + kBlock); q != qe; ++q) {
      const size_t v = band[q];
      const int64_t i = int64_t(v % size_t(g.nx)), j = int64_t((v / size_t(g.nx)) % size_t(g.ny)),
                    k = int64_t(v / size_t(g.nx * g.ny));
      const Vec3 p = g.pos(i, j, k);
      double best;
      if (binned) {
        const size_t b = bricks.of(i, j, k), s0 = bricks.start[b], s1 = bricks.start[b + 1];
        best = search.listed(p, bricks.list.data() + s0, bricks.spheres.data() + s0, s1 - s0, seed, n);
      } else {
        best = search.all(p, o.cull, n);
      }
      // Nothing within the cull radius (a voxel far from the surface, e.g. where the winding
      // number changes across a hole): search again without culling. Exact either way.
      if (best > R && (o.cull || binned)) {
        ++n.fb;
        if (binned) deferred.local().push_back(uint32_t(q));  // exact BVH query below
        else best = search.all(p, false, n);
      }
      dist[q] = float(best);
    }
    DistanceCounts& all = counts.local();
    all.dc += n.dc;
    all.cp += n.cp;
    all.fb += n.fb;
  });
  counts.combine_each([&](const DistanceCounts& n) {
    st.distance_computations += n.dc;
    st.closest_part_computations += n.cp;
    st.fallback_voxels += n.fb;
  });
  std::vector<uint32_t> fb;
  deferred.combine_each([&](const std::vector<uint32_t>& v) { fb.insert(fb.end(), v.begin(), v.end()); });
  fallbackQueries(mesh, g, band, std::move(fb), dist);
  return dist;
}

}  // namespace voxlab::voxelise::voxelise_internal
