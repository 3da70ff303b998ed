// Mesh to narrow-band level set, sparse: vox.distance's storage: sparse (voxeliseMeshSparse, the
// eq. 5.4 band straight into an OpenVDB tree) against OpenVDB's own tools::meshToLevelSet (half
// width 3) on the same mesh and grid. A plain program, one measurement per run, so that a script
// can alternate methods and rounds and read each run's peak RSS on its own:
//
//   build/bin/bench_sparse_voxelise METHOD N THREADS [SUBDIV]
//     METHOD   voxlab | openvdb
//     N        grid resolution: N^3 voxels, cubicGridForMesh around the mesh with 3 voxels padding
//     THREADS  TBB threads
//     SUBDIV   midpoint subdivisions of bunny.ply (each splits every triangle in four; 1 gives
//              277,804 triangles); default 1
//
// Prints one CSV line: method, n, threads, triangles, ms, active voxels, leaves, tree bytes, peak
// RSS (MB, getrusage of this process) and inside voxels (voxlab) / 0.
// experiments/bench/sparse_voxelise.sh runs the rounds; results/bench/RESULTS_sparse_voxelise.md.
#include <openvdb/tools/MeshToVolume.h>
#include <sys/resource.h>
#include <tbb/global_control.h>

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <map>
#include <string>

#include "bench_data.h"
#include "core/mesh.h"
#include "core/sparse_volume.h"
#include "voxelise/voxelise.h"

using namespace voxlab;

namespace {}  // namespace

int main(int argc, char** argv) {
  if (argc < 4) {
    std::fprintf(stderr, "usage: %s voxlab|openvdb N THREADS [SUBDIV]\n", argv[0]);
    return 2;
  }
  const std::string method = argv[1];
  const int n = std::atoi(argv[2]), threads = std::atoi(argv[3]), subdiv = argc > 4 ? std::atoi(argv[4]) : 1;
  tbb::global_control gc(tbb::global_control::max_allowed_parallelism, size_t(threads));
  openvdb::initialize();
  Mesh m = readMesh(bench::sharedData() + "/meshes/bunny.ply");
  for (int s = 0; s < subdiv; ++s) m = bench::subdivide(m);
  voxelise::VoxeliseOptions o;
  voxelise::cubicGridForMesh(m, n, 3, o);
  const double h = o.spacing.x;
  int64_t active = 0, leaves = 0, bytes = 0;
  uint64_t inside = 0;
  const auto t0 = std::chrono::steady_clock::now();
  if (method == "voxlab") {
    o.band = voxelise::BandMode::Narrow;
    o.candidates = voxelise::Candidates::Binned;
    voxelise::VoxeliseStats st;
    const SparseVolume sv = voxelise::voxeliseMeshSparse(m, o, st);
    active = sv.activeVoxels();
    leaves = sv.leafNodes();
    bytes = sv.bytes();
    inside = st.inside_voxels;
    std::fprintf(stderr,
                 "voxlab phases: choose %.0f ms, blocks %.0f ms, fallback %.0f ms, grid %.0f ms; blocks %llu, leaves "
                 "%llu, band %llu, fallback voxels %llu, exact winding %llu\n",
                 st.state_ms, st.band_ms, st.distance_ms, st.grid_ms, (unsigned long long)st.sparse_blocks,
                 (unsigned long long)st.sparse_leaves, (unsigned long long)st.band_voxels,
                 (unsigned long long)st.fallback_voxels, (unsigned long long)st.exact_winding_voxels);
  } else if (method == "openvdb") {
    // The same grid: index (0, 0, 0) at o.origin, voxel size h; points in world units.
    auto xf = openvdb::math::Transform::createLinearTransform(h);
    xf->postTranslate(openvdb::Vec3d(o.origin.x, o.origin.y, o.origin.z));
    std::vector<openvdb::Vec3s> pts(m.numVertices());
    for (size_t v = 0; v < pts.size(); ++v)
      pts[v] = openvdb::Vec3s(m.positions[3 * v], m.positions[3 * v + 1], m.positions[3 * v + 2]);
    std::vector<openvdb::Vec3I> tris(m.numTriangles());
    for (size_t f = 0; f < tris.size(); ++f)
      tris[f] = openvdb::Vec3I(m.triangles[3 * f], m.triangles[3 * f + 1], m.triangles[3 * f + 2]);
    const auto grid = openvdb::tools::meshToLevelSet<openvdb::FloatGrid>(*xf, pts, tris, 3.0f);
    active = int64_t(grid->activeVoxelCount());
    leaves = int64_t(grid->tree().leafCount());
    bytes = int64_t(grid->memUsage());
  } else {
    std::fprintf(stderr, "unknown method %s\n", method.c_str());
    return 2;
  }
  const double ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
  std::printf("%s,%d,%d,%zu,%.1f,%lld,%lld,%lld,%.0f,%llu\n", method.c_str(), n, threads, m.numTriangles(), ms,
              (long long)active, (long long)leaves, (long long)bytes, bench::peakRssMb(), (unsigned long long)inside);
  return 0;
}
