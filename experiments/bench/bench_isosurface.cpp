// Isosurface extraction benchmark: the voxlab extractors (marching cubes, iso.fast, octree and
// min/max-index queries, MC33, marching tetrahedra) against OpenVDB's tools::volumeToMesh and,
// when built with -DVOXLAB_WITH_VTK=ON, VTK's vtkMarchingCubes and vtkFlyingEdges3D, all in one
// binary on the same dense samples.
//
// Build and run (from the repository root, so the default data path ../shared/data resolves; or
// set VOXLAB_SHARED_DATA to the directory holding volumes/cthead/CThead.1 … CThead.113):
//
//   cmake -S . -B build-bench -G Ninja -DCMAKE_BUILD_TYPE=Release -DVOXLAB_WITH_VTK=ON -DVOXLAB_BUILD_TESTS=OFF
//   ninja -C build-bench bench_isosurface
//   build-bench/bin/bench_isosurface --benchmark_min_time=0.5 --benchmark_counters_tabular=true
//
// (libbenchmark 1.7.1 takes --benchmark_min_time in plain seconds; newer versions also accept
// "0.5s".) --benchmark_filter=CThead or --benchmark_filter=n:512 runs a subset;
// --benchmark_filter=-n:256 (negative filter) skips the 256^3 runs. The comparison of the
// extractors on CThead and the 512^3 field (results/bench/RESULTS_isosurface.md) is
//   --benchmark_filter='^CThead/([^m]|mc|marchingC)|^field/([^m]|mc|marchingC).*n:512'
// i.e. everything but marching tetrahedra and the 256^3 field.
//
// Data sets
//   CThead/…          the 113 big-endian uint16 slices 256×256 (spacing 1, 1, 2), tau = 400.
//                     Skipped with an error message when the slices are absent.
//   ctHU/…            CThead as int16 Hounsfield units (raw - 1024), tau = 300 HU (bone).
//   field/…/n:N       sources::makeField("hydrogen", 3dz2 orbital, default Bohr radius) sampled
//                     on N^3 float voxels (spacing 1), tau = 0.05 (normalised density). N = 256
//                     and N = 512 (the size of the project goals in RESULTS_isosurface.md) are
//                     registered: 512^3 holds 0.5 GiB of samples plus ~0.6 GB for the VDB
//                     grid and the octree / index while their benchmarks run; sampling it
//                     takes a few seconds (not timed).
//
// Extractors (all with gradient normals unless said otherwise; "serial" = no TBB inside, so it
// is registered for one thread only)
//   marchingCubes        isosurface::marchingCubes, serial.
//   fastExtract          isosurface::fastExtract (iso.fast): chunked, TBB-parallel, row trimming.
//                        threads:N sets tbb::global_control.
//   fastScalar           fastExtract with FastOptions::simd off (the scalar row passes: the same
//                        mesh), for A/B rounds against fastExtract, threads:N.
//   readSamples          not an extractor: every byte of the samples read once (XOR-folded), planes
//                        in parallel (TBB), threads:N: the machine's read bandwidth beside the
//                        extractors, whose classification pass streams the samples the same way.
//   octreeBuild          isosurface::BonoOctree::build (TBB-parallel leaf min/max), threads:N.
//   octreeQuery          isosurface::extractOctree on a prebuilt octree (build not timed): the
//                        cost of one extra threshold; its cells are tiled on iso.fast's row
//                        passes, threads:N sets tbb::global_control.
//   indexBuild           isosurface::CellIndex::build with 256 buckets (TBB-parallel), threads:N.
//   indexQuery           isosurface::extractIndexed on a prebuilt index (build not timed), tiled
//                        like octreeQuery, threads:N.
//   mc33                 isosurface::mc33 (Marching Cubes 33) on iso.fast's row passes, threads:N
//                        sets tbb::global_control; compiled in only when
//                        isosurface/mc33.h exists (define VOXLAB_BENCH_NO_MC33 to leave it out).
//   marchingTetrahedra   isosurface::marchingTetrahedra, split:5 (alternating five-tetrahedra)
//                        or split:6 (six around the main diagonal), serial.
//   vtkMarchingCubes     (VOXLAB_HAVE_VTK) vtkMarchingCubes, serial, ComputeNormals on,
//                        ComputeGradients / ComputeScalars off.
//   vtkFlyingEdges3D     (VOXLAB_HAVE_VTK) vtkFlyingEdges3D, same flags, vtkSMPTools-parallel:
//                        threads:N calls vtkSMPTools::Initialize(N) (and sets tbb::global_control).
//                        The label names the SMP backend (Debian's VTK 9.1: TBB).
//                        Both VTK filters read a vtkImageData whose point scalars wrap the
//                        volume's own samples (vtkAOSDataArrayTemplate::SetArray, no copy) with
//                        the volume's spacing and origin; like voxlab, VTK classifies a sample
//                        as inside iff value >= tau, so the triangle counts are comparable.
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
//   items_per_second  cells (nx-1)(ny-1)(nz-1) of the volume per second: the throughput to
//                 compare (for the queries too: the whole volume's cells per query time).
//   triangles / vertices  mesh size (voxlab: one vertex per transverse grid edge; VTK: output
//                 polys / points; normals = 1 iff the output has vertex normals). For VDB:
//                 points, quads, triangles, and tri_equiv = triangles + 2 quads, the triangle
//                 count after splitting the quads.
#include <benchmark/benchmark.h>

#include "bench_data.h"
#include "core/cpu.h"

#include <openvdb/openvdb.h>
#include <openvdb/tools/Dense.h>
#include <openvdb/tools/VolumeToMesh.h>
#include <tbb/global_control.h>
#include <tbb/parallel_reduce.h>

#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <memory>
#include <optional>
#include <stdexcept>
#include <string>
#include <type_traits>
#include <variant>
#include <vector>

#include "core/volume.h"
#include "io/raw_reader.h"
#include "isosurface/cell_index.h"
#include "isosurface/fast.h"
#include "isosurface/marching_cubes.h"
#include "isosurface/marching_tetrahedra.h"
#include "isosurface/octree.h"
#include "sources/procedural.h"

#if defined(__has_include) && !defined(VOXLAB_BENCH_NO_MC33)
#if __has_include("isosurface/mc33.h")
#include "isosurface/mc33.h"
#define VOXLAB_BENCH_MC33 1
#endif
#endif

#ifdef VOXLAB_HAVE_VTK
#include <vtkFlyingEdges3D.h>
#include <vtkFloatArray.h>
#include <vtkImageData.h>
#include <vtkShortArray.h>
#include <vtkMarchingCubes.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkPolyData.h>
#include <vtkSMPTools.h>
#include <vtkSmartPointer.h>
#include <vtkUnsignedShortArray.h>
#endif

namespace {

using namespace voxlab;

constexpr double kCtheadTau = 400.0;
/// Bone in the CT-like volume in Hounsfield units (CThead's raw values - 1024, int16).
constexpr double kHuTau = 300.0;
constexpr double kFieldTau = 0.05;

/// One data set at a time (the 512^3 field is large): the benchmarks are registered grouped
/// by data set, so each is loaded once; derived structures are built on first use.
struct Dataset {
  std::string key;
  std::string error;  ///< non-empty when the data could not be loaded
  double tau = 0;
  AnyVolume vol;                                   ///< uint16 (CThead) or float (field)
  openvdb::FloatGrid::Ptr grid;                    ///< built on first VDB use
  std::shared_ptr<isosurface::BonoOctree> octree;  ///< built on first octree query
  std::shared_ptr<isosurface::CellIndex> index;    ///< built on first index query
#ifdef VOXLAB_HAVE_VTK
  vtkSmartPointer<vtkImageData> image;  ///< wraps vol's samples (no copy)
#endif

  const Volume<uint16_t>* u16() const { return std::get_if<Volume<uint16_t>>(&vol); }
  const Volume<float>* f32() const { return std::get_if<Volume<float>>(&vol); }
  Index3 dims() const { return dimsOf(vol); }
  int64_t cells() const {
    const Index3 d = dims();
    return (d[0] - 1) * (d[1] - 1) * (d[2] - 1);
  }
};

Dataset& current() {
  static Dataset d;
  return d;
}

void reset(Dataset& d) {
#ifdef VOXLAB_HAVE_VTK
  d.image = nullptr;  // drop the wrapper before the samples it points to
#endif
  d = Dataset{};
}

/// The current data set as `key` at threshold `tau`, loaded by `load()` on first use; a loader that
/// throws leaves the data set with its error (the benchmarks then report it and skip).
template <class Load>
Dataset& headData(const char* key, double tau, Load&& load) {
  Dataset& d = current();
  if (d.key == key) return d;
  reset(d);
  d.key = key;
  d.tau = tau;
  try {
    d.vol = load();
  } catch (const std::exception& e) {
    d.error = std::string("CThead not available (set VOXLAB_SHARED_DATA): ") + e.what();
  }
  return d;
}

Dataset& ctheadData() {
  return headData("cthead", kCtheadTau, [] { return AnyVolume(bench::readCthead()); });
}

/// A CT-like volume in Hounsfield units: CThead's samples as int16 HU (raw - 1024, so air is
/// about -1024), the layout of a clinical CT series after its rescale; signed samples take the
/// extractors' int16 paths.
Dataset& ctHuData() {
  return headData("cthu", kHuTau, [] {
    const Volume<uint16_t> raw = bench::readCthead();
    Volume<int16_t> hu(raw.nx(), raw.ny(), raw.nz());
    hu.setSpacing(raw.spacing());
    hu.setOrigin(raw.origin());
    for (size_t n = 0; n < raw.values().size(); ++n) hu.values()[n] = int16_t(int(raw.values()[n]) - 1024);
    return AnyVolume(std::move(hu));
  });
}

Dataset& fieldData(int64_t n) {
  Dataset& d = current();
  const std::string key = "hydrogen" + std::to_string(n);
  if (d.key == key) return d;
  reset(d);
  d.key = key;
  d.tau = kFieldTau;
  sources::ProceduralSpec spec;
  spec.kind = "hydrogen";
  spec.orbital = "3dz2";
  spec.nx = spec.ny = spec.nz = n;
  const FieldPtr f = sources::makeField(spec);
  d.vol = sources::sampleField(*f, spec);
  return d;
}

/// FloatGrid holding exactly the dense samples (tolerance 0), with the volume's spacing and
/// origin as a linear transform so VDB's points are world coordinates like voxlab's.
openvdb::FloatGrid::Ptr gridOf(Dataset& d) {
  if (d.grid) return d.grid;
  Volume<float> tmp;
  const Volume<float>* vol = d.f32();
  if (!vol) {
    tmp = toFloat(d.vol);
    vol = &tmp;
  }
  const openvdb::CoordBBox bbox(openvdb::Coord(0, 0, 0),
                                openvdb::Coord(int(vol->nx() - 1), int(vol->ny() - 1), int(vol->nz() - 1)));
  // x fastest, as Volume; Dense wants a non-const pointer but copyFromDense only reads it.
  openvdb::tools::Dense<float, openvdb::tools::LayoutXYZ> dense(bbox, const_cast<float*>(vol->data()));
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

void finish(benchmark::State& state, const Dataset& d, const std::string& extra = {}) {
  state.SetItemsProcessed(int64_t(state.iterations()) * d.cells());
  state.SetLabel(d.key + " tau=" + std::to_string(d.tau).substr(0, 6) + extra);
}

bool usable(benchmark::State& state, const Dataset& d) {
  if (d.error.empty()) return true;
  state.SkipWithError(d.error.c_str());
  return false;
}

/// Runs f(); an exception (e.g. from an extractor still in development) skips the benchmark
/// with its message instead of terminating the whole binary. Inside the timing loop, break
/// when it returns false.
template <class F>
bool attempt(benchmark::State& state, F&& f) {
  try {
    f();
    return true;
  } catch (const std::exception& e) {
    state.SkipWithError(e.what());
    return false;
  }
}

void runMc(benchmark::State& state, Dataset& d) {
  if (!usable(state, d)) return;
  isosurface::McStats st;
  for (auto _ : state) {
    if (!attempt(state, [&] {
          Mesh m = isosurface::marchingCubes(d.vol, d.tau, {}, &st);
          benchmark::DoNotOptimize(m.triangles.data());
        }))
      break;
  }
  state.counters["triangles"] = double(st.triangles);
  state.counters["vertices"] = double(st.vertices);
  finish(state, d);
}

/// XOR of the 8-byte words of p[0, n) (n a multiple of 8), a loop the compiler vectorises; inlined
/// into foldWordsAvx2 too, so that on CPUs with AVX2 one thread is bound by memory, not by the loop.
[[gnu::always_inline]] inline uint64_t foldWords(const unsigned char* p, size_t n) {
  uint64_t f = 0;
  for (size_t i = 0; i < n; i += 8) {
    uint64_t w;
    std::memcpy(&w, p + i, 8);
    f ^= w;
  }
  return f;
}
#if defined(__GNUC__) && defined(__x86_64__)
__attribute__((target("avx2"))) uint64_t foldWordsAvx2(const unsigned char* p, size_t n) { return foldWords(p, n); }
#endif

/// Reads every byte of the samples once, z planes in parallel, folding them by XOR (a few
/// instructions per 16 bytes, so the loop runs at memory speed): the read ceiling of this machine
/// for a bandwidth-bound pass such as the classification, at one thread and at two.
void runReadSamples(benchmark::State& state, Dataset& d, int threads) {
  if (!usable(state, d)) return;
  tbb::global_control limit(tbb::global_control::max_allowed_parallelism, size_t(threads));
  uint64_t fold = 0;
  for (auto _ : state) {
    fold = std::visit(
        [&](const auto& v) {
          const auto* x = reinterpret_cast<const unsigned char*>(v.values().data());
          const size_t plane = size_t(v.nx() * v.ny()) * sizeof(v.values()[0]);
          return tbb::parallel_reduce(
              tbb::blocked_range<int64_t>(0, v.nz()), uint64_t(0),
              [&](const tbb::blocked_range<int64_t>& r, uint64_t f) {
                for (int64_t k = r.begin(); k != r.end(); ++k) {
                  const unsigned char* p = x + plane * size_t(k);
                  const size_t n8 = plane / 8 * 8;
#if defined(__GNUC__) && defined(__x86_64__)
                  f ^= cpuHasAvx2() ? foldWordsAvx2(p, n8) : foldWords(p, n8);
#else
                  f ^= foldWords(p, n8);
#endif
                  for (size_t i = n8; i < plane; ++i) f ^= p[i];
                }
                return f;
              },
              [](uint64_t a, uint64_t b) { return a ^ b; });
        },
        d.vol);
    benchmark::DoNotOptimize(fold);
  }
  state.SetBytesProcessed(
      int64_t(state.iterations()) *
      std::visit([](const auto& v) { return int64_t(v.values().size() * sizeof(v.values()[0])); }, d.vol));
  finish(state, d);
}

void runFast(benchmark::State& state, Dataset& d, int threads, bool simd = true) {
  if (!usable(state, d)) return;
  tbb::global_control limit(tbb::global_control::max_allowed_parallelism, size_t(threads));
  isosurface::FastStats st;
  isosurface::FastOptions fo;
  fo.simd = simd;
  for (auto _ : state) {
    if (!attempt(state, [&] {
          Mesh m = isosurface::fastExtract(d.vol, d.tau, fo, &st);
          benchmark::DoNotOptimize(m.triangles.data());
        }))
      break;
  }
  state.counters["triangles"] = double(st.mc.triangles);
  state.counters["vertices"] = double(st.mc.vertices);
  state.counters["cells_visited"] = double(st.mc.cells_visited);
  state.counters["chunks"] = double(st.chunks);
  finish(state, d);
}

const isosurface::BonoOctree& octreeOf(Dataset& d) {
  if (!d.octree) d.octree = std::make_shared<isosurface::BonoOctree>(isosurface::BonoOctree::build(d.vol, false));
  return *d.octree;
}

const isosurface::CellIndex& indexOf(Dataset& d) {
  if (!d.index) d.index = std::make_shared<isosurface::CellIndex>(isosurface::CellIndex::build(d.vol, false, 256));
  return *d.index;
}

void runOctreeBuild(benchmark::State& state, Dataset& d, int threads) {
  if (!usable(state, d)) return;
  tbb::global_control limit(tbb::global_control::max_allowed_parallelism, size_t(threads));
  uint64_t nodes = 0, bytes = 0;
  for (auto _ : state) {
    if (!attempt(state, [&] {
          isosurface::BonoOctree t = isosurface::BonoOctree::build(d.vol, false);
          nodes = t.numNodes();
          bytes = t.bytes();
          benchmark::DoNotOptimize(nodes);
        }))
      break;
  }
  state.counters["nodes"] = double(nodes);
  state.counters["bytes"] = double(bytes);
  finish(state, d);
}

void runOctreeQuery(benchmark::State& state, Dataset& d, int threads) {
  if (!usable(state, d)) return;
  const isosurface::BonoOctree* built = nullptr;
  if (!attempt(state, [&] { built = &octreeOf(d); })) return;  // not timed
  const isosurface::BonoOctree& tree = *built;
  tbb::global_control limit(tbb::global_control::max_allowed_parallelism, size_t(threads));
  isosurface::McStats st;
  isosurface::OctreeQueryStats qs;
  for (auto _ : state) {
    if (!attempt(state, [&] {
          Mesh m = isosurface::extractOctree(tree, d.vol, d.tau, {}, &st, &qs);
          benchmark::DoNotOptimize(m.triangles.data());
        }))
      break;
  }
  state.counters["triangles"] = double(st.triangles);
  state.counters["vertices"] = double(st.vertices);
  state.counters["candidate_cells"] = double(qs.candidate_cells);
  state.counters["nodes_visited"] = double(qs.nodes_visited);
  finish(state, d);
}

void runIndexBuild(benchmark::State& state, Dataset& d, int threads) {
  if (!usable(state, d)) return;
  tbb::global_control limit(tbb::global_control::max_allowed_parallelism, size_t(threads));
  uint64_t listed = 0, bytes = 0;
  for (auto _ : state) {
    if (!attempt(state, [&] {
          isosurface::CellIndex ix = isosurface::CellIndex::build(d.vol, false, 256);
          listed = ix.numListed();
          bytes = ix.bytes();
          benchmark::DoNotOptimize(listed);
        }))
      break;
  }
  state.counters["listed_cells"] = double(listed);
  state.counters["bytes"] = double(bytes);
  finish(state, d);
}

void runIndexQuery(benchmark::State& state, Dataset& d, int threads) {
  if (!usable(state, d)) return;
  const isosurface::CellIndex* built = nullptr;
  if (!attempt(state, [&] { built = &indexOf(d); })) return;  // not timed
  const isosurface::CellIndex& ix = *built;
  tbb::global_control limit(tbb::global_control::max_allowed_parallelism, size_t(threads));
  isosurface::McStats st;
  isosurface::IndexQueryStats qs;
  for (auto _ : state) {
    if (!attempt(state, [&] {
          Mesh m = isosurface::extractIndexed(ix, d.vol, d.tau, {}, &st, &qs);
          benchmark::DoNotOptimize(m.triangles.data());
        }))
      break;
  }
  state.counters["triangles"] = double(st.triangles);
  state.counters["vertices"] = double(st.vertices);
  state.counters["candidate_cells"] = double(qs.candidate_cells);
  state.counters["full"] = ix.full() ? 1.0 : 0.0;
  finish(state, d);
}

#ifdef VOXLAB_BENCH_MC33
void runMc33(benchmark::State& state, Dataset& d, int threads) {
  if (!usable(state, d)) return;
  tbb::global_control limit(tbb::global_control::max_allowed_parallelism, size_t(threads));
  isosurface::Mc33Stats st;
  for (auto _ : state) {
    if (!attempt(state, [&] {
          Mesh m = isosurface::mc33(d.vol, d.tau, {}, &st);
          benchmark::DoNotOptimize(m.triangles.data());
        }))
      break;
  }
  state.counters["triangles"] = double(st.triangles);
  state.counters["vertices"] = double(st.vertices);
  state.counters["interior_vertices"] = double(st.interior_vertices);
  finish(state, d);
}
#endif

void runMt(benchmark::State& state, Dataset& d, int split) {
  if (!usable(state, d)) return;
  isosurface::MtOptions opt;
  opt.split = split == 6 ? isosurface::MtOptions::Split::six : isosurface::MtOptions::Split::five;
  isosurface::MtStats st;
  for (auto _ : state) {
    if (!attempt(state, [&] {
          Mesh m = isosurface::marchingTetrahedra(d.vol, d.tau, opt, &st);
          benchmark::DoNotOptimize(m.triangles.data());
        }))
      break;
  }
  state.counters["triangles"] = double(st.triangles);
  state.counters["vertices"] = double(st.vertices);
  finish(state, d);
}

void runVdb(benchmark::State& state, Dataset& d, int threads) {
  if (!usable(state, d)) return;
  const openvdb::FloatGrid::Ptr grid = gridOf(d);  // not timed
  tbb::global_control limit(tbb::global_control::max_allowed_parallelism, size_t(threads));
  std::vector<openvdb::Vec3s> points;
  std::vector<openvdb::Vec3I> triangles;
  std::vector<openvdb::Vec4I> quads;
  for (auto _ : state) {
    if (!attempt(state, [&] {
          points.clear();
          triangles.clear();
          quads.clear();
          openvdb::tools::volumeToMesh(*grid, points, triangles, quads, d.tau, 0.0);
          benchmark::DoNotOptimize(points.data());
        }))
      break;
  }
  state.counters["points"] = double(points.size());
  state.counters["quads"] = double(quads.size());
  state.counters["triangles"] = double(triangles.size());
  state.counters["tri_equiv"] = double(triangles.size() + 2 * quads.size());
  finish(state, d);
}

#ifdef VOXLAB_HAVE_VTK
/// vtkImageData over the volume's own samples (no copy; the array does not own them).
vtkImageData* imageOf(Dataset& d) {
  if (d.image) return d.image;
  auto img = vtkSmartPointer<vtkImageData>::New();
  const Index3 n = d.dims();
  img->SetDimensions(int(n[0]), int(n[1]), int(n[2]));
  const vtkIdType count = vtkIdType(n[0] * n[1] * n[2]);
  std::visit(
      [&](const auto& v) {
        img->SetSpacing(v.spacing().x, v.spacing().y, v.spacing().z);
        img->SetOrigin(v.origin().x, v.origin().y, v.origin().z);
        using T = typename std::decay_t<decltype(v)>::value_type;
        vtkSmartPointer<vtkDataArray> arr;
        if constexpr (std::is_same_v<T, uint16_t>) {
          auto a = vtkSmartPointer<vtkUnsignedShortArray>::New();
          a->SetArray(const_cast<uint16_t*>(v.data()), count, /*save=*/1);
          arr = a;
        } else if constexpr (std::is_same_v<T, int16_t>) {
          auto a = vtkSmartPointer<vtkShortArray>::New();
          a->SetArray(const_cast<int16_t*>(v.data()), count, /*save=*/1);
          arr = a;
        } else if constexpr (std::is_same_v<T, float>) {
          auto a = vtkSmartPointer<vtkFloatArray>::New();
          a->SetArray(const_cast<float*>(v.data()), count, /*save=*/1);
          arr = a;
        } else {
          throw std::logic_error("bench_isosurface: no VTK wrapper for this voxel type");
        }
        arr->SetName("scalars");
        img->GetPointData()->SetScalars(arr);
      },
      d.vol);
  d.image = img;
  return img;
}

template <class Filter>
void runVtk(benchmark::State& state, Dataset& d, int threads) {
  if (!usable(state, d)) return;
  vtkImageData* img = imageOf(d);  // not timed
  vtkSMPTools::Initialize(threads);
  tbb::global_control limit(tbb::global_control::max_allowed_parallelism, size_t(threads));
  vtkNew<Filter> f;
  f->SetInputData(img);
  f->SetValue(0, d.tau);
  f->ComputeNormalsOn();
  f->ComputeGradientsOff();
  f->ComputeScalarsOff();
  for (auto _ : state) {
    if (!attempt(state, [&] {
          f->Modified();  // force re-execution
          f->Update();
          benchmark::DoNotOptimize(f->GetOutput());
        }))
      break;
  }
  vtkPolyData* out = f->GetOutput();
  state.counters["triangles"] = double(out->GetNumberOfPolys());
  state.counters["vertices"] = double(out->GetNumberOfPoints());
  state.counters["normals"] = out->GetPointData()->GetNormals() ? 1.0 : 0.0;
  state.counters["smp_threads"] = double(vtkSMPTools::GetEstimatedNumberOfThreads());
  finish(state, d, std::string(" smp=") + vtkSMPTools::GetBackend());
  // (vtkSMPTools::Initialize(0) would not reset the TBB arena: every VTK benchmark sets its own.)
}
#endif

void configure(benchmark::internal::Benchmark* b) { b->Unit(benchmark::kMillisecond)->UseRealTime(); }

/// Registers every extractor on one data set; `get(state)` loads it; `n` (0 for CThead) is
/// the first argument of the field benchmarks.
template <class Get>
void registerSet(const std::string& prefix, int64_t n, Get get) {
  using benchmark::RegisterBenchmark;
  using benchmark::State;
  const bool field = n > 0;
  // Arguments: (n,) and then the per-benchmark one; the lambdas read the last range.
  auto serial = [&](const std::string& name, auto fn) {
    auto* b = RegisterBenchmark((prefix + "/" + name).c_str(), [get, fn](State& s) { fn(s, get(s)); });
    if (field) b->ArgNames({"n"})->Args({n});
    configure(b);
  };
  auto threaded = [&](const std::string& name, auto fn) {
    auto* b = RegisterBenchmark((prefix + "/" + name).c_str(),
                                [get, fn, field](State& s) { fn(s, get(s), int(s.range(field ? 1 : 0))); });
    if (field) {
      b->ArgNames({"n", "threads"})->Args({n, 1})->Args({n, 2});
    } else {
      b->ArgNames({"threads"})->Arg(1)->Arg(2);
    }
    configure(b);
  };
  serial("marchingCubes", [](State& s, Dataset& d) { runMc(s, d); });
  threaded("fastExtract", [](State& s, Dataset& d, int t) { runFast(s, d, t); });
  threaded("fastScalar", [](State& s, Dataset& d, int t) { runFast(s, d, t, /*simd=*/false); });
  threaded("readSamples", [](State& s, Dataset& d, int t) { runReadSamples(s, d, t); });
  threaded("octreeBuild", [](State& s, Dataset& d, int t) { runOctreeBuild(s, d, t); });
  threaded("octreeQuery", [](State& s, Dataset& d, int t) { runOctreeQuery(s, d, t); });
  threaded("indexBuild", [](State& s, Dataset& d, int t) { runIndexBuild(s, d, t); });
  threaded("indexQuery", [](State& s, Dataset& d, int t) { runIndexQuery(s, d, t); });
#ifdef VOXLAB_BENCH_MC33
  threaded("mc33", [](State& s, Dataset& d, int t) { runMc33(s, d, t); });
#endif
#ifdef VOXLAB_HAVE_VTK
  serial("vtkMarchingCubes", [](State& s, Dataset& d) { runVtk<vtkMarchingCubes>(s, d, 1); });
  threaded("vtkFlyingEdges3D", [](State& s, Dataset& d, int t) { runVtk<vtkFlyingEdges3D>(s, d, t); });
#endif
  threaded("vdbVolumeToMesh", [](State& s, Dataset& d, int t) { runVdb(s, d, t); });
  // Marching tetrahedra, split:5 and split:6.
  auto* b = RegisterBenchmark((prefix + "/marchingTetrahedra").c_str(),
                              [get, field](State& s) { runMt(s, get(s), int(s.range(field ? 1 : 0))); });
  if (field) {
    b->ArgNames({"n", "split"})->Args({n, 5})->Args({n, 6});
  } else {
    b->ArgNames({"split"})->Arg(5)->Arg(6);
  }
  configure(b);
}

void registerAll() {
  using benchmark::State;
  // CThead at tau = 400.
  registerSet("CThead", 0, [](State&) -> Dataset& { return ctheadData(); });
  // The same head as int16 Hounsfield units, bone at 300 HU.
  registerSet("ctHU", 0, [](State&) -> Dataset& { return ctHuData(); });
  // Procedural hydrogen field, one size after the other (n:256, n:512 ~0.5 GiB).
  for (int64_t n : {int64_t(256), int64_t(512)})
    registerSet("field", n, [](State& s) -> Dataset& { return fieldData(s.range(0)); });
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
