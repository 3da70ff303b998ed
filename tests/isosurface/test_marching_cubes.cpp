// Marching cubes on random binary volumes, analytic sphere and torus, border-touching shapes,
// threshold-equal integer data and non-unit spacing.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <functional>
#include <random>
#include <set>

#include "core/error.h"
#include "isosurface/marching_cubes.h"
#include "iso_test_util.h"
#include "metrics/mesh_topology.h"

using namespace voxlab;

// What this file takes from the metrics (voxlab::metrics).
using voxlab::metrics::meshTopology;
using voxlab::metrics::TopologyReport;
using namespace voxlab::isosurface;
using voxlab::isotest::makeVolume;
using voxlab::isotest::signedVolume;
using voxlab::isotest::transverseEdges;

namespace {

void expectClosedOriented(const Mesh& m, const char* what) {
  const TopologyReport r = meshTopology(m);
  EXPECT_TRUE(r.watertight) << what << ": boundary " << r.boundary_edges << " nonmanifold " << r.nonmanifold_edges;
  EXPECT_TRUE(r.manifold) << what << ": nonmanifold vertices " << r.nonmanifold_vertices;
  EXPECT_TRUE(r.oriented) << what << ": inconsistent " << r.inconsistent_edges;
  EXPECT_EQ(r.degenerate_triangles, 0u) << what;
  EXPECT_EQ(r.duplicate_triangles, 0u) << what;
  EXPECT_EQ(r.vertices, m.numVertices()) << what << ": unreferenced vertices";
}

constexpr double kR = 20;
const Vec3 kCentre(31.7, 32.2, 31.4);  // off the grid symmetry, so no sample is exactly on tau

double sphere(const Vec3& p) { return kR - length(p - kCentre); }

}  // namespace

TEST(MarchingCubes, SingleInsideVoxelIsAnOctahedron) {
  Volume<uint8_t> v(3, 3, 3);
  v.at(1, 1, 1) = 200;
  McStats st;
  const Mesh m = marchingCubes(v, 100, McOptions{}, &st);
  EXPECT_EQ(st.cells_visited, 8u);
  EXPECT_EQ(st.transverse_cells, 8u);
  EXPECT_EQ(st.triangles, 8u);
  EXPECT_EQ(st.vertices, 6u);
  expectClosedOriented(m, "octahedron");
  EXPECT_EQ(meshTopology(m).euler, 2);
  EXPECT_GT(signedVolume(m), 0);
  for (size_t i = 0; i < m.numVertices(); ++i)  // normals point away from the voxel
    EXPECT_GT(dot(m.normal(i), normalize(m.vertex(i) - Vec3(1, 1, 1))), 0.99);
}

TEST(MarchingCubes, RandomBinaryVolumesAreWatertightWithShell) {
  std::mt19937 rng(12345);
  int nonempty = 0;
  for (int n : {3, 4}) {
    for (int trial = 0; trial < 1500; ++trial) {
      // Values {0, 1, 2} with tau = 1: a third of the samples lie exactly on the threshold
      // (inside by eq. 2.5), pulling vertices onto grid points.
      const bool on_tau = trial % 2 == 1;
      Volume<uint8_t> v(n, n, n);
      std::uniform_int_distribution<int> d(0, on_tau ? 2 : 1);
      std::bernoulli_distribution sparse(trial % 3 == 0 ? 0.2 : 0.5);
      for (auto& x : v.values()) x = uint8_t(on_tau ? d(rng) : (sparse(rng) ? 1 : 0));
      const double tau = on_tau ? 1.0 : 0.5;
      McOptions opt;
      opt.shell = true;
      McStats st;
      const Mesh m = marchingCubes(v, tau, opt, &st);
      ASSERT_EQ(st.cells_visited, uint64_t((n + 1) * (n + 1) * (n + 1)));
      EXPECT_EQ(st.vertices, transverseEdges(v, tau, true));  // one vertex per transverse edge
      EXPECT_EQ(st.triangles, m.numTriangles());
      if (m.empty()) continue;
      ++nonempty;
      const TopologyReport r = meshTopology(m);
      ASSERT_EQ(r.boundary_edges, 0u) << "n " << n << " trial " << trial;
      ASSERT_EQ(r.nonmanifold_edges, 0u) << "n " << n << " trial " << trial;
      ASSERT_EQ(r.inconsistent_edges, 0u) << "n " << n << " trial " << trial;
      ASSERT_EQ(r.nonmanifold_vertices, 0u) << "n " << n << " trial " << trial;
      ASSERT_EQ(r.duplicate_triangles, 0u);
      ASSERT_EQ(r.euler % 2, 0) << "closed orientable surfaces have even Euler characteristic";
      if (!on_tau) { ASSERT_GT(signedVolume(m), 0) << "n " << n << " trial " << trial; }
    }
  }
  EXPECT_GT(nonempty, 2900);
}

TEST(MarchingCubes, AnalyticSphereIsAccurateAndClosed) {
  const auto v = makeVolume<float>(64, 64, 64, sphere);
  McStats st;
  const Mesh m = marchingCubes(v, 0.0, McOptions{}, &st);
  expectClosedOriented(m, "sphere");
  const TopologyReport r = meshTopology(m);
  EXPECT_EQ(r.components, 1u);
  EXPECT_EQ(r.euler, 2);
  EXPECT_EQ(st.cells_visited, 63u * 63u * 63u);
  EXPECT_EQ(st.vertices, transverseEdges(v, 0.0, false));
  // Linear interpolation of f = R - |p - c| along an edge misses the root by at most
  // ~ h^2 |f''| / (8 |f'|) <= 1 / (8 R) = 0.00625 voxels (f'' <= 1/|p - c| across the edge);
  // float positions and samples add ~1e-5. Measured: 0.00624 voxels (printed below).
  double max_err = 0, max_angle = 0;
  for (size_t i = 0; i < m.numVertices(); ++i) {
    const Vec3 d = m.vertex(i) - kCentre;
    max_err = std::max(max_err, std::abs(length(d) - kR));
    const Vec3 n = m.normal(i);
    EXPECT_GT(dot(n, d), 0) << "normal " << i << " points inward";
    EXPECT_NEAR(length(n), 1.0, 1e-5);
    max_angle = std::max(max_angle, std::acos(std::min(1.0, dot(n, normalize(d)))));
  }
  std::printf(
      "[ sphere   ] R=20 in 64^3: max |dist - R| = %.5f voxels, max gradient-normal error = %.3f deg, "
      "%zu vertices, %zu triangles\n",
      max_err, max_angle * 180 / M_PI, m.numVertices(), m.numTriangles());
  EXPECT_LT(max_err, 0.01);
  EXPECT_LT(max_angle * 180 / M_PI, 0.5);  // central differences of a smooth distance field (measured 0.034)
  const double vol = 4.0 / 3.0 * M_PI * kR * kR * kR;
  EXPECT_NEAR(signedVolume(m), vol, 0.01 * vol);
  // Mesh normals are outward as well.
  McOptions opt;
  opt.normals = McOptions::Normals::mesh;
  const Mesh mm = marchingCubes(v, 0.0, opt);
  ASSERT_EQ(mm.numVertices(), m.numVertices());
  for (size_t i = 0; i < mm.numVertices(); ++i) EXPECT_GT(dot(mm.normal(i), mm.vertex(i) - kCentre), 0);
}

TEST(MarchingCubes, TorusHasEulerZero) {
  const Vec3 c(32.3, 31.6, 32.1);
  const auto v = makeVolume<float>(64, 64, 64, [&](const Vec3& p) {
    const Vec3 d = p - c;
    const double q = std::sqrt(d.x * d.x + d.y * d.y) - 20.0;
    return 8.0 - std::sqrt(q * q + d.z * d.z);
  });
  const Mesh m = marchingCubes(v, 0.0, McOptions{});
  expectClosedOriented(m, "torus");
  const TopologyReport r = meshTopology(m);
  EXPECT_EQ(r.euler, 0);
  EXPECT_EQ(r.components, 1u);
  EXPECT_GT(signedVolume(m), 0);
}

TEST(MarchingCubes, ShellClosesSurfacesTouchingTheBorder) {
  const Vec3 c(6.3, 32.2, 31.4);  // the sphere leaves the volume through x = 0
  const auto v = makeVolume<float>(64, 64, 64, [&](const Vec3& p) { return kR - length(p - c); });
  const Mesh open = marchingCubes(v, 0.0, McOptions{});
  const TopologyReport ro = meshTopology(open);
  EXPECT_GT(ro.boundary_edges, 0u);
  EXPECT_EQ(ro.nonmanifold_edges, 0u);
  EXPECT_TRUE(ro.oriented);
  EXPECT_EQ(ro.euler, 1);  // a disc
  McOptions opt;
  opt.shell = true;
  McStats st;
  const Mesh closed = marchingCubes(v, 0.0, opt, &st);
  EXPECT_EQ(st.cells_visited, 65u * 65u * 65u);
  expectClosedOriented(closed, "clipped sphere with shell");
  const TopologyReport rc = meshTopology(closed);
  EXPECT_EQ(rc.euler, 2);
  EXPECT_EQ(rc.components, 1u);
  EXPECT_GT(signedVolume(closed), 0);
  // The cap lies on the border face x = 0 with the outward border normal.
  size_t cap = 0;
  for (size_t i = 0; i < closed.numVertices(); ++i) {
    EXPECT_GE(closed.vertex(i).x, 0.0);
    if (closed.vertex(i).x == 0.0 && closed.normal(i) == Vec3(-1, 0, 0)) ++cap;
  }
  EXPECT_GT(cap, 100u);

  // A volume entirely inside: nothing without the shell, a closed box with it.
  Volume<int16_t> full(5, 4, 3);
  std::fill(full.values().begin(), full.values().end(), int16_t(-7));
  EXPECT_TRUE(marchingCubes(full, -7.0, McOptions{}).empty());
  const Mesh box = marchingCubes(full, -7.0, opt);
  expectClosedOriented(box, "box");
  EXPECT_EQ(meshTopology(box).euler, 2);
  EXPECT_NEAR(signedVolume(box), 4.0 * 3.0 * 2.0, 1e-9);
  // Even with tau at the lowest representable value the shell stays outside.
  Volume<uint8_t> zeros(3, 3, 3);
  const Mesh zbox = marchingCubes(zeros, 0.0, opt);
  expectClosedOriented(zbox, "uint8 box at tau 0");
  EXPECT_NEAR(signedVolume(zbox), 8.0, 1e-9);
}

TEST(MarchingCubes, ThresholdEqualIntegerDataHasNoHolesOrDuplicates) {
  // Blocky uint8 data, 2x2x2 blocks of 0, 128 or 255, tau = 128: many samples are exactly
  // on the threshold (inside), so vertices snap onto grid points.
  std::mt19937 rng(7);
  std::uniform_int_distribution<int> pick(0, 2);
  const uint8_t levels[3] = {0, 128, 255};
  for (int trial = 0; trial < 20; ++trial) {
    Volume<uint8_t> v(16, 16, 16);
    std::vector<uint8_t> blocks(8 * 8 * 8);
    for (auto& b : blocks) b = levels[pick(rng)];
    for (int k = 0; k < 16; ++k)
      for (int j = 0; j < 16; ++j)
        for (int i = 0; i < 16; ++i) v.at(i, j, k) = blocks[size_t(((k / 2) * 8 + j / 2) * 8 + i / 2)];
    McOptions opt;
    opt.shell = true;
    McStats st;
    const Mesh m = marchingCubes(v, 128.0, opt, &st);
    const TopologyReport r = meshTopology(m);
    EXPECT_EQ(r.boundary_edges, 0u) << "trial " << trial;
    EXPECT_EQ(r.nonmanifold_edges, 0u) << "trial " << trial;
    EXPECT_EQ(r.inconsistent_edges, 0u) << "trial " << trial;
    EXPECT_EQ(r.duplicate_triangles, 0u) << "trial " << trial;
    EXPECT_EQ(r.degenerate_triangles, 0u) << "trial " << trial;
    EXPECT_EQ(st.vertices, transverseEdges(v, 128.0, true)) << "one vertex per transverse edge";
    // No two triangles with positive area cover the same three positions either.
    std::set<std::array<float, 9>> seen;
    size_t geometric_dups = 0;
    for (size_t t = 0; t < m.numTriangles(); ++t) {
      std::array<std::array<float, 3>, 3> p;
      for (int c = 0; c < 3; ++c)
        for (int d = 0; d < 3; ++d)
          p[size_t(c)][size_t(d)] = m.positions[3 * m.triangles[3 * t + size_t(c)] + size_t(d)];
      const Vec3 a(p[0][0], p[0][1], p[0][2]), b(p[1][0], p[1][1], p[1][2]), c(p[2][0], p[2][1], p[2][2]);
      if (length(cross(b - a, c - a)) == 0) continue;
      std::sort(p.begin(), p.end());
      std::array<float, 9> key;
      for (int c2 = 0; c2 < 9; ++c2) key[size_t(c2)] = p[size_t(c2 / 3)][size_t(c2 % 3)];
      if (!seen.insert(key).second) ++geometric_dups;
    }
    EXPECT_EQ(geometric_dups, 0u) << "trial " << trial;
  }
}

TEST(MarchingCubes, WorldCoordinatesHonourSpacingAndOrigin) {
  const Vec3 spacing(0.5, 2.0, 1.25), origin(10, -5, 3);
  auto f = [](const Vec3& ijk) { return 4.5 - length(ijk - Vec3(9.6, 5.3, 7.8)); };  // index-space sphere
  Volume<float> unit(20, 12, 16), scaled(20, 12, 16, spacing, origin);
  for (int64_t k = 0; k < 16; ++k)
    for (int64_t j = 0; j < 12; ++j)
      for (int64_t i = 0; i < 20; ++i)
        unit.at(i, j, k) = scaled.at(i, j, k) = float(f(Vec3(double(i), double(j), double(k))));
  const Mesh a = marchingCubes(unit, 0.0, McOptions{});
  const Mesh b = marchingCubes(scaled, 0.0, McOptions{});
  ASSERT_EQ(a.numVertices(), b.numVertices());
  ASSERT_EQ(a.triangles, b.triangles);
  for (size_t i = 0; i < a.numVertices(); ++i) {
    const Vec3 w = scaled.indexToWorld(a.vertex(i));
    EXPECT_NEAR(b.vertex(i).x, w.x, 1e-4);
    EXPECT_NEAR(b.vertex(i).y, w.y, 1e-4);
    EXPECT_NEAR(b.vertex(i).z, w.z, 1e-4);
    // Every vertex lies on a grid edge: at least two integer index coordinates.
    const Vec3 ijk = scaled.worldToIndex(b.vertex(i));
    int integral = 0;
    for (int d = 0; d < 3; ++d) integral += std::abs(ijk[d] - std::round(ijk[d])) < 1e-4;
    EXPECT_GE(integral, 2);
    // Gradient normals use the world gradient: outward from the world centre.
    EXPECT_GT(dot(b.normal(i), b.vertex(i) - scaled.indexToWorld({9.6, 5.3, 7.8})), 0);
  }
  EXPECT_GT(signedVolume(b), 0);
  EXPECT_NEAR(signedVolume(b), signedVolume(a) * spacing.x * spacing.y * spacing.z, 1e-3 * signedVolume(b));
  // A mirrored frame (negative spacing) keeps the triangles counter-clockwise from outside.
  Volume<float> mirrored = scaled;
  mirrored.setSpacing({-0.5, 2.0, 1.25});
  const Mesh c = marchingCubes(mirrored, 0.0, McOptions{});
  EXPECT_GT(signedVolume(c), 0);
  expectClosedOriented(c, "mirrored");
}

TEST(MarchingCubes, AllVoxelTypesAndAnyVolumeAgree) {
  auto f = [](const Vec3& p) { return 100.0 + 10.0 * (5.0 - length(p - Vec3(6.2, 5.7, 6.4))); };
  const auto vf = makeVolume<float>(13, 12, 14, [&](const Vec3& p) { return std::round(f(p)); });
  const auto v8 = makeVolume<uint8_t>(13, 12, 14, [&](const Vec3& p) { return std::round(f(p)); });
  const auto v16 = makeVolume<int16_t>(13, 12, 14, [&](const Vec3& p) { return std::round(f(p)); });
  const auto vu16 = makeVolume<uint16_t>(13, 12, 14, [&](const Vec3& p) { return std::round(f(p)); });
  const Mesh ref = marchingCubes(vf, 100.0, McOptions{});
  expectClosedOriented(ref, "float");
  for (const AnyVolume& any : {AnyVolume(v8), AnyVolume(v16), AnyVolume(vu16), AnyVolume(vf)}) {
    McStats st;
    const Mesh m = marchingCubes(any, 100.0, McOptions{}, &st);
    EXPECT_EQ(m.triangles, ref.triangles);
    EXPECT_EQ(m.positions, ref.positions);
    EXPECT_EQ(st.cells_visited, 12u * 11u * 13u);
    EXPECT_GT(st.transverse_cells, 0u);
  }
  EXPECT_THROW(marchingCubes(vf, std::nan(""), McOptions{}), InputError);
  // Degenerate grids: a single slice has no cells, but closes with the shell.
  Volume<float> slice(5, 5, 1);
  slice.at(2, 2, 0) = 1;
  EXPECT_TRUE(marchingCubes(slice, 0.5, McOptions{}).empty());
  McOptions opt;
  opt.shell = true;
  expectClosedOriented(marchingCubes(slice, 0.5, opt), "slice with shell");
}
