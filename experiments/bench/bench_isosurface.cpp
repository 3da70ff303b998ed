// Isosurface extraction benchmark: voxlab marching cubes and marching tetrahedra against
// OpenVDB's tools::volumeToMesh on the same dense data.
//
// Run (from the repository root, so the default data path ../shared/data resolves; or set
// VOXLAB_SHARED_DATA to the directory holding volumes/cthead/CThead.1 … CThead.113):
//
//   ninja -C build-mt bench_isosurface
//   build-mt/bin/bench_isosurface --benchmark_min_time=0.5 --benchmark_counters_tabular=true
//
// (libbenchmark 1.7.1 takes --benchmark_min_time in plain seconds; newer versions also accept
// "0.5s".) --benchmark_filter=CThead or --benchmark_filter=n:256 runs a subset;
// --benchmark_filter=-n:512 (negative filter) skips the 512^3 runs.
//
// Data sets
//   CThead/…          the 113 big-endian uint16 slices 256×256 (spacing 1, 1, 2), tau = 400.
//                     Skipped with an error message when the slices are absent.
//   field/…/n:N       sources::makeField("hydrogen", 3dz2 orbital, default Bohr radius) sampled
//                     on N^3 float voxels (spacing 1), tau = 0.05 (normalised density). N = 256
//                     is the default; N = 512 (the size the issue asks for) is registered too:
//                     it holds 0.5 GiB of samples plus ~0.6 GB for the VDB grid while its VDB
//                     benchmarks run, and sampling it takes a few seconds (not timed).
//
// Extractors
//   marchingCubes        isosurface::marchingCubes, gradient normals, serial.
//   marchingTetrahedra   isosurface::marchingTetrahedra, split:5 (alternating five-tetrahedra)
//                        or split:6 (six around the main diagonal), gradient normals, serial.
//   vdbVolumeToMesh      openvdb::tools::volumeToMesh(grid, points, triangles, quads, tau, 0)
//                        on a FloatGrid copied from the same dense samples (exact copy,
//                        tolerance 0; the copy is not timed). TBB-parallel: threads:1 / threads:2
//                        set tbb::global_control. No normals are computed, the output is mostly
//                        quads (dual contouring style) with a few triangles, and VDB treats
//                        value < tau as inside, so its orientation is the reverse of voxlab's.
//                        The grid is a sparse tree padded with background outside the data box,
//                        so VDB also closes surfaces at the border; voxlab runs without shell.
//
// Reading the output
//   Time          wall-clock time per extraction (UseRealTime, milliseconds).
//   items_per_second  cells (nx-1)(ny-1)(nz-1) processed per second: the throughput to compare.
//   triangles / vertices  mesh size of the voxlab extractors (one vertex per transverse
//                 segment). For VDB: points, quads, triangles, and tri_equiv = triangles +
//                 2 quads, the triangle count after splitting the quads.
#include <benchmark/benchmark.h>

#include <openvdb/openvdb.h>
#include <openvdb/tools/Dense.h>
#include <openvdb/tools/VolumeToMesh.h>
#include <tbb/global_control.h>

#include <cstdint>
#include <cstdlib>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "core/volume.h"
#include "io/raw_reader.h"
#include "isosurface/marching_cubes.h"
#include "isosurface/marching_tetrahedra.h"
#include "sources/procedural.h"

namespace {

using namespace voxlab;

constexpr double kCtheadTau = 400.0;
constexpr double kFieldTau = 0.05;

std::string sharedData() {
  const char* env = std::getenv("VOXLAB_SHARED_DATA");
  return env && *env ? std::string(env) : std::string("../shared/data");
}

/// One data set at a time (the 512^3 field is large): the benchmarks are registered grouped
/// by data set, so each is loaded once.
struct Dataset {
  std::string key;
  std::string error;  ///< non-empty when the data could not be loaded
  double tau = 0;
  std::optional<Volume<uint16_t>> u16;  ///< CThead in its native type
  std::optional<Volume<float>> f32;     ///< procedural field
  openvdb::FloatGrid::Ptr grid;         ///< built on first VDB use

  Index3 dims() const { return u16 ? u16->dims() : f32->dims(); }
  int64_t cells() const {
    const Index3 d = dims();
    return (d[0] - 1) * (d[1] - 1) * (d[2] - 1);
  }
};

Dataset& current() {
  static Dataset d;
  return d;
}

Dataset& ctheadData() {
  Dataset& d = current();
  if (d.key == "cthead") return d;
  d = Dataset{};
  d.key = "cthead";
  d.tau = kCtheadTau;
  try {
    io::RawOptions o;
    o.path = sharedData() + "/volumes/cthead/CThead.%d";
    o.nx = 256;
    o.ny = 256;
    o.nz = 113;
    o.type = VoxelType::u16;
    o.big_endian = true;
    o.spacing = {1, 1, 2};
    d.u16 = std::get<Volume<uint16_t>>(io::readRaw(o));
  } catch (const std::exception& e) {
    d.error = std::string("CThead not available (set VOXLAB_SHARED_DATA): ") + e.what();
  }
  return d;
}

Dataset& fieldData(int64_t n) {
  Dataset& d = current();
  const std::string key = "hydrogen" + std::to_string(n);
  if (d.key == key) return d;
  d = Dataset{};
  d.key = key;
  d.tau = kFieldTau;
  sources::ProceduralSpec spec;
  spec.kind = "hydrogen";
  spec.orbital = "3dz2";
  spec.nx = spec.ny = spec.nz = n;
  const FieldPtr f = sources::makeField(spec);
  d.f32 = sources::sampleField(*f, spec);
  return d;
}

/// FloatGrid holding exactly the dense samples (tolerance 0), with the volume's spacing and
/// origin as a linear transform so VDB's points are world coordinates like voxlab's.
openvdb::FloatGrid::Ptr gridOf(Dataset& d) {
  if (d.grid) return d.grid;
  Volume<float> tmp;
  Volume<float>* vol = nullptr;
  if (d.f32) {
    vol = &*d.f32;
  } else {
    tmp = toFloat(*d.u16);
    vol = &tmp;
  }
  const openvdb::CoordBBox bbox(openvdb::Coord(0, 0, 0),
                                openvdb::Coord(int(vol->nx() - 1), int(vol->ny() - 1), int(vol->nz() - 1)));
  openvdb::tools::Dense<float, openvdb::tools::LayoutXYZ> dense(bbox, vol->data());  // x fastest, as Volume
  const auto range = vol->range();
  auto grid = openvdb::FloatGrid::create(range.first);  // background: the minimum (outside) value
  openvdb::tools::copyFromDense(dense, *grid, 0.0f);
  auto xf = openvdb::math::Transform::createLinearTransform(1.0);
  xf->preScale(openvdb::Vec3d(vol->spacing().x, vol->spacing().y, vol->spacing().z));
  xf->postTranslate(openvdb::Vec3d(vol->origin().x, vol->origin().y, vol->origin().z));
  grid->setTransform(xf);
  d.grid = grid;
  return grid;
}

void finish(benchmark::State& state, const Dataset& d) {
  state.SetItemsProcessed(int64_t(state.iterations()) * d.cells());
  state.SetLabel(d.key + " tau=" + std::to_string(d.tau).substr(0, 6));
}

void runMc(benchmark::State& state, Dataset& d) {
  if (!d.error.empty()) {
    state.SkipWithError(d.error.c_str());
    return;
  }
  isosurface::McStats st;
  for (auto _ : state) {
    Mesh m = d.u16 ? isosurface::marchingCubes(*d.u16, d.tau, {}, &st)
                   : isosurface::marchingCubes(*d.f32, d.tau, {}, &st);
    benchmark::DoNotOptimize(m.triangles.data());
  }
  state.counters["triangles"] = double(st.triangles);
  state.counters["vertices"] = double(st.vertices);
  finish(state, d);
}

void runMt(benchmark::State& state, Dataset& d, int split) {
  if (!d.error.empty()) {
    state.SkipWithError(d.error.c_str());
    return;
  }
  isosurface::MtOptions opt;
  opt.split = split == 6 ? isosurface::MtOptions::Split::six : isosurface::MtOptions::Split::five;
  isosurface::MtStats st;
  for (auto _ : state) {
    Mesh m = d.u16 ? isosurface::marchingTetrahedra(*d.u16, d.tau, opt, &st)
                   : isosurface::marchingTetrahedra(*d.f32, d.tau, opt, &st);
    benchmark::DoNotOptimize(m.triangles.data());
  }
  state.counters["triangles"] = double(st.triangles);
  state.counters["vertices"] = double(st.vertices);
  finish(state, d);
}

void runVdb(benchmark::State& state, Dataset& d, int threads) {
  if (!d.error.empty()) {
    state.SkipWithError(d.error.c_str());
    return;
  }
  const openvdb::FloatGrid::Ptr grid = gridOf(d);  // not timed
  tbb::global_control limit(tbb::global_control::max_allowed_parallelism, size_t(threads));
  std::vector<openvdb::Vec3s> points;
  std::vector<openvdb::Vec3I> triangles;
  std::vector<openvdb::Vec4I> quads;
  for (auto _ : state) {
    points.clear();
    triangles.clear();
    quads.clear();
    openvdb::tools::volumeToMesh(*grid, points, triangles, quads, d.tau, 0.0);
    benchmark::DoNotOptimize(points.data());
  }
  state.counters["points"] = double(points.size());
  state.counters["quads"] = double(quads.size());
  state.counters["triangles"] = double(triangles.size());
  state.counters["tri_equiv"] = double(triangles.size() + 2 * quads.size());
  finish(state, d);
}

void configure(benchmark::internal::Benchmark* b) {
  b->Unit(benchmark::kMillisecond)->UseRealTime();
}

void registerAll() {
  using benchmark::RegisterBenchmark;
  using benchmark::State;
  // CThead at tau = 400.
  configure(RegisterBenchmark("CThead/marchingCubes", [](State& s) { runMc(s, ctheadData()); }));
  configure(RegisterBenchmark("CThead/marchingTetrahedra", [](State& s) {
              runMt(s, ctheadData(), int(s.range(0)));
            })->ArgNames({"split"})->Arg(5)->Arg(6));
  configure(RegisterBenchmark("CThead/vdbVolumeToMesh", [](State& s) {
              runVdb(s, ctheadData(), int(s.range(0)));
            })->ArgNames({"threads"})->Arg(1)->Arg(2));
  // Procedural hydrogen field, one size after the other (n:256 default, n:512 ~0.5 GiB).
  for (int64_t n : {int64_t(256), int64_t(512)}) {
    configure(RegisterBenchmark("field/marchingCubes", [](State& s) {
                runMc(s, fieldData(s.range(0)));
              })->ArgNames({"n"})->Args({n}));
    configure(RegisterBenchmark("field/marchingTetrahedra", [](State& s) {
                runMt(s, fieldData(s.range(0)), int(s.range(1)));
              })->ArgNames({"n", "split"})->Args({n, 5})->Args({n, 6}));
    configure(RegisterBenchmark("field/vdbVolumeToMesh", [](State& s) {
                runVdb(s, fieldData(s.range(0)), int(s.range(1)));
              })->ArgNames({"n", "threads"})->Args({n, 1})->Args({n, 2}));
  }
}

}  // namespace

int main(int argc, char** argv) {
  openvdb::initialize();
  registerAll();
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
