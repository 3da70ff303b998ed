// Mesh voxelisation (engine/voxelise): the three point–triangle distances, the polyhedra of
// Table 5.1, the winding-number cap identity, distances against Embree in the band, the narrow
// band against the naive baseline, determinism over thread counts, stability on broken meshes
// (holes, non-manifold edges, degenerate and duplicate triangles, empty) and the VDB round trip.
#include <gtest/gtest.h>
#include <tbb/global_control.h>

#include <cmath>
#include <cstring>
#include <filesystem>
#include <iostream>
#include <random>
#include <unistd.h>

#include "core/error.h"
#include "io/vdb_io.h"
#include "metrics/embree_render.h"
#include "voxelise/polyhedra.h"
#include "voxelise/triangle_distance.h"
#include "voxelise/vdb_levelset.h"
#include "voxelise/voxelise.h"
#include "voxelise/vox_test_util.h"
#include "voxelise/winding.h"

using namespace voxlab;

// What this file takes from the metrics (voxlab::metrics).
using voxlab::metrics::EmbreeScene;
using namespace voxlab::voxelise;

namespace {

Vec3 randVec(std::mt19937_64& g, double s) {
  std::uniform_real_distribution<double> u(-s, s);
  return {u(g), u(g), u(g)};
}

/// Signed volume (positive for outward orientation).
double signedVolume(const Mesh& m) {
  double v = 0;
  for (size_t t = 0; t < m.numTriangles(); ++t)
    v += dot(m.vertex(m.triangles[3 * t]), cross(m.vertex(m.triangles[3 * t + 1]), m.vertex(m.triangles[3 * t + 2]))) /
         6;
  return v;
}

VoxeliseOptions gridFor(const Mesh& m, int64_t n) {
  VoxeliseOptions o;
  cubicGridForMesh(m, n, 3, o);
  return o;
}

}  // namespace

TEST(VoxDistance, ThesisMethodsEqualTheExactClosestPoint) {
  std::mt19937_64 g(7);
  int cases = 0;
  for (int t = 0; t < 400; ++t) {
    Vec3 a = randVec(g, 1), b = randVec(g, 1), c = randVec(g, 1);
    if (t % 4 == 1) c = a + (b - a) * 0.5 + randVec(g, 0.02);  // slivers / obtuse
    const PreparedTriangle T = PreparedTriangle::make(a, b, c);
    for (int q = 0; q < 50; ++q) {
      Vec3 p = randVec(g, 2);
      if (q % 10 == 0) p = a + (b - a) * 0.3 + T.plane_n * 0.1;  // above an edge region
      const double e = distanceExact(T, p);
      EXPECT_NEAR(distance3D(T, p), e, 1e-9 * (1 + e)) << t << " " << q;
      EXPECT_NEAR(distance2D(T, p), e, 1e-9 * (1 + e)) << t << " " << q;
      ++cases;
    }
  }
  EXPECT_EQ(cases, 20000);
  // The regions by hand: inside (plane distance), edge, vertex.
  const PreparedTriangle T = PreparedTriangle::make({0, 0, 0}, {1, 0, 0}, {0, 1, 0});
  for (auto m : {DistanceMethod::ThreeD, DistanceMethod::TwoD, DistanceMethod::Exact}) {
    EXPECT_NEAR(triangleDistance(m, T, {0.2, 0.2, 0.5}), 0.5, 1e-12);
    EXPECT_NEAR(triangleDistance(m, T, {0.5, -1, 0}), 1.0, 1e-12);
    EXPECT_NEAR(triangleDistance(m, T, {-3, -4, 0}), 5.0, 1e-12);
    EXPECT_NEAR(triangleDistance(m, T, {1, 1, 0}), std::sqrt(0.5), 1e-12);
  }
  // Degenerate triangles: distance to the segment.
  const PreparedTriangle D = PreparedTriangle::make({0, 0, 0}, {1, 0, 0}, {2, 0, 0});
  EXPECT_TRUE(D.degenerate);
  EXPECT_NEAR(distance2D(D, {1, 1, 0}), 1.0, 1e-12);
  EXPECT_NEAR(distance3D(D, {3, 0, 0}), 1.0, 1e-12);
}

TEST(VoxPolyhedra, TriangleCountsOfTable51AndClosedOutward) {
  EXPECT_EQ(polyhedron("octahedron").numTriangles(), 8u);
  EXPECT_EQ(polyhedron("dodecahedron").numTriangles(), 36u);
  EXPECT_EQ(polyhedron("truncated_icosahedron").numTriangles(), 116u);
  EXPECT_EQ(polyhedron("truncated_icosahedron").numVertices(), 60u);
  EXPECT_EQ(polyhedron("icosahedron").numTriangles(), 20u);
  EXPECT_EQ(polyhedron("cube").numTriangles(), 12u);
  for (const auto& n : polyhedronNames()) {
    const Mesh m = polyhedron(n, 2.0);
    EXPECT_EQ(makeBoundaryCaps(m).boundary_edges, 0u) << n;
    EXPECT_GT(signedVolume(m), 0) << n;
    for (size_t v = 0; v < m.numVertices(); ++v) EXPECT_NEAR(length(m.vertex(v)), 2.0, 1e-6) << n;
  }
  EXPECT_THROW(polyhedron("rhombicuboctahedron"), InputError);
}

TEST(VoxWinding, CapsCloseTheChainAndGiveTheExactWindingNumber) {
  Mesh m = polyhedron("truncated_icosahedron");
  // Two holes: drop two far-apart triangles; flip one triangle's orientation too.
  m.triangles.erase(m.triangles.begin() + 3 * 10, m.triangles.begin() + 3 * 11);
  m.triangles.erase(m.triangles.begin() + 3 * 80, m.triangles.begin() + 3 * 81);
  std::swap(m.triangles[3 * 40 + 1], m.triangles[3 * 40 + 2]);
  const BoundaryCaps caps = makeBoundaryCaps(m);
  EXPECT_GT(caps.boundary_edges, 0u);
  const Mesh closed = closeWithCaps(m, caps);
  EXPECT_EQ(makeBoundaryCaps(closed).boundary_edges, 0u);
  std::mt19937_64 g(3);
  for (int q = 0; q < 300; ++q) {
    const Vec3 p = randVec(g, 1.3);
    const double wc = windingNumberBrute(closed, p);
    EXPECT_NEAR(wc, std::round(wc), 1e-6);  // closed chain: integer
    EXPECT_NEAR(windingNumberBrute(m, p), wc - caps.winding(p), 1e-9);
    if (caps.bound(p) < 0.5) EXPECT_LE(std::fabs(caps.winding(p)), caps.bound(p) + 1e-12);
  }
}

TEST(VoxVoxelise, BandDistancesEqualEmbreeForEveryMethod) {
  for (const char* shape : {"octahedron", "dodecahedron", "truncated_icosahedron"}) {
    const Mesh m = polyhedron(shape, 1.0, {0.013, -0.021, 0.007});
    EmbreeScene scene(m);
    for (auto method : {DistanceMethod::ThreeD, DistanceMethod::TwoD, DistanceMethod::Exact})
      for (auto cand : {Candidates::All, Candidates::Binned}) {
        VoxeliseOptions o = gridFor(m, 28);
        o.method = method;
        o.candidates = cand;
        const VoxeliseResult r = voxeliseMesh(m, o);
        const double h = o.spacing.x;
        double maxe = 0;
        size_t n = 0;
        for (int64_t k = 0; k < 28; ++k)
          for (int64_t j = 0; j < 28; ++j)
            for (int64_t i = 0; i < 28; ++i) {
              if (!r.band.at(i, j, k)) continue;
              const double truth = scene.closestDistance(r.sdf.indexToWorld(Vec3(double(i), double(j), double(k))));
              maxe = std::max(maxe, std::fabs(std::fabs(r.sdf.at(i, j, k)) - truth) / h);
              ++n;
            }
        EXPECT_GT(n, 1000u) << shape;
        EXPECT_LT(maxe, 1e-5) << shape << " method " << int(method) << " cand " << int(cand);
        EXPECT_EQ(r.stats.fallback_voxels, 0u);
      }
  }
}

TEST(VoxVoxelise, NarrowBandMatchesNaiveWithAnOrderOfMagnitudeFewerDistances) {
  const Mesh m = polyhedron("dodecahedron");
  VoxeliseOptions naive = gridFor(m, 32);
  naive.band = BandMode::All;
  naive.cull = false;
  naive.method = DistanceMethod::ThreeD;
  VoxeliseOptions fast = gridFor(m, 32);
  fast.method = DistanceMethod::TwoD;
  const VoxeliseResult a = voxeliseMesh(m, naive), b = voxeliseMesh(m, fast);
  EXPECT_EQ(a.stats.distance_computations, 32u * 32u * 32u * 36u);  // N X Y Z (§5.5)
  EXPECT_LT(b.stats.distance_computations * 3, a.stats.distance_computations)
      << b.stats.band_voxels << " band, " << b.stats.fallback_voxels << " fallback";
  EXPECT_LT(b.stats.closest_part_computations * 10, a.stats.distance_computations);
  for (size_t v = 0; v < a.sdf.size(); ++v) {
    if (!b.band.data()[v]) {
      EXPECT_EQ(std::signbit(a.sdf.data()[v]), std::signbit(b.sdf.data()[v]));
      continue;
    }
    EXPECT_NEAR(a.sdf.data()[v], b.sdf.data()[v], 1e-6);
  }
}

TEST(VoxVoxelise, ParityAndWindingAgreeOnClosedMeshesAndStatesMatchBruteForce) {
  const Mesh m = polyhedron("truncated_icosahedron", 1.0, {0.01, 0.02, -0.015});
  VoxeliseOptions o = gridFor(m, 24);
  o.sign = SignRule::Parity;
  const VoxeliseResult p = voxeliseMesh(m, o);
  o.sign = SignRule::Winding;
  const VoxeliseResult w = voxeliseMesh(m, o);
  EXPECT_EQ(std::memcmp(p.state.data(), w.state.data(), p.state.size()), 0);
  for (int64_t k = 0; k < 24; ++k)
    for (int64_t j = 0; j < 24; ++j)
      for (int64_t i = 0; i < 24; ++i) {
        const double gw = windingNumberBrute(m, w.sdf.indexToWorld(Vec3(double(i), double(j), double(k))));
        EXPECT_EQ(w.state.at(i, j, k) == 2, gw >= 0.5) << i << " " << j << " " << k;
      }
  EXPECT_GT(w.stats.inside_voxels, 1000u);
}

TEST(VoxVoxelise, GridAlignedFacesAreScanConvertedWatertight) {
  // A cube whose faces and edges lie exactly on voxel rows: the tie rules must count each
  // crossing exactly once (no leaks along shared edges or through vertices).
  Mesh m = polyhedron("cube", std::sqrt(3.0) * 4.0);  // half side 4
  VoxeliseOptions o;
  o.dims = {16, 16, 16};
  o.spacing = {1, 1, 1};
  o.origin = {-7.5, -8, -8};  // y and z rows hit the faces' edges exactly
  for (auto s : {SignRule::Parity, SignRule::Winding}) {
    o.sign = s;
    const VoxeliseResult r = voxeliseMesh(m, o);
    for (int64_t k = 0; k < 16; ++k)
      for (int64_t j = 0; j < 16; ++j)
        for (int64_t i = 0; i < 16; ++i) {
          const Vec3 p = r.sdf.indexToWorld(Vec3(double(i), double(j), double(k)));
          const bool in = std::fabs(p.x) < 4 && std::fabs(p.y) < 4 && std::fabs(p.z) < 4;
          const bool on_plane = std::fabs(p.y) <= 4 && std::fabs(p.z) <= 4 && std::fabs(p.x) < 4 &&
                                (std::fabs(p.y) == 4 || std::fabs(p.z) == 4);
          if (on_plane) continue;  // on a face: either side is right
          EXPECT_EQ(r.state.at(i, j, k) == 2, in) << int(s) << ": " << p;
        }
  }
}

TEST(VoxVoxelise, DeterministicForAnyThreadCount) {
  const Mesh m = polyhedron("truncated_icosahedron");
  VoxeliseOptions o = gridFor(m, 40);
  o.candidates = Candidates::Binned;
  const VoxeliseResult r1 = testutil::voxeliseWithThreads(m, o, 1);
  const VoxeliseResult r2 = testutil::voxeliseWithThreads(m, o, 4);
  EXPECT_EQ(std::memcmp(r1.sdf.data(), r2.sdf.data(), r1.sdf.bytes()), 0);
  EXPECT_EQ(r1.stats.distance_computations, r2.stats.distance_computations);
  EXPECT_EQ(r1.stats.closest_part_computations, r2.stats.closest_part_computations);
  EXPECT_EQ(r1.stats.band_voxels, r2.stats.band_voxels);
}

TEST(VoxVoxelise, EmptyMeshIsAClearError) {
  Mesh m;
  VoxeliseOptions o;
  try {
    voxeliseMesh(m, o);
    FAIL() << "no exception";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("no triangles"), std::string::npos) << e.what();
  }
  EXPECT_THROW(cubicGridForMesh(m, 32, 3, o), InputError);
}

TEST(VoxVoxelise, BrokenMeshesWindingStaysExactParityFails) {
  // The soccer ball with a hole (two triangles gone), a non-manifold fin, a degenerate
  // (collinear) triangle, a triangle with a repeated vertex and a duplicated triangle.
  Mesh m = polyhedron("truncated_icosahedron", 1.0, {0.011, -0.007, 0.019});
  m.triangles.erase(m.triangles.begin() + 3 * 50, m.triangles.begin() + 3 * 52);
  const uint32_t a = m.triangles[0], b = m.triangles[1];
  const uint32_t fin = uint32_t(m.numVertices());
  m.addVertex((m.vertex(a) + m.vertex(b)) * 0.5 * 1.4);
  m.addTriangle(a, b, fin);  // third triangle on edge ab: non-manifold
  const uint32_t mid = uint32_t(m.numVertices());
  m.addVertex((m.vertex(a) + m.vertex(b)) * 0.5);
  m.addTriangle(a, mid, b);                                          // collinear: zero area
  m.addTriangle(a, a, b);                                            // repeated vertex
  m.addTriangle(m.triangles[30], m.triangles[31], m.triangles[32]);  // duplicate
  VoxeliseOptions o = gridFor(m, 26);
  o.method = DistanceMethod::Exact;
  const VoxeliseResult w = voxeliseMesh(m, o);
  EXPECT_GE(w.stats.degenerate_triangles, 1u);  // the repeated vertex (the collinear one is float-rounded)
  EXPECT_GT(w.stats.boundary_edges, 0u);
  size_t errors = 0, checked = 0;
  for (int64_t k = 0; k < 26; ++k)
    for (int64_t j = 0; j < 26; ++j)
      for (int64_t i = 0; i < 26; ++i) {
        const double gw = windingNumberBrute(m, w.sdf.indexToWorld(Vec3(double(i), double(j), double(k))));
        if (std::fabs(std::fabs(gw) - 0.5) < 1e-9 || w.state.at(i, j, k) == 1) continue;
        ++checked;
        errors += (w.state.at(i, j, k) == 2) != (std::fabs(gw) >= 0.5);
      }
  EXPECT_EQ(errors, 0u) << "of " << checked;
  // Distances stay exact (degenerate triangles measured as segments).
  EmbreeScene scene(m);
  for (size_t v = 0; v < w.sdf.size(); v += 7)
    if (w.band.data()[v]) {
      const int64_t i = int64_t(v % 26), j = int64_t(v / 26 % 26), k = int64_t(v / 676);
      EXPECT_NEAR(std::fabs(w.sdf.data()[v]),
                  scene.closestDistance(w.sdf.indexToWorld(Vec3(double(i), double(j), double(k)))), 1e-5 * o.spacing.x);
    }
  // Parity on the holed mesh: rows through the hole flip the sign of everything behind it.
  o.sign = SignRule::Parity;
  const VoxeliseResult p = voxeliseMesh(m, o);
  size_t perr = 0;
  for (size_t v = 0; v < p.state.size(); ++v) perr += p.state.data()[v] != w.state.data()[v];
  EXPECT_GT(perr, 0u);
}

TEST(VoxVoxelise, InsideNegativeFlipsTheSignAndFarValuesHoldTheSign) {
  const Mesh m = polyhedron("octahedron");
  VoxeliseOptions o = gridFor(m, 24);
  const VoxeliseResult pos = voxeliseMesh(m, o);
  o.inside_positive = false;
  const VoxeliseResult neg = voxeliseMesh(m, o);
  for (size_t v = 0; v < pos.sdf.size(); ++v) EXPECT_EQ(pos.sdf.data()[v], -neg.sdf.data()[v]);
  const float far = float(3 * o.spacing.x);
  EXPECT_EQ(pos.sdf.at(0, 0, 0), -far);
  EXPECT_EQ(pos.sdf.at(12, 12, 12), far);  // centre: inside, outside the band
}

TEST(VoxVdb, NarrowBandLevelSetRoundTripIsExact) {
  const Mesh m = polyhedron("dodecahedron", 1.0, {0.3, -0.2, 0.1});
  VoxeliseOptions o = gridFor(m, 30);
  const VoxeliseResult r = voxeliseMesh(m, o);
  const std::filesystem::path dir =
      std::filesystem::temp_directory_path() / ("voxlab_vox_" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  const std::string path = (dir / "dodeca.vdb").string();
  const float bg = float(3 * o.spacing.x);
  const int64_t active = writeLevelSetVdb(r.sdf, r.band, true, bg, path);
  EXPECT_EQ(uint64_t(active), r.stats.band_voxels + r.stats.on_voxels);
  const auto grids = io::listVdbGrids(path);
  ASSERT_EQ(grids.size(), 1u);
  EXPECT_EQ(grids[0].name, "sdf");
  const Volume<float> back = io::readVdb(path, "sdf");
  // The dense read covers the active box; locate it in our grid.
  const Vec3 off = cdiv(back.origin() - r.sdf.origin(), r.sdf.spacing());
  const int64_t ox = std::llround(off.x), oy = std::llround(off.y), oz = std::llround(off.z);
  EXPECT_NEAR(off.x, double(ox), 1e-6);
  size_t compared = 0;
  for (int64_t k = 0; k < back.nz(); ++k)
    for (int64_t j = 0; j < back.ny(); ++j)
      for (int64_t i = 0; i < back.nx(); ++i) {
        const int64_t a = i + ox, b = j + oy, c = k + oz;
        if (r.band.at(a, b, c)) {
          EXPECT_EQ(back.at(i, j, k), -r.sdf.at(a, b, c));  // OpenVDB: inside negative
          ++compared;
        } else {
          EXPECT_EQ(std::fabs(back.at(i, j, k)), bg);  // signed flood fill of the background
          EXPECT_EQ(back.at(i, j, k) < 0, r.sdf.at(a, b, c) > 0);
        }
      }
  EXPECT_EQ(compared, r.stats.band_voxels + r.stats.on_voxels);
  std::filesystem::remove_all(dir);
}

TEST(VoxVoxelise, DenseModeIsExactEverywhere) {
  const Mesh m = polyhedron("dodecahedron");
  VoxeliseOptions o = gridFor(m, 20);
  o.band = BandMode::Dense;
  o.method = DistanceMethod::Exact;
  const VoxeliseResult r = voxeliseMesh(m, o);
  EXPECT_EQ(r.stats.far_queries + r.stats.band_voxels + r.stats.on_voxels, 8000u);
  EmbreeScene scene(m);
  for (int64_t k = 0; k < 20; ++k)
    for (int64_t j = 0; j < 20; ++j)
      for (int64_t i = 0; i < 20; ++i)
        EXPECT_NEAR(std::fabs(r.sdf.at(i, j, k)),
                    scene.closestDistance(r.sdf.indexToWorld(Vec3(double(i), double(j), double(k)))),
                    1e-5 * o.spacing.x);
}

TEST(VoxWinding, RowWalkGivesTheSameSignsWithFewerEvaluations) {
  // A sphere-like mesh with a large hole and a small one.
  Mesh m = polyhedron("truncated_icosahedron", 1.0, {0.011, -0.007, 0.019});
  m.triangles.erase(m.triangles.begin() + 3 * 50, m.triangles.begin() + 3 * 58);
  m.triangles.erase(m.triangles.begin() + 3 * 10, m.triangles.begin() + 3 * 11);
  testutil::expectWalkChangesNothing(m, gridFor(m, 48));
  const std::string bunny = std::string(VOXLAB_SHARED_DATA) + "/meshes/bunny.ply";
  if (!std::filesystem::is_regular_file(bunny)) GTEST_SKIP() << "bunny.ply not found: " << bunny;
  const Mesh b = readMesh(bunny);
  testutil::expectWalkChangesNothing(b, gridFor(b, std::getenv("WALKN") ? std::atoi(std::getenv("WALKN")) : 96));
}

TEST(VoxVoxelise, BandIsExactlyEquation54IncludingGridBorders) {
  // eq. 5.4 by brute force on the state field: full = the 27 neighbours share one non-zero state
  // (outside the grid: exterior); a voxel needs its distance unless it is on the surface or it
  // and its 6 neighbours are full (outside the grid: full). Once with the grid around the mesh,
  // once with a grid that cuts through it (interior rows reach the grid's faces).
  const Mesh m = polyhedron("dodecahedron", 1.0, {0.013, 0.004, -0.009});
  for (int cut = 0; cut < 2; ++cut) {
    SCOPED_TRACE(cut ? "grid cuts the mesh" : "grid around the mesh");
    VoxeliseOptions o = gridFor(m, 23);
    o.method = DistanceMethod::Exact;
    o.candidates = Candidates::Binned;
    if (cut) {
      o.dims = {17, 19, 15};
      o.origin = o.origin + o.spacing * 5.0;
    }
    const VoxeliseResult r = voxeliseMesh(m, o);
    const int64_t nx = o.dims[0], ny = o.dims[1], nz = o.dims[2];
    auto st = [&](int64_t i, int64_t j, int64_t k) {
      return i < 0 || j < 0 || k < 0 || i >= nx || j >= ny || k >= nz ? -1 : int(r.state.at(i, j, k)) - 1;
    };
    auto full = [&](int64_t i, int64_t j, int64_t k) {
      if (i < 0 || j < 0 || k < 0 || i >= nx || j >= ny || k >= nz) return true;
      const int s = st(i, j, k);
      if (s == 0) return false;
      for (int dk = -1; dk <= 1; ++dk)
        for (int dj = -1; dj <= 1; ++dj)
          for (int di = -1; di <= 1; ++di)
            if (st(i + di, j + dj, k + dk) != s) return false;
      return true;
    };
    size_t interior_at_border = 0, mismatches = 0;
    for (int64_t k = 0; k < nz; ++k)
      for (int64_t j = 0; j < ny; ++j)
        for (int64_t i = 0; i < nx; ++i) {
          const int s = st(i, j, k);
          const bool all = full(i, j, k) && full(i - 1, j, k) && full(i + 1, j, k) && full(i, j - 1, k) &&
                           full(i, j + 1, k) && full(i, j, k - 1) && full(i, j, k + 1);
          const bool in_band = s == 0 || !all;
          mismatches += in_band != (r.band.at(i, j, k) != 0);
          interior_at_border += s == 1 && (i == 0 || i == nx - 1);
        }
    EXPECT_EQ(mismatches, 0u);
    if (cut) EXPECT_GT(interior_at_border, 0u);
  }
}
