// Packet closest-distance BVH (engine/voxelise/closest_packet.h) and the dense far field that
// uses it: exact against Embree's closest point on closed, holed and degenerate meshes; one
// value per (point, triangle) whatever the packet, seeds, bounds or kernel build; the dense
// volume identical for 1 and 2 threads; the far-field counters.
#include <gtest/gtest.h>
#include <tbb/global_control.h>

#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <random>
#include <sstream>
#include <unistd.h>

#include "cli.h"
#include "core/error.h"
#include "csv.h"
#include "core/mesh.h"
#include "metrics/embree_render.h"
#include "voxelise/closest_packet.h"
#include "voxelise/polyhedra.h"
#include "voxelise/voxelise.h"
#include "voxelise/vox_test_util.h"

using namespace voxlab;

// What this file takes from the metrics (voxlab::metrics).
using voxlab::metrics::EmbreeScene;
using namespace voxlab::voxelise;

namespace {

/// The soccer ball with a hole, a non-manifold fin, a collinear triangle, a repeated-vertex
/// triangle, a point triangle and a duplicate (as BrokenMeshesWindingStaysExactParityFails).
Mesh brokenMesh() {
  Mesh m = polyhedron("truncated_icosahedron", 1.0, {0.011, -0.007, 0.019});
  m.triangles.erase(m.triangles.begin() + 3 * 50, m.triangles.begin() + 3 * 52);
  const uint32_t a = m.triangles[0], b = m.triangles[1];
  const uint32_t fin = uint32_t(m.numVertices());
  m.addVertex((m.vertex(a) + m.vertex(b)) * 0.5 * 1.4);
  m.addTriangle(a, b, fin);
  const uint32_t mid = uint32_t(m.numVertices());
  m.addVertex((m.vertex(a) + m.vertex(b)) * 0.5);
  m.addTriangle(a, mid, b);                                          // collinear
  m.addTriangle(a, a, b);                                            // repeated vertex
  m.addTriangle(fin, fin, fin);                                      // a point
  m.addTriangle(m.triangles[30], m.triangles[31], m.triangles[32]);  // duplicate
  // A detached degenerate segment away from the ball (nearest feature for some points).
  const uint32_t s0 = uint32_t(m.numVertices());
  m.addVertex(Vec3(1.6, 0.2, -0.3));
  m.addVertex(Vec3(1.9, 0.5, -0.1));
  m.addTriangle(s0, s0 + 1, s0 + 1);
  return m;
}

std::vector<std::pair<std::string, Mesh>> testMeshes() {
  std::vector<std::pair<std::string, Mesh>> ms;
  ms.emplace_back("dodecahedron", polyhedron("dodecahedron", 1.0, {0.1, 0.2, -0.05}));
  ms.emplace_back("broken", brokenMesh());
  const std::string bunny = std::string(VOXLAB_SHARED_DATA) + "/meshes/bunny_lowres.obj";
  if (std::filesystem::exists(bunny)) {
    Mesh b = readMesh(bunny);
    // open it: drop every 7th triangle
    Mesh h;
    h.positions = b.positions;
    for (size_t t = 0; t < b.numTriangles(); ++t)
      if (t % 7 != 3) h.addTriangle(b.triangles[3 * t], b.triangles[3 * t + 1], b.triangles[3 * t + 2]);
    ms.emplace_back("bunny_lowres_holed", std::move(h));
  }
  return ms;
}

}  // namespace

TEST(VoxClosestPacket, EqualsEmbreeOnClosedHoledAndDegenerateMeshes) {
  std::mt19937_64 g(11);
  for (const auto& [name, m] : testMeshes()) {
    const ClosestPacketBVH bvh(m, 4);
    EXPECT_GT(bvh.numCylinders(), 0u) << name;  // flat leaves: the cylinder bound is exercised
    const EmbreeScene scene(m);
    const auto [lo, hi] = m.bounds();
    const Vec3 ext = hi - lo;
    const double h = std::max({ext.x, ext.y, ext.z}) / 64;  // "a voxel" at 64^3
    std::uniform_real_distribution<double> u(-0.5, 1.5);
    size_t checked = 0;
    for (int packet = 0; packet < 60; ++packet) {
      const int n = 1 + packet % 64;
      double x[64], y[64], z[64], d[64];
      uint32_t t[64];
      // coherent packets (a brick) and scattered ones
      const Vec3 c(lo.x + ext.x * u(g), lo.y + ext.y * u(g), lo.z + ext.z * u(g));
      for (int l = 0; l < n; ++l) {
        Vec3 p = packet % 2 ? c + Vec3(l % 4, (l / 4) % 4, l / 16) * h
                            : Vec3(lo.x + ext.x * u(g), lo.y + ext.y * u(g), lo.z + ext.z * u(g));
        x[l] = p.x;
        y[l] = p.y;
        z[l] = p.z;
      }
      ClosestPacketBVH::Counters cnt;
      bvh.query(n, x, y, z, nullptr, nullptr, 0, d, t, cnt);
      EXPECT_GT(cnt.nodes, 0u);
      for (int l = 0; l < n; ++l) {
        const Vec3 p(x[l], y[l], z[l]);
        ASSERT_LT(t[l], m.numTriangles());
        EXPECT_NEAR(d[l], scene.closestDistance(p), 1e-5 * h) << name << " packet " << packet << " lane " << l;
        EXPECT_EQ(d[l], bvh.distance(t[l], p)) << name;  // the reported triangle attains it
        ++checked;
      }
    }
    EXPECT_GT(checked, 1000u);
  }
}

TEST(VoxClosestPacket, SameValueWhateverPacketSeedsBoundsAndKernel) {
  std::mt19937_64 g(5);
  for (const auto& [name, m] : testMeshes()) {
    const ClosestPacketBVH bvh(m, 4);
    const auto [lo, hi] = m.bounds();
    const Vec3 ext = hi - lo;
    std::uniform_real_distribution<double> u(-0.3, 1.3);
    double x[64], y[64], z[64], d[64], e[64], b[64];
    uint32_t t[64], t2[64];
    for (int l = 0; l < 64; ++l) {
      x[l] = lo.x + ext.x * u(g);
      y[l] = lo.y + ext.y * u(g);
      z[l] = lo.z + ext.z * u(g);
    }
    ClosestPacketBVH::Counters c;
    bvh.query(64, x, y, z, nullptr, nullptr, 0, d, t, c);
    // each point alone
    for (int l = 0; l < 64; ++l) {
      double dl = 0;
      uint32_t tl = 0;
      bvh.query(1, x + l, y + l, z + l, nullptr, nullptr, 0, &dl, &tl, c);
      EXPECT_EQ(dl, d[l]) << name << " " << l;
    }
    // seeds (arbitrary triangles), tight bounds, too-small bounds (searched again), generic kernel
    const uint32_t seeds[3] = {0, uint32_t(m.numTriangles() / 2), uint32_t(m.numTriangles() - 1)};
    for (int variant = 0; variant < 4; ++variant) {
      for (int l = 0; l < 64; ++l) b[l] = variant == 1 ? d[l] * (1 + 1e-9) : d[l] * 0.5;
      const auto kernel = variant == 3 ? ClosestPacketBVH::Kernel::Generic : ClosestPacketBVH::Kernel::Auto;
      bvh.query(64, x, y, z, variant == 1 || variant == 2 ? b : nullptr, variant == 0 ? seeds : nullptr, 3, e, t2, c,
                kernel);
      for (int l = 0; l < 64; ++l) EXPECT_EQ(e[l], d[l]) << name << " variant " << variant << " lane " << l;
    }
    if (std::string(ClosestPacketBVH::kernelName()) == "avx2") {
      bvh.query(64, x, y, z, nullptr, nullptr, 0, e, t2, c, ClosestPacketBVH::Kernel::Avx2);
      for (int l = 0; l < 64; ++l) EXPECT_EQ(e[l], d[l]) << name;
    }
    // the pair distance is the same in every lane
    for (int l = 0; l < 64; ++l) {
      const Vec3 p(x[l], y[l], z[l]);
      EXPECT_EQ(bvh.distance(t[l], p), d[l]);
    }
  }
}

TEST(VoxClosestPacket, LeafSizesAndTreeShape) {
  const Mesh m = brokenMesh();
  for (int leaf : {1, 2, 4, 8, 16}) {
    const ClosestPacketBVH bvh(m, leaf);
    EXPECT_EQ(bvh.numTriangles(), m.numTriangles());
    EXPECT_GE(bvh.numNodes(), 2 * ((m.numTriangles() + size_t(leaf) - 1) / size_t(leaf)) - 1);
    EXPECT_LT(bvh.depth(), 64);
    const Vec3 p(0.3, 2.0, -0.4);
    EXPECT_NEAR(bvh.closestDistance(p), EmbreeScene(m).closestDistance(p), 1e-9);
  }
  const Mesh empty;
  EXPECT_THROW({ const ClosestPacketBVH b(empty); }, InputError);
  const ClosestPacketBVH bvh(m);
  const double x = 0, y = 0, z = 3;
  double d = 0;
  uint32_t t = 0;
  ClosestPacketBVH::Counters c;
  const uint32_t bad = uint32_t(m.numTriangles());
  EXPECT_THROW(bvh.query(1, &x, &y, &z, nullptr, &bad, 1, &d, &t, c), InputError);
  EXPECT_THROW(bvh.query(65, &x, &y, &z, nullptr, nullptr, 0, &d, &t, c), InputError);
}

TEST(VoxVoxelise, DenseFarFieldExactOnABrokenMeshAndThreadIndependent) {
  const Mesh m = brokenMesh();
  VoxeliseOptions o;
  cubicGridForMesh(m, 30, 3, o);
  o.dims = {30, 27, 25};  // bricks cut by the grid edge
  o.band = BandMode::Dense;
  o.method = DistanceMethod::Exact;
  o.candidates = Candidates::Binned;
  const VoxeliseResult r1 = testutil::voxeliseWithThreads(m, o, 1);
  const VoxeliseResult r2 = testutil::voxeliseWithThreads(m, o, 2);
  EXPECT_EQ(std::memcmp(r1.sdf.data(), r2.sdf.data(), r1.sdf.bytes()), 0);
  EXPECT_EQ(r1.stats.far_queries, r2.stats.far_queries);
  EXPECT_EQ(r1.stats.far_nodes, r2.stats.far_nodes);
  EXPECT_EQ(r1.stats.far_distances, r2.stats.far_distances);
  EXPECT_EQ(r1.stats.far_pair_tests, r2.stats.far_pair_tests);
  const VoxeliseStats& s = r1.stats;
  EXPECT_EQ(s.far_queries + s.band_voxels + s.on_voxels, uint64_t(30 * 27 * 25));
  EXPECT_GT(s.far_nodes, s.far_queries / 64);
  EXPECT_GE(s.far_distances, s.far_queries);  // at least the nearest triangle of each
  EXPECT_GE(s.far_pair_tests, s.far_distances);
  // far field: a small multiple of the voxels, far below all pairs
  EXPECT_LT(s.far_distances, s.far_queries * m.numTriangles() / 2);
  const EmbreeScene scene(m);
  for (int64_t k = 0; k < 25; ++k)
    for (int64_t j = 0; j < 27; ++j)
      for (int64_t i = 0; i < 30; ++i)
        EXPECT_NEAR(std::fabs(r1.sdf.at(i, j, k)),
                    scene.closestDistance(r1.sdf.indexToWorld(Vec3(double(i), double(j), double(k)))),
                    1e-5 * o.spacing.x);
}

TEST(VoxVoxelise, DenseStageReportsFarCountersExactDistancesAndSigns) {
  // vox.distance band: dense through the driver, as a config would: the far-field counters in
  // summary.csv, the signs of every voxel and the band distances checked by metric.sdf_vs_mesh.
  const std::filesystem::path dir =
      std::filesystem::temp_directory_path() / ("voxlab_dense_" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  const std::string cfg = (dir / "dense.yaml").string();
  std::ofstream(cfg) << R"(experiment: test/dense
datasets:
  soccerball: {stage: source.polyhedron, params: {shape: truncated_icosahedron}}
steps:
  - {stage: vox.distance, label: vox, inputs: {mesh: dataset}, params: {resolution: 28, band: dense, distance: exact, triangles: binned}}
  - {stage: metric.sdf_vs_mesh, label: err, inputs: {volume: vox.volume, band: vox.band, mesh: dataset}, params: {sample_stride: 1}}
repeats: 1
outputs: {meshes: false, images: false}
)";
  std::vector<std::string> args = {"voxlab", "run", cfg, "--no-progress", "--out", (dir / "out").string()};
  std::vector<char*> argv;
  for (auto& a : args) argv.push_back(a.data());
  std::ostringstream o, e;
  ASSERT_EQ(voxlab::driver::cliMain(int(argv.size()), argv.data(), o, e), 0) << e.str();
  const voxlab::driver::CsvTable t = voxlab::driver::readCsv((dir / "out" / "summary.csv").string());
  ASSERT_EQ(t.rows.size(), 1u);
  ASSERT_EQ(t.cell(0, "status"), "ok") << t.cell(0, "message");
  auto num = [&](const std::string& c) { return std::stod(t.cell(0, c)); };
  EXPECT_EQ(num("vox.far_queries") + num("vox.band_voxels") + num("vox.on_voxels"), 28.0 * 28 * 28);
  EXPECT_GT(num("vox.far_nodes"), num("vox.far_queries") / 64);
  EXPECT_GE(num("vox.far_pair_tests"), num("vox.far_distances"));
  EXPECT_GE(num("vox.far_distances"), num("vox.far_queries"));
  EXPECT_EQ(num("err.sign_errors"), 0);
  EXPECT_EQ(num("err.sign_voxels"), 28.0 * 28 * 28 - num("vox.on_voxels"));
  EXPECT_LT(num("err.max_abs_error_voxels"), 1e-5);
  std::filesystem::remove_all(dir);
}
