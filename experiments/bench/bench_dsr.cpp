// Direct surface rendering and real-time cutting benchmark (thesis §4.4-4.5, engine/dsr).
//
// Build and run from the repository root (the default data path ../shared/data must resolve, or
// set VOXLAB_SHARED_DATA):
//
//   ninja -C build bench_dsr
//   build/bin/bench_dsr --benchmark_repetitions=5 --benchmark_report_aggregates_only=true
//
// Scene: CThead (113 big-endian uint16 slices, spacing 1, 1, 2), tau = 400, view -90,0,180 (the
// face), zoom 1.3, 512 x 512 orthographic; the cut is Figure 4.15(a)'s plane set of
// configs/thesis/table_4_1.yaml (0, -1, 0, 0.05: the face side cut away). Without the data the
// benchmarks stop with an error message.
//
//   Extract/{image,intensity}/{cut,nocut}  the image from the intersection buffer by comparisons
//          (one core: extraction is a serial loop): `image` writes the RGBA + Z frame (20 B/px),
//          `intensity` only the stored intensity (4 B/px); both reuse their frame.
//   DepthBuffers        scan-converting the plane set into Dnear / Dfar (eq. 4.15), one thread.
//   CastBuffer/threads:N   every ray to its exit, all intersections stored.
//   Dsr/{linear,exact,blocks}/threads:N  one frame of dsr.render (bit volume prebuilt: it does not
//          depend on the view; blocks = linear rule with the two-level "octree" traversal);
//          DsrBits/threads:N the bit volume alone (both levels).
//   Embree/threads:N    one frame of Embree ray casting of the marching-cubes mesh at the same
//          threshold (BVH prebuilt), Phong headlight; MarchingCubes/threads:N the extraction and
//          EmbreeBuild/threads:N the BVH build: extraction + BVH + one frame is Embree's first frame.
#include <benchmark/benchmark.h>
#include <tbb/global_control.h>

#include <cstdio>
#include <memory>

#include "bench_data.h"
#include "dsr/dsr.h"
#include "isosurface/marching_cubes.h"
#include "metrics/embree_render.h"

using namespace voxlab;

// What this file takes from the metrics (voxlab::metrics).
using voxlab::metrics::EmbreeScene;
using voxlab::metrics::renderScene;

namespace {

constexpr int kSize = 512;
constexpr double kTau = 400;

struct Scene {
  Volume<float> vol;
  Camera cam;
  std::vector<dsr::Plane> planes;
  double maxd = 0;
  std::unique_ptr<dsr::TransverseBits> bits, block_bits;  ///< the layouts plain and blocks traversal read
  dsr::IntersectionBuffer buf;
  std::vector<dsr::DepthRange> nf;
  Mesh mesh;
  std::unique_ptr<EmbreeScene> embree;
  std::string error;
};

Scene& scene() {
  static Scene s = [] {
    Scene s;
    try {
      s.vol = toFloat(bench::readCthead());
    } catch (const std::exception& e) {
      s.error = std::string("CThead not found (") + e.what() + "): set VOXLAB_SHARED_DATA";
      return s;
    }
    s.cam = Camera::fromAngles({-90, 0, 180}, s.vol.worldMin(), s.vol.worldMax(), kSize, kSize,
                               Projection::Orthographic, 30, 1.3);
    const Vec3 lo = s.vol.worldMin(), hi = s.vol.worldMax(), c = (lo + hi) * 0.5;
    const double r = 0.5 * length(hi - lo);
    const Vec3 n{0, -1, 0};  // as planesOf in dsr_stages_internal.h: (0, -1, 0, 0.05)
    s.planes = {{-n, 0.05 * r + dot(n, c)}};
    s.maxd = dsr::maxDepth(s.cam, lo, hi);
    s.bits = std::make_unique<dsr::TransverseBits>(s.vol, std::vector<double>{kTau});
    s.block_bits = std::make_unique<dsr::TransverseBits>(s.vol, std::vector<double>{kTau}, dsr::Traversal::blocks);
    dsr::BufferOptions bo;
    bo.thresholds = {kTau};
    s.buf = dsr::castBuffer(s.vol, s.cam, bo);
    s.nf = dsr::depthBuffers(s.cam, s.planes, s.maxd);
    s.mesh = isosurface::marchingCubes(s.vol, kTau);
    s.embree = std::make_unique<EmbreeScene>(s.mesh);
    return s;
  }();
  return s;
}

bool ready(benchmark::State& st) {
  if (!scene().error.empty()) {
    st.SkipWithError(scene().error.c_str());
    return false;
  }
  return true;
}

void BM_Extract(benchmark::State& st, bool image, bool cut) {
  if (!ready(st)) return;
  Scene& s = scene();
  tbb::global_control gc(tbb::global_control::max_allowed_parallelism, 1);
  Image frame(kSize, kSize, true);
  std::vector<float> grey(size_t(kSize) * kSize);
  const std::vector<Vec3> colours{{1, 1, 1}};
  dsr::ExtractStats es;
  for (auto _ : st) {
    if (image) dsr::extractInto(s.buf, cut ? &s.nf : nullptr, colours, frame, &es);
    else dsr::extractIntensity(s.buf, cut ? &s.nf : nullptr, grey.data(), &es);
    benchmark::ClobberMemory();
  }
  st.counters["comparisons"] = double(es.comparisons);
  st.counters["drawn"] = double(es.drawn_pixels);
  st.counters["entries"] = double(s.buf.entries.size());
  st.counters["buffer_MB"] = double(s.buf.bytes()) * 1e-6;
}
BENCHMARK_CAPTURE(BM_Extract, image / cut, true, true)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK_CAPTURE(BM_Extract, image / nocut, true, false)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK_CAPTURE(BM_Extract, intensity / cut, false, true)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK_CAPTURE(BM_Extract, intensity / nocut, false, false)->Unit(benchmark::kMillisecond)->UseRealTime();

void BM_DepthBuffers(benchmark::State& st) {
  if (!ready(st)) return;
  Scene& s = scene();
  tbb::global_control gc(tbb::global_control::max_allowed_parallelism, 1);
  for (auto _ : st) benchmark::DoNotOptimize(dsr::depthBuffers(s.cam, s.planes, s.maxd));
}
BENCHMARK(BM_DepthBuffers)->Unit(benchmark::kMillisecond)->UseRealTime();

void BM_CastBuffer(benchmark::State& st) {
  if (!ready(st)) return;
  Scene& s = scene();
  tbb::global_control gc(tbb::global_control::max_allowed_parallelism, size_t(st.range(0)));
  dsr::BufferOptions bo;
  bo.thresholds = {kTau};
  for (auto _ : st) benchmark::DoNotOptimize(dsr::castBuffer(s.vol, s.cam, bo));
}
BENCHMARK(BM_CastBuffer)->ArgName("threads")->Arg(1)->Arg(2)->Unit(benchmark::kMillisecond)->UseRealTime();

void BM_Dsr(benchmark::State& st, dsr::Intersection mode, dsr::Traversal trav = dsr::Traversal::plain) {
  if (!ready(st)) return;
  Scene& s = scene();
  tbb::global_control gc(tbb::global_control::max_allowed_parallelism, size_t(st.range(0)));
  dsr::DsrOptions o;
  o.threshold = kTau;
  o.intersection = mode;
  o.traversal = trav;
  dsr::DsrStats ds;
  for (auto _ : st)
    benchmark::DoNotOptimize(
        dsr::render(s.vol, trav == dsr::Traversal::blocks ? *s.block_bits : *s.bits, s.cam, o, &ds));
  st.counters["cells"] = double(ds.cells_visited);
  st.counters["hits"] = double(ds.hit_pixels);
  st.counters["blocks"] = double(ds.blocks_visited);
}
BENCHMARK_CAPTURE(BM_Dsr, linear, dsr::Intersection::linear)
    ->ArgName("threads")
    ->Arg(1)
    ->Arg(2)
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();
BENCHMARK_CAPTURE(BM_Dsr, blocks, dsr::Intersection::linear, dsr::Traversal::blocks)
    ->ArgName("threads")
    ->Arg(1)
    ->Arg(2)
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();
BENCHMARK_CAPTURE(BM_Dsr, exact, dsr::Intersection::exact)
    ->ArgName("threads")
    ->Arg(1)
    ->Arg(2)
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();

void BM_DsrBits(benchmark::State& st) {
  if (!ready(st)) return;
  Scene& s = scene();
  tbb::global_control gc(tbb::global_control::max_allowed_parallelism, size_t(st.range(0)));
  for (auto _ : st) benchmark::DoNotOptimize(dsr::TransverseBits(s.vol, {kTau}));
}
BENCHMARK(BM_DsrBits)->ArgName("threads")->Arg(1)->Arg(2)->Unit(benchmark::kMillisecond)->UseRealTime();

void BM_Embree(benchmark::State& st) {
  if (!ready(st)) return;
  Scene& s = scene();
  tbb::global_control gc(tbb::global_control::max_allowed_parallelism, size_t(st.range(0)));
  for (auto _ : st) benchmark::DoNotOptimize(renderScene(*s.embree, s.cam));
  st.counters["triangles"] = double(s.mesh.numTriangles());
}
BENCHMARK(BM_Embree)->ArgName("threads")->Arg(1)->Arg(2)->Unit(benchmark::kMillisecond)->UseRealTime();

void BM_MarchingCubes(benchmark::State& st) {
  if (!ready(st)) return;
  Scene& s = scene();
  tbb::global_control gc(tbb::global_control::max_allowed_parallelism, size_t(st.range(0)));
  for (auto _ : st) benchmark::DoNotOptimize(isosurface::marchingCubes(s.vol, kTau));
}
BENCHMARK(BM_MarchingCubes)->ArgName("threads")->Arg(1)->Arg(2)->Unit(benchmark::kMillisecond)->UseRealTime();

void BM_EmbreeBuild(benchmark::State& st) {
  if (!ready(st)) return;
  Scene& s = scene();
  tbb::global_control gc(tbb::global_control::max_allowed_parallelism, size_t(st.range(0)));
  for (auto _ : st) {
    EmbreeScene e(s.mesh);
    benchmark::DoNotOptimize(&e);
  }
}
BENCHMARK(BM_EmbreeBuild)->ArgName("threads")->Arg(1)->Arg(2)->Unit(benchmark::kMillisecond)->UseRealTime();

}  // namespace

BENCHMARK_MAIN();
