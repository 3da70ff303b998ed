// Isosurface extraction straight from a sparse grid: isosurface::sparseExtract (what iso.fast runs
// on a sparse input: bricks in parallel, row trimming, gradient normals) against OpenVDB's
// tools::volumeToMesh on the same narrow-band level set of a mesh (openvdb::tools::
// meshToLevelSet, half width 3 voxels, the longest side of the mesh's box N voxels). The mesh must
// be closed: bunny.ply's holes let meshToLevelSet's sign flood fill leak (its level set has a few
// thousand zero crossings at 512^3), so the benchmark uses bunny_lowres.obj. A plain
// program with three commands, so a script can alternate methods and rounds on a shared machine
// and measure each method's peak memory in a process of its own:
//
//   build/bin/bench_iso_sparse make MESH N OUT.vdb     the level set of ../shared/data/meshes/MESH at N
//                                                      (VOXLAB_SHARED_DATA; bunny_lowres.obj, the closed bunny)
//   build/bin/bench_iso_sparse time GRID.vdb ROUNDS THREADS
//       ROUNDS alternating rounds (ours, then volumeToMesh; isovalue 0, adaptivity 0), one line per
//       extraction: method, round, ms, triangles (volumeToMesh: triangles + 2 quads), vertices
//   build/bin/bench_iso_sparse rss GRID.vdb ours|vdb THREADS
//       one extraction; rss_before_mb (the grid read) and peak_rss_mb (getrusage ru_maxrss)
//
// experiments/bench/iso_sparse.sh runs them (results/bench/iso_sparse.csv, RESULTS_iso_sparse.md).
#include <openvdb/openvdb.h>
#include <openvdb/tools/MeshToVolume.h>
#include <openvdb/tools/VolumeToMesh.h>
#include <sys/resource.h>
#include <unistd.h>
#include <tbb/global_control.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <string>
#include <vector>

#include "bench_data.h"
#include "core/mesh.h"
#include "core/sparse_volume_vdb.h"
#include "io/vdb_grid.h"
#include "isosurface/sparse_extract.h"

using namespace voxlab;

namespace {

double nowMs() {
  using namespace std::chrono;
  return duration<double, std::milli>(steady_clock::now().time_since_epoch()).count();
}

double rssMb() {
  std::ifstream in("/proc/self/statm");
  long pages = 0, resident = 0;
  in >> pages >> resident;
  return double(resident) * double(sysconf(_SC_PAGESIZE)) / (1024.0 * 1024.0);
}

int make(const std::string& mesh, int n, const std::string& out) {
  const Mesh m = readMesh(bench::sharedData() + "/meshes/" + mesh);
  double lo[3] = {1e30, 1e30, 1e30}, hi[3] = {-1e30, -1e30, -1e30};
  for (size_t v = 0; v < m.numVertices(); ++v)
    for (int a = 0; a < 3; ++a) {
      lo[a] = std::min(lo[a], double(m.positions[3 * v + a]));
      hi[a] = std::max(hi[a], double(m.positions[3 * v + a]));
    }
  const double extent = std::max({hi[0] - lo[0], hi[1] - lo[1], hi[2] - lo[2]});
  const auto xf = openvdb::math::Transform::createLinearTransform(extent / n);
  std::vector<openvdb::Vec3s> pts(m.numVertices());
  for (size_t v = 0; v < pts.size(); ++v)
    pts[v] = openvdb::Vec3s(m.positions[3 * v], m.positions[3 * v + 1], m.positions[3 * v + 2]);  // world space
  std::vector<openvdb::Vec3I> tris(m.numTriangles());
  for (size_t t = 0; t < tris.size(); ++t)
    tris[t] = openvdb::Vec3I(m.triangles[3 * t], m.triangles[3 * t + 1], m.triangles[3 * t + 2]);
  const double t0 = nowMs();
  openvdb::FloatGrid::Ptr g = openvdb::tools::meshToLevelSet<openvdb::FloatGrid>(*xf, pts, tris, 3.f);
  g->setName("bunny");
  const openvdb::CoordBBox b = g->evalActiveVoxelBoundingBox();
  std::printf("n=%d mesh_triangles=%zu level_set_ms=%.0f active_voxels=%llu leaves=%llu box=%dx%dx%d mem_mb=%.1f\n", n,
              m.numTriangles(), nowMs() - t0, (unsigned long long)g->activeVoxelCount(),
              (unsigned long long)g->tree().leafCount(), b.dim().x(), b.dim().y(), b.dim().z(),
              double(g->memUsage()) / 1048576.0);
  openvdb::io::File(out).write({g});
  return 0;
}

openvdb::FloatGrid::Ptr readGrid(const std::string& path) {
  openvdb::io::File f(path);
  f.open();
  auto g = openvdb::gridPtrCast<openvdb::FloatGrid>(f.readGrid("bunny"));
  f.close();
  return g;
}

struct Run {
  double ms = 0;
  uint64_t triangles = 0, vertices = 0;
};

Run ours(const SparseVolume& s) {
  isosurface::SparseExtractOptions o;
  o.parallel = o.trim = true;  // as iso.fast on a sparse input
  const double t0 = nowMs();
  const Mesh m = isosurface::sparseExtract(s, 0.0, o);
  return {nowMs() - t0, m.numTriangles(), m.numVertices()};
}

Run vdb(const openvdb::FloatGrid& g) {
  std::vector<openvdb::Vec3s> points;
  std::vector<openvdb::Vec3I> tris;
  std::vector<openvdb::Vec4I> quads;
  const double t0 = nowMs();
  openvdb::tools::volumeToMesh(g, points, tris, quads, 0.0, 0.0);
  return {nowMs() - t0, tris.size() + 2 * quads.size(), points.size()};
}

void print(const char* method, int round, int threads, const Run& r) {
  std::printf("method=%s round=%d threads=%d ms=%.2f triangles=%llu vertices=%llu\n", method, round, threads, r.ms,
              (unsigned long long)r.triangles, (unsigned long long)r.vertices);
  std::fflush(stdout);
}

}  // namespace

int main(int argc, char** argv) {
  io::initVdb();
  const std::string cmd = argc > 1 ? argv[1] : "";
  if (cmd == "make" && argc == 5) return make(argv[2], std::atoi(argv[3]), argv[4]);
  if ((cmd == "time" || cmd == "rss") && argc == 5) {
    const int threads = std::atoi(argv[4]);
    tbb::global_control c(tbb::global_control::max_allowed_parallelism, size_t(threads));
    const openvdb::FloatGrid::Ptr g = readGrid(argv[2]);
    const SparseVolume s = wrapGrid(openvdb::FloatGrid::ConstPtr(g));
    if (cmd == "time") {
      for (int r = 1; r <= std::atoi(argv[3]); ++r) {
        print("ours", r, threads, ours(s));
        print("volumeToMesh", r, threads, vdb(*g));
      }
      return 0;
    }
    const std::string method = argv[3];
    const double before = rssMb();
    const Run r = method == "ours" ? ours(s) : vdb(*g);
    std::printf("method=%s threads=%d ms=%.2f triangles=%llu rss_before_mb=%.1f peak_rss_mb=%.1f\n",
                method == "ours" ? "ours" : "volumeToMesh", threads, r.ms, (unsigned long long)r.triangles, before,
                bench::peakRssMb());
    return 0;
  }
  std::fprintf(stderr, "usage: %s make MESH N OUT.vdb | time GRID.vdb ROUNDS THREADS | rss GRID.vdb ours|vdb THREADS\n",
               argv[0]);
  return 2;
}
