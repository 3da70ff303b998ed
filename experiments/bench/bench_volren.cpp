// Volume rendering benchmark: the chapter 3 CPU ray caster (engine/volren/raycast.h) at 512×512
// on CThead and on a 256^3 procedural volume, one and two threads, plus the voxlab side of the
// side-by-side comparison with VTK's vtkFixedPointVolumeRayCastMapper
// (experiments/compare/vtk_volume.py runs this binary with --benchmark_filter=Compare).
//
// Build and run (from the repository root, so the default data path ../shared/data resolves; or
// set VOXLAB_SHARED_DATA to the directory holding volumes/cthead/CThead.1 … CThead.113):
//
//   cmake -S . -B build-vrb -G Ninja -DCMAKE_BUILD_TYPE=Release -DVOXLAB_BUILD_TESTS=OFF
//   ninja -C build-vrb bench_volren
//   build-vrb/bin/bench_volren --benchmark_min_time=2 --benchmark_counters_tabular=true
//
// (libbenchmark 1.7.1 takes --benchmark_min_time in plain seconds.) One render of CThead takes
// 0.1–2 s, so min_time 2 gives 1–20 iterations. --benchmark_filter=CThead, =field, =Compare or
// =threads:2 run subsets. The tables in results/bench/RESULTS_volren.md come from
//   --benchmark_filter='^(CThead|field)/' and --benchmark_filter=Compare
//
// Data sets and views (all 512×512, orthographic, black background)
//   CThead/…   the 113 big-endian uint16 slices 256×256 (spacing 1, 1, 2) through ctheadTF()
//              (skin 794.4 ≤ v < 1134.7: (1, .79, .6) alpha .12; bone v ≥ 1377.8: white alpha
//              .8). Oblique view angles 75,25,0, zoom 1.3 (an axis-aligned view would make
//              jumps and bilinear sampling identical to trilinear step 1). Skipped with an
//              error message when the slices are absent.
//   field/…    sources::makeField("hydrogen", 3dz2, default Bohr radius) sampled on 256^3 floats
//              (normalised density in [0, 1]), quantised to 8 bits over [0, 1]
//              (sources::quantise) and classified by hydrogenTF(). View 30,30,0 (oblique), zoom 1.
//
// Renderers (RenderOptions; step 1 voxel, no opacity correction, default Phong headlight
// ka .2 kd .7 ks .3 n 20)
//   f2b/<sampling>/eps:E  levoy_f2b (front-to-back, Phong shaded) with sampling trilinear (step
//                         1), jumps (one cell per step along the fastest axis) or bilinear (cell
//                         faces), adaptive termination epsilon E = 0 (off) or 0.1.
//   mip                   maximum intensity projection, trilinear step 1 (data range window).
//   xray                  xray_trapezium, trilinear step 1, normalised by the largest integral.
//   threads:N             tbb::global_control max_allowed_parallelism = N (images and counters
//                         are identical for any N).
//
// Compare/… (CThead, view 90,0,0 — looking along −y, a principal axis where a 1-voxel step is
// 1 world unit — zoom 1.5, so the 255×224 face fills 465×408 pixels; what vtk_volume.py times
// against VTK)
//   Compare/voxlab/f2b/trilinear/eps:E/threads:N  levoy_f2b trilinear step 1, E = 0, 0.01 (about
//                         VTK's own termination: remaining opacity < 255/32767 = 0.0078) and
//                         0.1. Writes the last image to $VOXLAB_COMPARE_DIR (default
//                         results/compare) as voxlab_f2b_eps<E>.png, and once the reference
//                         (referenceRender: trilinear step 0.1, no termination, opacity
//                         correction) as reference.png.
//   Compare/voxlab/fast/eps:E/threads:N  vr.fast (engine/volren/fast.h), the same image model from
//                         its prepared volume (built once before timing; writes voxlab_fast_eps<E>.png),
//                         E also `vtk`: exactly VTK's 255/32767;
//                         fast_noskip/eps:0.01 without empty-space skipping; fast_build the build alone.
//                         CThead/fast/… and field/fast/… likewise at the oblique views.
//                         Tuning: VOXLAB_FAST_BLOCK (block edge, default 8) and VOXLAB_FAST_MIN_JUMP
//                         (FastOptions::min_jump, default 2), VOXLAB_FAST_LANES (packet_lanes); counters skipped, block_skips, shaded,
//                         levoy_maxdiff (largest channel difference to render() levoy_f2b, untimed).
//   Compare/voxlab/setup/threads:N  the per-render preprocessing inside render() alone
//                         (toFloat + classifyVoxels of all 7.4 M voxels): voxlab re-does it every
//                         frame, VTK caches its tables and gradients after the first render.
//
// Reading the output
//   Time         wall-clock time per render (UseRealTime, milliseconds), including the
//                preprocessing above.
//   rays/s, samples/s  RenderStats rays and samples per second (kIsRate over wall time).
//   samples, terminated, normals  counts of one render (RenderStats samples, terminated_rays,
//                normals_computed).
//   rmse, max_err  metrics::compareImages (RGB, raw floats) of the last image against
//                referenceRender of the same model (ref_step 0.1; computed once per data set
//                and model before timing, not timed — the first benchmark of each model waits
//                for it). Set VOXLAB_BENCH_NO_RMSE=1 to skip.
#include <benchmark/benchmark.h>

#include "bench_data.h"

#include <tbb/global_control.h>

#include <cstdint>
#include <cstdlib>
#include <map>
#include <memory>
#include <stdexcept>
#include <string>
#include <variant>
#include <vector>

#include "core/camera.h"
#include "core/image.h"
#include "core/volume.h"
#include "io/raw_reader.h"
#include "metrics/image_error.h"
#include "sources/procedural.h"
#include "sources/quantise.h"
#include "volren/fast.h"
#include "volren/raycast.h"
#include "volren/transfer.h"

namespace {

using namespace voxlab;

// What this file takes from the metrics (voxlab::metrics).
using volren::Model;
using volren::RenderOptions;
using volren::RenderStats;
using volren::Sampling;
using voxlab::metrics::compareImages;
using voxlab::metrics::ImageError;

constexpr int kSize = 512;

std::string compareDir() {
  const char* env = std::getenv("VOXLAB_COMPARE_DIR");
  return env && *env ? std::string(env) : std::string("results/compare");
}

bool rmseEnabled() {
  const char* env = std::getenv("VOXLAB_BENCH_NO_RMSE");
  return !(env && *env && std::string(env) != "0");
}

/// A view: thesis rotation angles (Camera::fromAngles, orthographic, 512x512) and zoom.
struct View {
  std::string name;
  Vec3 angles;
  double zoom = 1;
};

struct Dataset {
  std::string key;
  std::string error;
  AnyVolume vol;
  volren::TransferFunction tf;
  std::map<std::string, Image> refs;         ///< referenceRender per view and model name
  std::unique_ptr<volren::FastVolume> fast;  ///< vr.fast's prepared volume (built once, untimed)

  Camera camera(const View& v) const {
    return std::visit(
        [&](const auto& vol) {
          return Camera::fromAngles(v.angles, vol.worldMin(), vol.worldMax(), kSize, kSize, Projection::Orthographic,
                                    30, v.zoom);
        },
        vol);
  }
};

/// CThead timings: oblique, so jumps / bilinear differ from trilinear step 1.
const View kCtheadView{"oblique 75,25,0", {75, 25, 0}, 1.3};
/// The comparison with VTK: along -y (a principal axis, 1 voxel = 1 world unit along the ray).
/// Here jumps and bilinear sampling coincide with trilinear step 1 (every sample on a face).
const View kCompareView{"axis 90,0,0", {90, 0, 0}, 1.5};
const View kFieldView{"oblique 30,30,0", {30, 30, 0}, 1.0};

Dataset& current() {
  static Dataset d;
  return d;
}

Dataset& ctheadData() {
  Dataset& d = current();
  if (d.key == "cthead") return d;
  d = Dataset{};
  d.key = "cthead";
  d.tf = volren::ctheadTF();
  try {
    d.vol = bench::readCthead();
  } catch (const std::exception& e) {
    d.error = std::string("CThead not available (set VOXLAB_SHARED_DATA): ") + e.what();
  }
  return d;
}

Dataset& fieldData() {
  Dataset& d = current();
  if (d.key == "hydrogen256") return d;
  d = Dataset{};
  d.key = "hydrogen256";
  d.tf = volren::hydrogenTF();
  sources::ProceduralSpec spec;
  spec.kind = "hydrogen";
  spec.orbital = "3dz2";
  spec.nx = spec.ny = spec.nz = 256;
  const FieldPtr f = sources::makeField(spec);
  d.vol = sources::quantise(AnyVolume(sources::sampleField(*f, spec)), 0.0, 1.0);
  return d;
}

struct Variant {
  std::string name;  ///< benchmark name part, e.g. "f2b/trilinear/eps:0.1"
  RenderOptions opt;
};

RenderOptions f2b(Sampling s, double eps) {
  RenderOptions o;
  o.model = Model::levoy_f2b;
  o.sampling = s;
  o.step = 1.0;
  o.epsilon = eps;
  return o;
}

std::vector<Variant> variants() {
  std::vector<Variant> v;
  for (Sampling s : {Sampling::trilinear, Sampling::jumps, Sampling::bilinear})
    for (double eps : {0.0, 0.1})
      v.push_back({std::string("f2b/") + volren::samplingName(s) + "/eps:" + (eps > 0 ? "0.1" : "0"), f2b(s, eps)});
  RenderOptions mip;
  mip.model = Model::mip;
  v.push_back({"mip", mip});
  RenderOptions xr;
  xr.model = Model::xray_trapezium;
  v.push_back({"xray", xr});
  return v;
}

/// The reference image of opt's model (cached per data set and model name; all cores, untimed).
const Image& referenceOf(Dataset& d, const View& view, const RenderOptions& opt) {
  const std::string key = view.name + " " + volren::modelName(opt.model);
  auto it = d.refs.find(key);
  if (it != d.refs.end()) return it->second;
  RenderOptions base = opt;
  base.epsilon = 0;
  base.sampling = Sampling::trilinear;
  Image ref = volren::referenceRender(d.vol, d.tf, d.camera(view), base);
  return d.refs.emplace(key, std::move(ref)).first->second;
}

bool usable(benchmark::State& state, const Dataset& d) {
  if (d.error.empty()) return true;
  state.SkipWithError(d.error.c_str());
  return false;
}

/// Times render(); returns the last image (empty on error).
Image timeRender(benchmark::State& state, Dataset& d, const View& view, const RenderOptions& opt, int threads) {
  const Camera cam = d.camera(view);
  tbb::global_control limit(tbb::global_control::max_allowed_parallelism, size_t(threads));
  RenderStats st;
  Image img;
  for (auto _ : state) {
    try {
      img = volren::render(d.vol, d.tf, cam, opt, &st);
    } catch (const std::exception& e) {
      state.SkipWithError(e.what());
      return {};
    }
    benchmark::DoNotOptimize(img.pixel(0, 0));
  }
  const double it = double(state.iterations());
  state.counters["rays/s"] = benchmark::Counter(double(st.rays) * it, benchmark::Counter::kIsRate);
  state.counters["samples/s"] = benchmark::Counter(double(st.samples) * it, benchmark::Counter::kIsRate);
  state.counters["samples"] = double(st.samples);
  state.counters["terminated"] = double(st.terminated_rays);
  state.counters["normals"] = double(st.normals_computed);
  state.SetLabel(d.key + " " + view.name);
  return img;
}

void addError(benchmark::State& state, const Image& img, const Image& ref) {
  const ImageError e = compareImages(img, ref);
  state.counters["rmse"] = e.rmse;
  state.counters["max_err"] = e.max_abs;
}

void runVariant(benchmark::State& state, Dataset& d, const View& view, const RenderOptions& opt, int threads) {
  if (!usable(state, d)) return;
  const Image* ref = nullptr;
  if (rmseEnabled()) {
    try {
      ref = &referenceOf(d, view, opt);  // before timing, with all cores
    } catch (const std::exception& e) {
      state.SkipWithError(e.what());
      return;
    }
  }
  Image img = timeRender(state, d, view, opt, threads);
  if (!img.empty() && ref) addError(state, img, *ref);
}

/// Writes an output image of the comparison; a failure marks the benchmark as skipped.
void writeOrSkip(benchmark::State& state, const Image& img, const std::string& path) {
  try {
    img.write(path);
  } catch (const std::exception& e) { state.SkipWithError(e.what()); }
}

// vtkFixedPointVolumeRayCastMapper stops a ray when its remaining transparency, in 15-bit fixed
// point, falls below 255 (of 32767): the epsilon of VTK's own termination.
constexpr double kVtkEpsilon = 255.0 / 32767.0;

std::string epsName(double eps) {
  if (eps == 0) return "0";
  if (eps == 0.01) return "0.01";
  if (eps == 0.1) return "0.1";
  if (eps == kVtkEpsilon) return "vtk";
  return std::to_string(eps);
}

void runCompare(benchmark::State& state, double eps, int threads) {
  Dataset& d = ctheadData();
  if (!usable(state, d)) return;
  const RenderOptions opt = f2b(Sampling::trilinear, eps);
  const Image* ref = nullptr;
  try {
    ref = &referenceOf(d, kCompareView, opt);
    static bool ref_written = false;
    if (!ref_written) {
      ref->write(compareDir() + "/reference.png");
      ref_written = true;
    }
  } catch (const std::exception& e) {
    state.SkipWithError(e.what());
    return;
  }
  Image img = timeRender(state, d, kCompareView, opt, threads);
  if (img.empty()) return;
  addError(state, img, *ref);
  writeOrSkip(state, img, compareDir() + "/voxlab_f2b_eps" + epsName(eps) + ".png");
}

void runSetup(benchmark::State& state, int threads) {
  Dataset& d = ctheadData();
  if (!usable(state, d)) return;
  tbb::global_control limit(tbb::global_control::max_allowed_parallelism, size_t(threads));
  for (auto _ : state) {
    Volume<float> fv = toFloat(d.vol);
    std::vector<volren::RGBA> c = volren::classifyVoxels(d.vol, d.tf);
    benchmark::DoNotOptimize(fv.data());
    benchmark::DoNotOptimize(c.data());
  }
  state.SetItemsProcessed(int64_t(state.iterations()) *
                          int64_t(std::visit([](const auto& v) { return v.size(); }, d.vol)));
  state.SetLabel("toFloat + classifyVoxels");
}

const volren::FastVolume& fastOf(Dataset& d) {
  if (!d.fast) {
    const char* env = std::getenv("VOXLAB_FAST_BLOCK");  // block edge (cells) of the empty-space map
    const int block = env && *env ? std::atoi(env) : 8;
    d.fast = std::make_unique<volren::FastVolume>(volren::FastVolume::build(d.vol, d.tf, block));
  }
  return *d.fast;
}

volren::FastOptions fastOptions(double eps, bool skip = true) {
  volren::FastOptions o;
  o.step = 1.0;
  o.epsilon = eps;
  o.skip_empty = skip;
  const char* env = std::getenv("VOXLAB_FAST_MIN_JUMP");  // tuning: FastOptions::min_jump
  if (env && *env) o.min_jump = std::atoi(env);
  const char* pk = std::getenv("VOXLAB_FAST_PACKETS");  // tuning: FastOptions::packets (0: one ray at a time)
  if (pk && *pk) o.packets = std::atoi(pk) != 0;
  const char* ss = std::getenv("VOXLAB_FAST_SIMD_SHADING");  // tuning: FastOptions::simd_shading
  if (ss && *ss) o.simd_shading = std::atoi(ss) != 0;
  const char* ln = std::getenv("VOXLAB_FAST_LANES");  // tuning: FastOptions::packet_lanes (0, 8 or 16)
  if (ln && *ln) o.packet_lanes = std::atoi(ln);
  return o;
}

/// Times renderFast (the prepared volume is built before timing: it is kept across frames).
void runFast(benchmark::State& state, Dataset& d, const View& view, const volren::FastOptions& fo, int threads,
             const std::string& write_as = "") {
  if (!usable(state, d)) return;
  const Image* ref = nullptr;
  try {
    if (rmseEnabled()) ref = &referenceOf(d, view, volren::fastAsRenderOptions(fo));
    fastOf(d);
  } catch (const std::exception& e) {
    state.SkipWithError(e.what());
    return;
  }
  const volren::FastVolume& fv = fastOf(d);
  const Camera cam = d.camera(view);
  tbb::global_control limit(tbb::global_control::max_allowed_parallelism, size_t(threads));
  volren::FastStats st;
  Image img;
  for (auto _ : state) {
    img = volren::renderFast(fv, cam, fo, &st);
    benchmark::DoNotOptimize(img.pixel(0, 0));
  }
  const double it = double(state.iterations());
  state.counters["rays/s"] = benchmark::Counter(double(st.rays) * it, benchmark::Counter::kIsRate);
  state.counters["samples/s"] = benchmark::Counter(double(st.samples) * it, benchmark::Counter::kIsRate);
  state.counters["samples"] = double(st.samples);
  state.counters["skipped"] = double(st.samples_skipped);
  state.counters["terminated"] = double(st.terminated_rays);
  state.counters["shaded"] = double(st.shaded_samples);
  state.counters["block_skips"] = double(st.block_skips);
  state.SetLabel(d.key + " " + view.name + " vr.fast");
  if (ref) addError(state, img, *ref);
  {  // largest difference to render() levoy_f2b with the same options (untimed, once)
    const Image lv = volren::render(d.vol, d.tf, cam, volren::fastAsRenderOptions(fo));
    state.counters["levoy_maxdiff"] = compareImages(img, lv, true).max_abs;
  }
  if (!write_as.empty()) writeOrSkip(state, img, compareDir() + "/" + write_as);
}

void runFastBuild(benchmark::State& state, int threads) {
  Dataset& d = ctheadData();
  if (!usable(state, d)) return;
  tbb::global_control limit(tbb::global_control::max_allowed_parallelism, size_t(threads));
  uint64_t bytes = 0, empty = 0, blocks = 0;
  for (auto _ : state) {
    volren::FastVolume fv = volren::FastVolume::build(d.vol, d.tf);
    bytes = fv.bytes();
    empty = fv.numEmptyBlocks();
    blocks = fv.numBlocks();
    benchmark::DoNotOptimize(fv.records());
  }
  state.counters["bytes"] = double(bytes);
  state.counters["empty_blocks"] = double(empty);
  state.counters["blocks"] = double(blocks);
  state.SetLabel("FastVolume::build (once per volume and transfer function)");
}

void configure(benchmark::internal::Benchmark* b) {
  b->Unit(benchmark::kMillisecond)->UseRealTime()->ArgNames({"threads"})->Arg(1)->Arg(2);
}

template <class Get>
void registerSet(const std::string& prefix, const View& view, Get get) {
  for (const Variant& v : variants()) {
    const RenderOptions opt = v.opt;
    auto* b = benchmark::RegisterBenchmark((prefix + "/" + v.name).c_str(), [get, opt, view](benchmark::State& s) {
      runVariant(s, get(), view, opt, int(s.range(0)));
    });
    configure(b);
  }
}

}  // namespace

int main(int argc, char** argv) {
  // Grouped by data set (each is loaded once, with its references); Compare reuses CThead.
  registerSet("CThead", kCtheadView, []() -> Dataset& { return ctheadData(); });
  for (double eps : {0.0, 0.01, 0.1}) {
    auto* b = benchmark::RegisterBenchmark(("Compare/voxlab/f2b/trilinear/eps:" + epsName(eps)).c_str(),
                                           [eps](benchmark::State& s) { runCompare(s, eps, int(s.range(0))); });
    configure(b);
  }
  configure(
      benchmark::RegisterBenchmark("Compare/voxlab/setup", [](benchmark::State& s) { runSetup(s, int(s.range(0))); }));
  // vr.fast: the same image model (levoy_f2b trilinear step 1), prepared volume kept across frames
  for (double eps : {0.0, kVtkEpsilon, 0.01, 0.1}) {
    auto* b =
        benchmark::RegisterBenchmark(("Compare/voxlab/fast/eps:" + epsName(eps)).c_str(), [eps](benchmark::State& s) {
          runFast(s, ctheadData(), kCompareView, fastOptions(eps), int(s.range(0)),
                  "voxlab_fast_eps" + epsName(eps) + ".png");
        });
    configure(b);
  }
  configure(benchmark::RegisterBenchmark("Compare/voxlab/fast_noskip/eps:0.01", [](benchmark::State& s) {
    runFast(s, ctheadData(), kCompareView, fastOptions(0.01, false), int(s.range(0)));
  }));
  configure(benchmark::RegisterBenchmark("Compare/voxlab/fast_build",
                                         [](benchmark::State& s) { runFastBuild(s, int(s.range(0))); }));
  for (double eps : {0.0, 0.1}) {
    configure(benchmark::RegisterBenchmark(("CThead/fast/eps:" + epsName(eps)).c_str(), [eps](benchmark::State& s) {
      runFast(s, ctheadData(), kCtheadView, fastOptions(eps), int(s.range(0)));
    }));
  }
  registerSet("field", kFieldView, []() -> Dataset& { return fieldData(); });
  for (double eps : {0.0, 0.1}) {
    configure(benchmark::RegisterBenchmark(("field/fast/eps:" + epsName(eps)).c_str(), [eps](benchmark::State& s) {
      runFast(s, fieldData(), kFieldView, fastOptions(eps), int(s.range(0)));
    }));
  }
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
