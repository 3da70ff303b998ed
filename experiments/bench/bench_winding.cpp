// Winding-number signs of open meshes: state time of vox.distance's scan conversion (exact cone
// caps over the holes, with or without the Biot–Savart row walk) on scan-like holed spheres
// (experiments/bench/holed_sphere.h) and bunny.ply. A plain program (one measurement per run, so
// a script can alternate methods and rounds on a shared machine):
//
//   build/bin/bench_winding MESH N METHOD
//     MESH    sphere50k | sphere200k | bunny (../shared/data/meshes/bunny.ply; VOXLAB_SHARED_DATA)
//     N       grid resolution (N^3 voxels, cubicGridForMesh with 3 voxels padding)
//     METHOD  blocks (the default: voxels near a cap decided block by block, decideWindingBlocks) |
//             walk (per row: exact evaluations only where the row walk's bound cannot decide) |
//             every (every voxel near a cap evaluated exactly: the reference)
//
// Prints one line: mesh, triangles, boundary edges, cap triangles, method, n, state_ms, inside
// voxels, exact winding evaluations and an FNV-1a hash of the state field (equal hashes:
// identical signs).
// experiments/bench/winding.sh runs the alternating rounds; results/bench/RESULTS_winding.md.
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>

#include "bench_data.h"
#include "holed_sphere.h"
#include "core/mesh.h"
#include "voxelise/voxelise.h"

using namespace voxlab;

int main(int argc, char** argv) {
  if (argc != 4) {
    std::fprintf(stderr, "usage: %s sphere50k|sphere200k|bunny N blocks|walk|every\n", argv[0]);
    return 2;
  }
  const std::string name = argv[1], method = argv[3];
  const int n = std::atoi(argv[2]);
  Mesh m;
  if (name == "sphere50k" || name == "sphere200k") {
    bench::HoledSphereOptions ho;
    ho.n = name == "sphere50k" ? 54 : 108;
    m = bench::holedSphere(ho);
  } else if (name == "bunny") {
    m = readMesh(bench::sharedData() + "/meshes/bunny.ply");
  } else {
    std::fprintf(stderr, "unknown mesh %s\n", name.c_str());
    return 2;
  }
  voxelise::VoxeliseOptions o;
  voxelise::cubicGridForMesh(m, n, 3, o);
  o.method = voxelise::DistanceMethod::Exact;
  o.candidates = voxelise::Candidates::Binned;
  o.winding_blocks = method == "blocks";
  if (method == "walk" || method == "blocks") o.winding_walk = true;
  else if (method == "every") o.winding_walk = false;
  else {
    std::fprintf(stderr, "unknown method %s\n", method.c_str());
    return 2;
  }
  const voxelise::VoxeliseResult r = voxelise::voxeliseMesh(m, o);
  uint64_t h = 1469598103934665603ull;
  for (size_t v = 0; v < r.state.size(); ++v) h = (h ^ r.state.data()[v]) * 1099511628211ull;
  const auto& s = r.stats;
  std::printf(
      "%s triangles=%llu boundary_edges=%llu cap_triangles=%llu method=%s n=%d state_ms=%.1f inside=%llu "
      "exact_winding_voxels=%llu block_evaluations=%llu block_voxels=%llu accepted=%llu/%llu/%llu state_hash=%016llx\n",
      name.c_str(), (unsigned long long)s.triangles, (unsigned long long)s.boundary_edges,
      (unsigned long long)s.cap_triangles, method.c_str(), n, s.state_ms, (unsigned long long)s.inside_voxels,
      (unsigned long long)s.exact_winding_voxels, (unsigned long long)s.winding_block_evaluations,
      (unsigned long long)s.winding_block_voxels, (unsigned long long)s.winding_blocks_accepted[0],
      (unsigned long long)s.winding_blocks_accepted[1], (unsigned long long)s.winding_blocks_accepted[2],
      (unsigned long long)h);
  return 0;
}
