// Mesh voxelisation benchmark: voxlab's vox.distance (narrow band and dense) against OpenVDB's
// tools::meshToLevelSet at the same band and Embree point-query brute force, on the same grid.
//
// Build and run (from the repository root, so ../shared/data resolves; or set VOXLAB_SHARED_DATA):
//
//   cmake -S . -B build -G Ninja -DCMAKE_BUILD_TYPE=Release -DVOXLAB_BUILD_BENCH=ON
//   ninja -C build bench_voxelise
//   build/bin/bench_voxelise --benchmark_counters_tabular=true
//
// --benchmark_filter=n:256 or =bunny4 runs a subset. Results and the exact command used for
// them: results/bench/RESULTS_voxelise.md.
//
// Meshes (skipped with an error message when absent)
//   femur     femur.off, 7,798 triangles, closed.
//   bunny     bunny.ply, 69,451 triangles, holes at the base (a real scan).
//   bunny4    bunny.ply with every triangle split 1-to-4 at its edge midpoints: 277,804 triangles
//             (there is no 200k-triangle scan in the data; same surface, 4x the triangles).
// Grid: n^3 voxels around the mesh's bounding box, isotropic, 3 voxels padding on the longest axis
// (voxelise::cubicGridForMesh), n = 128 and 256.
//
// Methods (threads:N sets tbb::global_control)
//   voxNarrow    vox.distance: winding-number sign (caps over the holes), eq. 5.4 band, exact
//                closest point, plane culling at 2.5 voxels, 4^3 brick bins. Output: dense
//                Volume<float> (±3 voxels outside the band) + band mask.
//   voxNarrow2D  the same with the thesis's 2D distance.
//   voxDense     as voxNarrow, then every other voxel's exact distance (packet queries on our own
//                BVH, voxelise/closest_packet.h: 4^3-voxel bricks, seeded with the previous brick's
//                nearest triangles). Counters far_ms, nodes_per_far (BVH node visits per far voxel:
//                one per node and brick, divided by the voxels), tests_per_far (voxel–triangle pairs
//                met in leaves), dists_per_far (exact double distances).
//   packetBrute  the packet query alone for every voxel of every stride-th brick row, leaf size as
//                given (stride 16: a quick 1 M-voxel sample; stride 1: the whole grid); kernel 0 =
//                auto, 1 = generic (SSE2), 2 = AVX2.
//   denseCheck   not a timing: the dense volume against Embree's exact closest point at every voxel
//                (max_err_voxels, voxels_off_1e-5).
//   vdbLevelSet  openvdb::tools::meshToLevelSet<FloatGrid>(transform, points, triangles,
//                halfWidth = 3): the same voxel centres (transform = scale h, translate origin);
//                a sparse narrow band of half width 3 voxels (ours: all voxels within about
//                2.45 voxels, eq. 5.4). Signs by OpenVDB's flood fill (wrong through holes).
//   embreeBrute  EmbreeScene::closestDistance (rtcPointQuery, unbounded) for every voxel:
//                unsigned distances only.
// Counters: voxels (n^3), band (voxels with a computed distance: ours band voxels, VDB active
// voxels), triangles; items_per_second = voxels per second.
#include <benchmark/benchmark.h>

#include <chrono>
#include <openvdb/openvdb.h>
#include <openvdb/tools/MeshToVolume.h>
#include <tbb/blocked_range.h>
#include <tbb/combinable.h>
#include <tbb/global_control.h>
#include <tbb/parallel_for.h>

#include <cmath>
#include <cstdio>
#include <map>
#include <memory>
#include <string>

#include "bench_data.h"
#include "core/error.h"
#include "core/mesh.h"
#include "core/stage.h"  // Timer
#include "metrics/embree_render.h"
#include "voxelise/closest_packet.h"
#include "voxelise/voxelise.h"

namespace {

using namespace voxlab;

// What this file takes from the metrics (voxlab::metrics).
using voxlab::metrics::EmbreeScene;

const Mesh* meshFor(const std::string& key, std::string& error) {
  static std::map<std::string, std::unique_ptr<Mesh>> cache;
  auto it = cache.find(key);
  if (it != cache.end()) return it->second.get();
  try {
    const std::string dir = bench::sharedData() + "/meshes/";
    Mesh m;
    if (key == "femur") m = readMesh(dir + "femur.off");
    else if (key == "bunny") m = readMesh(dir + "bunny.ply");
    else m = bench::subdivide(readMesh(dir + "bunny.ply"));
    m.normals.clear();
    return cache.emplace(key, std::make_unique<Mesh>(std::move(m))).first->second.get();
  } catch (const std::exception& e) {
    error = e.what();
    return nullptr;
  }
}

voxelise::VoxeliseOptions options(const Mesh& m, int64_t n) {
  voxelise::VoxeliseOptions o;
  voxelise::cubicGridForMesh(m, n, 3, o);
  o.sign = voxelise::SignRule::Winding;
  o.method = voxelise::DistanceMethod::Exact;
  o.cull = true;
  o.cull_voxels = 2.5;
  o.candidates = voxelise::Candidates::Binned;
  return o;
}

void setCounters(benchmark::State& state, const Mesh& m, int64_t n, double band) {
  state.counters["voxels"] = double(n * n * n);
  state.counters["band"] = band;
  state.counters["triangles"] = double(m.numTriangles());
  state.SetItemsProcessed(int64_t(state.iterations()) * n * n * n);
}

void BM_vox(benchmark::State& state, std::string key, voxelise::BandMode band, voxelise::DistanceMethod method) {
  std::string err;
  const Mesh* m = meshFor(key, err);
  if (!m) return state.SkipWithError(err.c_str());
  const int64_t n = state.range(0);
  tbb::global_control limit(tbb::global_control::max_allowed_parallelism, size_t(state.range(1)));
  voxelise::VoxeliseOptions o = options(*m, n);
  o.band = band;
  o.method = method;
  double nb = 0;
  for (auto _ : state) {
    const auto t0 = std::chrono::steady_clock::now();
    voxelise::VoxeliseResult r = voxelise::voxeliseMesh(*m, o);
    const double total = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
    nb = double(r.stats.band_voxels);
    state.counters["state_ms"] = r.stats.state_ms;
    state.counters["band_ms"] = r.stats.band_ms;
    state.counters["dist_per_voxel"] =
        double(r.stats.distance_computations) / double(std::max<uint64_t>(1, r.stats.band_voxels));
    state.counters["closest_per_voxel"] =
        double(r.stats.closest_part_computations) / double(std::max<uint64_t>(1, r.stats.band_voxels));
    state.counters["distance_ms"] = r.stats.distance_ms + r.stats.far_ms;
    // Preparation and output assembly (everything the three phases do not cover).
    state.counters["other_ms"] = total - r.stats.state_ms - r.stats.band_ms - r.stats.distance_ms - r.stats.far_ms;
    if (band == voxelise::BandMode::Dense) {
      const double nf = std::max<double>(1, double(r.stats.far_queries));
      state.counters["far_ms"] = r.stats.far_ms;
      state.counters["nodes_per_far"] = double(r.stats.far_nodes) / nf;
      state.counters["tests_per_far"] = double(r.stats.far_pair_tests) / nf;
      state.counters["dists_per_far"] = double(r.stats.far_distances) / nf;
    }
    benchmark::DoNotOptimize(r.sdf.data());
  }
  setCounters(state, *m, n, nb);
}

void BM_vdbLevelSet(benchmark::State& state, std::string key) {
  std::string err;
  const Mesh* m = meshFor(key, err);
  if (!m) return state.SkipWithError(err.c_str());
  const int64_t n = state.range(0);
  tbb::global_control limit(tbb::global_control::max_allowed_parallelism, size_t(state.range(1)));
  openvdb::initialize();
  const voxelise::VoxeliseOptions o = options(*m, n);
  const double h = o.spacing.x;
  const openvdb::math::Mat4d mat(h, 0.0, 0.0, 0.0, 0.0, h, 0.0, 0.0, 0.0, 0.0, h, 0.0, o.origin.x, o.origin.y,
                                 o.origin.z, 1.0);
  auto xform = openvdb::math::Transform::createLinearTransform(mat);
  std::vector<openvdb::Vec3s> pts(m->numVertices());
  for (size_t v = 0; v < pts.size(); ++v)
    pts[v] = {m->positions[3 * v], m->positions[3 * v + 1], m->positions[3 * v + 2]};
  std::vector<openvdb::Vec3I> tris(m->numTriangles());
  for (size_t t = 0; t < tris.size(); ++t)
    tris[t] = {m->triangles[3 * t], m->triangles[3 * t + 1], m->triangles[3 * t + 2]};
  double active = 0;
  for (auto _ : state) {
    auto grid = openvdb::tools::meshToLevelSet<openvdb::FloatGrid>(*xform, pts, tris, 3.0f);
    active = double(grid->activeVoxelCount());
    benchmark::DoNotOptimize(grid.get());
  }
  setCounters(state, *m, n, active);
}

void BM_embreeBrute(benchmark::State& state, std::string key) {
  std::string err;
  const Mesh* m = meshFor(key, err);
  if (!m) return state.SkipWithError(err.c_str());
  const int64_t n = state.range(0);
  tbb::global_control limit(tbb::global_control::max_allowed_parallelism, size_t(state.range(1)));
  const voxelise::VoxeliseOptions o = options(*m, n);
  std::vector<float> out(size_t(n * n * n));
  for (auto _ : state) {
    EmbreeScene scene(*m);
    tbb::parallel_for(tbb::blocked_range<int64_t>(0, n * n), [&](const tbb::blocked_range<int64_t>& r) {
      for (int64_t row = r.begin(); row != r.end(); ++row)
        for (int64_t i = 0; i < n; ++i) {
          const Vec3 p(o.origin.x + double(i) * o.spacing.x, o.origin.y + double(row % n) * o.spacing.y,
                       o.origin.z + double(row / n) * o.spacing.z);
          out[size_t(row * n + i)] = float(scene.closestDistance(p));
        }
    });
    benchmark::DoNotOptimize(out.data());
  }
  setCounters(state, *m, n, double(n * n * n));
}

/// The dense far field's packet query alone: unsigned distances of the voxels of every
/// `stride`-th 4^3-brick row (all voxels, band included), 4^3 bricks seeded with the previous
/// brick's nearest triangles as in voxeliseMesh; our BVH with `leaf` triangles per leaf.
void BM_packetBrute(benchmark::State& state, std::string key) {
  std::string err;
  const Mesh* m = meshFor(key, err);
  if (!m) return state.SkipWithError(err.c_str());
  const int64_t n = state.range(0), stride = state.range(2), leaf = state.range(3);
  const auto kernel = voxelise::ClosestPacketBVH::Kernel(state.range(4));
  if (!voxelise::ClosestPacketBVH::kernelAvailable(kernel))
    return state.SkipWithError("kernel not available on this CPU");
  tbb::global_control limit(tbb::global_control::max_allowed_parallelism, size_t(state.range(1)));
  const voxelise::VoxeliseOptions o = options(*m, n);
  const int64_t nb = (n + 3) / 4;
  std::vector<float> out(size_t(n * n * n));
  uint64_t nodes = 0, tests = 0, pairs = 0, exact = 0, voxels = 0;
  double build_ms = 0;
  for (auto _ : state) {
    Timer t;
    const voxelise::ClosestPacketBVH bvh(*m, int(leaf));
    build_ms = t.ms();
    tbb::combinable<voxelise::ClosestPacketBVH::Counters> cnt;
    tbb::combinable<uint64_t> nvox;
    tbb::parallel_for(tbb::blocked_range<int64_t>(0, (nb * nb + stride - 1) / stride),
                      [&](const tbb::blocked_range<int64_t>& r) {
                        double X[64], Y[64], Z[64], D[64];
                        uint32_t T[64], seeds[8];
                        size_t V[64];
                        auto& c = cnt.local();
                        for (int64_t q = r.begin(); q != r.end(); ++q) {
                          const int64_t row = q * stride, jb = row % nb, kb = row / nb;
                          int ns = 0;
                          for (int64_t ib = 0; ib < nb; ++ib) {
                            int np = 0;
                            for (int64_t k = kb * 4; k < std::min(n, kb * 4 + 4); ++k)
                              for (int64_t j = jb * 4; j < std::min(n, jb * 4 + 4); ++j)
                                for (int64_t i = ib * 4; i < std::min(n, ib * 4 + 4); ++i) {
                                  X[np] = o.origin.x + double(i) * o.spacing.x;
                                  Y[np] = o.origin.y + double(j) * o.spacing.y;
                                  Z[np] = o.origin.z + double(k) * o.spacing.z;
                                  V[np++] = size_t((k * n + j) * n + i);
                                }
                            bvh.query(np, X, Y, Z, nullptr, seeds, ns, D, T, c, kernel);
                            ns = 0;
                            for (int l = 0; l < np; ++l) {
                              out[V[l]] = float(D[l]);
                              if (ns < 8 && std::find(seeds, seeds + ns, T[l]) == seeds + ns) seeds[ns++] = T[l];
                            }
                            nvox.local() += uint64_t(np);
                          }
                        }
                      });
    voxels = nvox.combine(std::plus<uint64_t>());
    nodes = tests = pairs = exact = 0;
    cnt.combine_each([&](const voxelise::ClosestPacketBVH::Counters& c) {
      nodes += c.nodes;
      tests += c.tests;
      pairs += c.pairs;
      exact += c.exact;
    });
    benchmark::DoNotOptimize(out.data());
  }
  state.counters["voxels"] = double(voxels);
  state.counters["triangles"] = double(m->numTriangles());
  state.counters["build_ms"] = build_ms;
  state.counters["nodes_per_voxel"] = double(nodes) / double(voxels);
  state.counters["tests_per_voxel"] = double(tests) / double(voxels);
  state.counters["estimates_per_voxel"] = double(pairs) / double(voxels);
  state.counters["exact_per_voxel"] = double(exact) / double(voxels);
  state.SetItemsProcessed(int64_t(state.iterations()) * int64_t(voxels));
}

/// Not a timing: the dense volume checked at every voxel against Embree's exact closest point
/// (rtcPointQuery with a double closest-point callback), bounded by our value + 1e-6 voxel so that
/// it is cheap: Embree finds any triangle nearer than ours; nothing found within the bound means
/// ours is below the truth. Counters: max |ours − Embree| (voxels) and voxels off by > 1e-5 voxel.
void BM_denseCheck(benchmark::State& state, std::string key) {
  std::string err;
  const Mesh* m = meshFor(key, err);
  if (!m) return state.SkipWithError(err.c_str());
  const int64_t n = state.range(0);
  voxelise::VoxeliseOptions o = options(*m, n);
  o.band = voxelise::BandMode::Dense;
  double max_err = 0;
  uint64_t bad = 0;
  for (auto _ : state) {
    const voxelise::VoxeliseResult r = voxelise::voxeliseMesh(*m, o);
    const EmbreeScene scene(*m);
    const double h = o.spacing.x;
    tbb::combinable<double> mx;
    tbb::combinable<uint64_t> nb;
    tbb::parallel_for(tbb::blocked_range<int64_t>(0, n * n), [&](const tbb::blocked_range<int64_t>& rr) {
      double& e = mx.local();
      uint64_t& b = nb.local();
      for (int64_t row = rr.begin(); row != rr.end(); ++row)
        for (int64_t i = 0; i < n; ++i) {
          const Vec3 p(o.origin.x + double(i) * o.spacing.x, o.origin.y + double(row % n) * o.spacing.y,
                       o.origin.z + double(row / n) * o.spacing.z);
          const double ours = std::fabs(double(r.sdf.data()[size_t(row * n + i)]));
          uint32_t prim = 0;
          double truth = scene.closestDistance(p, ours + 1e-6 * h, prim);
          if (!std::isfinite(truth)) truth = scene.closestDistance(p);
          const double d = std::fabs(ours - truth) / h;
          e = std::max(e, d);
          b += d > 1e-5;
        }
    });
    max_err = 0;
    mx.combine_each([&](double v) { max_err = std::max(max_err, v); });
    bad = nb.combine(std::plus<uint64_t>());
  }
  state.counters["max_err_voxels"] = max_err;
  state.counters["voxels_off_1e-5"] = double(bad);
  state.counters["voxels"] = double(n * n * n);
}

void registerAll() {
  using voxelise::BandMode;
  using voxelise::DistanceMethod;
  for (const char* key : {"femur", "bunny", "bunny4"}) {
    const std::string k = key;
    auto args = [](benchmark::internal::Benchmark* b) {
      b->ArgNames({"n", "threads"})->Args({128, 1})->Args({128, 2})->Args({256, 1})->Args({256, 2});
      b->Unit(benchmark::kMillisecond)->UseRealTime()->Iterations(1);
    };
    args(benchmark::RegisterBenchmark((k + "/voxNarrow").c_str(), BM_vox, k, BandMode::Narrow, DistanceMethod::Exact));
    args(benchmark::RegisterBenchmark((k + "/voxNarrow2D").c_str(), BM_vox, k, BandMode::Narrow, DistanceMethod::TwoD));
    args(benchmark::RegisterBenchmark((k + "/vdbLevelSet").c_str(), BM_vdbLevelSet, k));
    benchmark::RegisterBenchmark((k + "/voxDense").c_str(), BM_vox, k, BandMode::Dense, DistanceMethod::Exact)
        ->ArgNames({"n", "threads"})
        ->Args({256, 1})
        ->Args({256, 2})
        ->Unit(benchmark::kMillisecond)
        ->UseRealTime()
        ->Iterations(1);
    benchmark::RegisterBenchmark((k + "/embreeBrute").c_str(), BM_embreeBrute, k)
        ->ArgNames({"n", "threads"})
        ->Args({256, 2})
        ->Unit(benchmark::kMillisecond)
        ->UseRealTime()
        ->Iterations(1);
    benchmark::RegisterBenchmark((k + "/denseCheck").c_str(), BM_denseCheck, k)
        ->ArgNames({"n"})
        ->Args({256})
        ->Unit(benchmark::kMillisecond)
        ->UseRealTime()
        ->Iterations(1);
    benchmark::RegisterBenchmark((k + "/packetBrute").c_str(), BM_packetBrute, k)
        ->ArgNames({"n", "threads", "stride", "leaf", "kernel"})
        ->Args({256, 1, 16, 1, 0})
        ->Args({256, 1, 16, 2, 0})
        ->Args({256, 1, 16, 4, 0})
        ->Args({256, 1, 16, 8, 0})
        ->Args({256, 1, 16, 16, 0})
        ->Args({256, 1, 16, 8, 1})
        ->Args({256, 1, 16, 8, 2})
        ->Args({256, 2, 1, 8, 0})
        ->Unit(benchmark::kMillisecond)
        ->UseRealTime()
        ->Iterations(1);
  }
}

}  // namespace

int main(int argc, char** argv) {
  // --write_mesh=KEY:PATH writes a bench mesh (e.g. bunny4, which exists only here) to a file
  // for the voxlab configs (the sign check of RESULTS_voxelise.md) and exits.
  if (argc == 2 && std::string(argv[1]).rfind("--write_mesh=", 0) == 0) {
    const std::string arg = std::string(argv[1]).substr(13);
    const size_t colon = arg.find(':');
    std::string err;
    const Mesh* m = colon == std::string::npos ? nullptr : meshFor(arg.substr(0, colon), err);
    if (!m) {
      std::fprintf(stderr, "--write_mesh=KEY:PATH: %s\n", err.empty() ? "bad argument" : err.c_str());
      return 1;
    }
    writeMesh(*m, arg.substr(colon + 1));
    std::printf("%zu triangles -> %s\n", m->numTriangles(), arg.substr(colon + 1).c_str());
    return 0;
  }
  registerAll();
  benchmark::Initialize(&argc, argv);
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
