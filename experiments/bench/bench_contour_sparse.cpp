// Contour reconstruction at 0.25 mm cells, dense against sparse storage: contour.field of a
// 100-slice structure the size of a body outline (the organ of bench_contour scaled five times:
// about 300 x 200 mm, slices 2.5 mm apart, 250 contour points each) on a 0.25 mm grid, once as the
// dense volume (through the OpenVDB grid, the default) and once as the sparse grid built plane by
// plane (storage: sparse). A plain program, one run per process, so each run's peak RSS is its own:
//
//   build/bin/bench_contour_sparse dense|sparse [CELL] [Z_SUBDIVISIONS]
//
// Prints one CSV line: method, cell, z_subdivisions, planes, grid points, ms, active voxels, grid
// bytes, dense bytes, peak RSS (MB, getrusage). experiments/bench/contour_sparse.sh runs the rounds.
#include <sys/resource.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <string>

#include "bench_data.h"
#include "contour/field.h"

using namespace voxlab;

int main(int argc, char** argv) {
  if (argc < 2) {
    std::fprintf(stderr, "usage: %s dense|sparse [CELL] [Z_SUBDIVISIONS]\n", argv[0]);
    return 2;
  }
  const std::string method = argv[1];
  const double cell = argc > 2 ? std::atof(argv[2]) : 0.25;
  const int sub = argc > 3 ? std::atoi(argv[3]) : 1;
  const ContourStack stack = bench::organStack(5, 250);
  contour::FieldOptions o;
  o.cell_size = cell;
  o.z_subdivisions = sub;
  contour::FieldStats st;
  const auto t0 = std::chrono::steady_clock::now();
  if (method == "dense") {
    const Volume<float> v = contour::buildField(stack, o, &st);
  } else if (method == "sparse") {
    const SparseVolume v = contour::buildSparseField(stack, o, &st);
  } else {
    std::fprintf(stderr, "unknown method %s\n", method.c_str());
    return 2;
  }
  const double ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
  std::printf("%s,%g,%d,%llu,%llu,%.1f,%llu,%llu,%llu,%.0f\n", method.c_str(), cell, sub, (unsigned long long)st.planes,
              (unsigned long long)st.grid_points, ms, (unsigned long long)st.vdb_active_voxels,
              (unsigned long long)st.vdb_bytes, (unsigned long long)st.dense_bytes, bench::peakRssMb());
  return 0;
}
