// Winding-number signs of open meshes: state time of vox.distance's scan conversion with the
// exact cap evaluation against the hierarchical fast winding number, on scan-like holed spheres
// (experiments/bench/holed_sphere.h) and bunny.ply. A plain program (one measurement per run, so
// a script can alternate methods and rounds on a shared machine):
//
//   build/bin/bench_winding MESH N METHOD
//     MESH    sphere50k | sphere200k | bunny (../shared/data/meshes/bunny.ply; VOXLAB_SHARED_DATA)
//     N       grid resolution (N^3 voxels, cubicGridForMesh with 3 voxels padding)
//     METHOD  exact | fast
//
// Prints one line: mesh, triangles, boundary edges, method, n, state_ms, inside voxels, the
// winding counters and an FNV-1a hash of the state field (equal hashes: identical signs).
// experiments/bench/winding.sh runs the alternating rounds; results/bench/RESULTS_winding.md.
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>
#include <random>
#include "core/stage.h"

#include "bench_data.h"
#include "holed_sphere.h"
#include "core/mesh.h"
#include "voxelise/voxelise.h"
#include "voxelise/winding.h"

using namespace voxlab;

int main(int argc, char** argv) {
  if (argc != 4) {
    std::fprintf(stderr, "usage: %s sphere50k|sphere200k|bunny N exact|fast\n", argv[0]);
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
  if (std::getenv("PROBE")) {
    const auto caps = voxelise::makeBoundaryCaps(m);
    const voxelise::FastWinding tree(voxelise::halvingCapTriangles(m));
    for (double z : {-0.9, -0.7, -0.5, -0.3, 0.0, 0.3, 0.6}) {
      const Vec3 p(0.05, 0.03, z);
      double e2, e8;
      const double w2 = tree.evaluate(p, 2, e2), w8 = tree.evaluate(p, 8, e8);
      std::printf("z=%.2f exact=%.6f w2=%.6f err2=%.4f w8=%.6f err8=%.5f bound0=%.4f boundh=%.4f\n", z, caps.winding(p), w2, e2, w8, e8,
                  tree.boundInBall(p, 0, 2, 1e9), tree.boundInBall(p, 0.05, 2, 1e9));
    }
    std::mt19937 g(3); std::uniform_real_distribution<double> u(-1, 1);
    std::vector<Vec3> pts; for (int q = 0; q < 20000; ++q) pts.push_back(Vec3(u(g), u(g), u(g)));
    for (double beta : {2.0, 8.0}) {
      Timer t; double acc = 0, ea = 0; for (auto& p : pts) { double e; acc += tree.evaluate(p, beta, e); ea += e; }
      std::printf("beta %g: %.3f us/eval mean err %.4f (%g)\n", beta, t.ms() * 1000 / pts.size(), ea / pts.size(), acc);
    }
    { Timer t; double acc = 0; for (auto& p : pts) acc += caps.winding(p);
      std::printf("exact: %.3f us/eval (%g)\n", t.ms() * 1000 / pts.size(), acc); }
    return 0;
  }
  voxelise::VoxeliseOptions o;
  voxelise::cubicGridForMesh(m, n, 3, o);
  o.method = voxelise::DistanceMethod::Exact;
  o.candidates = voxelise::Candidates::Binned;
  if (method == "exact") o.winding = voxelise::WindingMethod::Exact;
  else if (method == "fast") o.winding = voxelise::WindingMethod::Fast;
  else {
    std::fprintf(stderr, "unknown method %s\n", method.c_str());
    return 2;
  }
  const voxelise::VoxeliseResult r = voxelise::voxeliseMesh(m, o);
  uint64_t h = 1469598103934665603ull;
  for (size_t v = 0; v < r.state.size(); ++v) h = (h ^ r.state.data()[v]) * 1099511628211ull;
  const auto& s = r.stats;
  std::printf("%s triangles=%llu boundary_edges=%llu method=%s n=%d state_ms=%.1f inside=%llu exact_winding_voxels=%llu "
              "fast_winding_voxels=%llu winding_fallback_voxels=%llu state_hash=%016llx\n",
              name.c_str(), (unsigned long long)s.triangles, (unsigned long long)s.boundary_edges, method.c_str(), n,
              s.state_ms, (unsigned long long)s.inside_voxels, (unsigned long long)s.exact_winding_voxels,
              (unsigned long long)s.fast_winding_voxels, (unsigned long long)s.winding_fallback_voxels,
              (unsigned long long)h);
  return 0;
}
