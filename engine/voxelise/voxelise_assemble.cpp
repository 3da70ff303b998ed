// Phases 4 and 5 of voxeliseMesh: the signed volume with its band and state outputs, and in
// dense mode the exact distance of every voxel outside the band.
#include <tbb/blocked_range.h>
#include <tbb/combinable.h>
#include <tbb/parallel_for.h>
#include <tbb/parallel_invoke.h>

#include <algorithm>

#include "core/cancel.h"
#include "core/progress.h"
#include "voxelise/closest_packet.h"
#include "voxelise/voxelise_internal.h"

namespace voxlab::voxelise::voxelise_internal {

void assembleVolumes(const int8_t* S, const std::vector<uint32_t>& band, const std::vector<float>& dist,
                     const VoxeliseOptions& o, const Grid& g, VoxeliseResult& res) {
  // The three outputs are allocated (and zero-filled by std::vector) concurrently.
  tbb::parallel_invoke([&] { res.sdf = Volume<float>(g.nx, g.ny, g.nz, o.spacing, o.origin); },
                       [&] { res.band = Volume<uint8_t>(g.nx, g.ny, g.nz, o.spacing, o.origin); },
                       [&] { res.state = Volume<uint8_t>(g.nx, g.ny, g.nz, o.spacing, o.origin); });
  const double hmin = std::min({o.spacing.x, o.spacing.y, o.spacing.z});
  const float far = float(o.far_voxels * hmin);
  const float sgn_in = o.inside_positive ? 1.f : -1.f;
  float* out = res.sdf.data();
  uint8_t* bandv = res.band.data();
  uint8_t* statev = res.state.data();
  tbb::combinable<uint64_t> c_in, c_on;
  tbb::parallel_for(tbb::blocked_range<size_t>(0, g.nvox, 1 << 14), [&](const tbb::blocked_range<size_t>& r) {
    uint64_t n_in = 0, n_on = 0;
    const float vin = sgn_in * far, vout = -sgn_in * far;
    // Local restrict pointers: byte stores may otherwise alias the captured pointers.
    const int8_t* __restrict sv = S;
    uint8_t* __restrict stv = statev;
    uint8_t* __restrict bv = bandv;
    float* __restrict ov = out;
    const size_t e = r.end();
    for (size_t v = r.begin(); v != e; ++v) {
      const int s = sv[v];
      stv[v] = uint8_t(s + 1);
      bv[v] = uint8_t(s == 0);
      ov[v] = s > 0 ? vin : (s < 0 ? vout : 0.f);
      n_in += s > 0;
      n_on += s == 0;
    }
    c_in.local() += n_in;
    c_on.local() += n_on;
  });
  res.stats.inside_voxels = c_in.combine(std::plus<uint64_t>());
  res.stats.on_voxels = c_on.combine(std::plus<uint64_t>());
  tbb::parallel_for(size_t(0), band.size(), [&](size_t q) {
    const size_t v = band[q];
    const int s = S[v];
    bandv[v] = 1;
    out[v] = s == 0 ? 0.f : (s > 0 ? sgn_in : -sgn_in) * dist[q];
  });
}

namespace {

constexpr int64_t kFB = 4;  // far-field bricks: 4^3 = 64 voxels, the packet width

struct FarCounts {
  uint64_t voxels = 0, nodes = 0, tests = 0, exact = 0;
};

/// The far voxels of one row of bricks (jb, kb), brick by brick along x, each brick seeded with
/// the previous brick's nearest triangles.
void farBrickRow(const ClosestPacketBVH& bvh, const int8_t* S, const Grid& g, float sgn_in, int64_t jb, int64_t kb,
                 VoxeliseResult& res, FarCounts& fc, ClosestPacketBVH::Counters& pc) {
  alignas(64) double X[64], Y[64], Z[64], D[64];
  uint32_t T[64], seeds[8];
  size_t V[64];
  const uint8_t* bandv = res.band.data();
  float* out = res.sdf.data();
  const int64_t fbx = (g.nx + kFB - 1) / kFB;
  int ns = 0;
  for (int64_t ib = 0; ib < fbx; ++ib) {
    int n = 0;
    for (int64_t k = kb * kFB; k < std::min(g.nz, (kb + 1) * kFB); ++k)
      for (int64_t j = jb * kFB; j < std::min(g.ny, (jb + 1) * kFB); ++j)
        for (int64_t i = ib * kFB; i < std::min(g.nx, (ib + 1) * kFB); ++i) {
          const size_t v = g.lin(i, j, k);
          if (bandv[v]) continue;
          const Vec3 p = g.pos(i, j, k);
          X[n] = p.x;
          Y[n] = p.y;
          Z[n] = p.z;
          V[n] = v;
          ++n;
        }
    if (n == 0) continue;
    bvh.query(n, X, Y, Z, nullptr, seeds, ns, D, T, pc);
    ns = 0;
    for (int l = 0; l < n; ++l) {
      out[V[l]] = (S[V[l]] > 0 ? sgn_in : -sgn_in) * float(D[l]);
      if (ns < 8 && std::find(seeds, seeds + ns, T[l]) == seeds + ns) seeds[ns++] = T[l];
    }
    fc.voxels += uint64_t(n);
  }
}

}  // namespace

// Bricks of 4^3 voxels: the far voxels of a brick traverse our own BVH together
// (closest_packet.h), seeded with the previous brick's nearest triangles. Each voxel gets the
// exact minimum of one point–triangle function over all triangles, whatever the seeds or the
// brick's other voxels, so the result does not depend on the thread count. Bricks of one brick
// row are visited in order by one task: the counters do not depend on it either.
void denseFarField(const Mesh& mesh, const int8_t* S, const VoxeliseOptions& o, const Grid& g, VoxeliseResult& res) {
  const ClosestPacketBVH bvh(mesh, 8);
  const int64_t fby = (g.ny + kFB - 1) / kFB, fbz = (g.nz + kFB - 1) / kFB;
  const float sgn_in = o.inside_positive ? 1.f : -1.f;
  tbb::combinable<FarCounts> c_far;
  ProgressTask far_progress("far field", uint64_t(fby * fbz));
  tbb::parallel_for(tbb::blocked_range<int64_t>(0, fby * fbz), [&](const tbb::blocked_range<int64_t>& r) {
    checkCancelled();
    far_progress.tick(uint64_t(r.size()));
    FarCounts fc;
    ClosestPacketBVH::Counters pc;
    for (int64_t row = r.begin(); row != r.end(); ++row)
      farBrickRow(bvh, S, g, sgn_in, row % fby, row / fby, res, fc, pc);
    FarCounts& all = c_far.local();
    all.voxels += fc.voxels;
    all.nodes += pc.nodes;
    all.tests += pc.tests;
    all.exact += pc.exact;
  });
  VoxeliseStats& st = res.stats;
  c_far.combine_each([&](const FarCounts& fc) {
    st.far_queries += fc.voxels;
    st.far_nodes += fc.nodes;
    st.far_pair_tests += fc.tests;
    st.far_distances += fc.exact;
  });
}

}  // namespace voxlab::voxelise::voxelise_internal
