// Contour reconstruction benchmark (thesis §6.9-6.10): the field volume of a 5,000-point,
// 100-slice structure and its marching-cubes surface, with the thesis's accelerations switched
// on and off. The speed goal (README "Surfaces from contours"): volume + surface of such a
// structure in at most 50 ms.
//
//   cmake -S . -B build -G Ninja -DCMAKE_BUILD_TYPE=Release -DVOXLAB_BUILD_BENCH=ON && ninja -C build bench_contour
//   build/bin/bench_contour --benchmark_min_time=1 --benchmark_counters_tabular=true
//
// Structure: 100 slices 2.5 units apart; on each, one closed contour of 50 points, a wobbly
// ellipse whose size and orientation vary along z (like an organ outline in an RT Structure
// Set: about 60 x 40 units), 1-unit grid (cell_size 1; ~70 x 50 points per slice).
//   field/<variant>      contour.field only (FieldOptions: band + sectors 16 + OpenVDB = the
//                        default; nob = no narrow band; nos = no sectors; naive = neither; novdb =
//                        band + sectors without the sparse grid)
//   full/<variant>       field + marching cubes at 0 (the number the goal is about)
//   threads:N            tbb::global_control (outputs are identical for any N)
// Counters: distances = point-segment evaluations, voxels = grid points, triangles.
#include <benchmark/benchmark.h>
#include <tbb/global_control.h>

#include <cmath>

#include "bench_data.h"
#include "contour/field.h"
#include "isosurface/marching_cubes.h"

using namespace voxlab;

namespace {

contour::FieldOptions options(int variant) {
  contour::FieldOptions o;
  o.cell_size = 1;
  if (variant == 1 || variant == 3) o.narrow_band = false;
  if (variant == 2 || variant == 3) o.sectors = 0;
  if (variant == 4) o.vdb = false;
  return o;
}
const char* kVariants[] = {"default", "nob", "nos", "naive", "novdb"};

void run(benchmark::State& state, bool surface) {
  const int variant = int(state.range(0)), threads = int(state.range(1));
  tbb::global_control gc(tbb::global_control::max_allowed_parallelism, size_t(threads));
  static const ContourStack st = bench::organStack();
  contour::FieldStats fs;
  uint64_t tris = 0;
  for (auto _ : state) {
    Volume<float> v = contour::buildField(st, options(variant), &fs);
    if (surface) {
      Mesh m = isosurface::marchingCubes(v, 0.0);
      tris = m.numTriangles();
      benchmark::DoNotOptimize(m.triangles.data());
    }
    benchmark::DoNotOptimize(v.data());
  }
  state.SetLabel(std::string(kVariants[variant]) + " points=" + std::to_string(st.numPoints()));
  state.counters["distances"] = double(fs.distance_computations);
  state.counters["voxels"] = double(fs.grid_points);
  state.counters["pct_computed"] = 100.0 * double(fs.distance_voxels) / double(fs.grid_points);
  if (surface) state.counters["triangles"] = double(tris);
}

void BM_Field(benchmark::State& s) { run(s, false); }
void BM_Full(benchmark::State& s) { run(s, true); }

}  // namespace

BENCHMARK(BM_Field)
    ->Name("field")
    ->ArgsProduct({{0, 1, 2, 3, 4}, {1, 2}})
    ->ArgNames({"variant", "threads"})
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();
BENCHMARK(BM_Full)
    ->Name("full")
    ->ArgsProduct({{0, 4}, {1, 2}})
    ->ArgNames({"variant", "threads"})
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();
BENCHMARK_MAIN();
