// Marching tetrahedra: analytic sphere and torus (topology, vertex error, normals), random noise
// with the shell (no ambiguity: always closed and oriented), five- vs six-split, counters,
// border caps, reflections and anisotropic spacing.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <random>

#include "core/error.h"
#include "isosurface/marching_cubes.h"
#include "isosurface/marching_tetrahedra.h"
#include "iso_test_util.h"
#include "metrics/mesh_topology.h"
#include "sources/procedural.h"

using namespace voxlab;

// What this file takes from the metrics (voxlab::metrics).
using voxlab::metrics::meshTopology;
using voxlab::metrics::TopologyReport;
using namespace voxlab::isosurface;
using voxlab::isotest::makeVolume;
using voxlab::isotest::signedVolume;

namespace {

using Split = MtOptions::Split;

MtOptions mtOptions(Split split, bool shell = false) {
  MtOptions o;
  o.split = split;
  o.shell = shell;
  return o;
}

const char* splitName(Split s) { return s == Split::five ? "five" : "six"; }

/// Number of transverse segments of the tetrahedral subdivision, counted independently of the
/// extractor: grid edges, one diagonal per face (five-split: the one joining the two face
/// corners with even i + j + k; six-split: low corner to high corner) and, for the six-split,
/// each cell's main diagonal. Shell points count as outside.
template <class T>
uint64_t transverseSegments(const Volume<T>& v, double tau, bool shell, Split split) {
  const int64_t p = shell ? 1 : 0;
  auto in = [&](int64_t i, int64_t j, int64_t k) {
    if (i < 0 || j < 0 || k < 0 || i >= v.nx() || j >= v.ny() || k >= v.nz()) return false;
    return double(v.at(i, j, k)) >= tau;
  };
  const int64_t hi[3] = {v.nx() + p, v.ny() + p, v.nz() + p};
  uint64_t n = 0;
  for (int64_t k = -p; k < hi[2]; ++k)
    for (int64_t j = -p; j < hi[1]; ++j)
      for (int64_t i = -p; i < hi[0]; ++i) {
        const int64_t q[3] = {i, j, k};
        // Edges.
        for (int a = 0; a < 3; ++a) {
          int64_t r[3] = {i, j, k};
          ++r[a];
          if (r[a] < hi[a] && in(i, j, k) != in(r[0], r[1], r[2])) ++n;
        }
        // Faces spanned by axes (a, b) with q as their low corner.
        for (int a = 0; a < 3; ++a)
          for (int b = a + 1; b < 3; ++b) {
            if (q[a] + 1 >= hi[a] || q[b] + 1 >= hi[b]) continue;
            int64_t s[3] = {i, j, k}, e[3] = {i, j, k};
            const bool main = split == Split::six || ((i + j + k) & 1) == 0;
            if (main) {  // q -> q + e_a + e_b
              ++e[a];
              ++e[b];
            } else {  // q + e_a -> q + e_b
              ++s[a];
              ++e[b];
            }
            if (in(s[0], s[1], s[2]) != in(e[0], e[1], e[2])) ++n;
          }
        if (split == Split::six && i + 1 < hi[0] && j + 1 < hi[1] && k + 1 < hi[2] &&
            in(i, j, k) != in(i + 1, j + 1, k + 1))
          ++n;
      }
  return n;
}

void expectClosedOriented(const Mesh& m, const std::string& what) {
  const TopologyReport r = meshTopology(m);
  EXPECT_TRUE(r.watertight) << what << ": boundary " << r.boundary_edges << " nonmanifold " << r.nonmanifold_edges;
  EXPECT_TRUE(r.manifold) << what << ": nonmanifold vertices " << r.nonmanifold_vertices;
  EXPECT_TRUE(r.oriented) << what << ": inconsistent " << r.inconsistent_edges;
  EXPECT_EQ(r.degenerate_triangles, 0u) << what;
  EXPECT_EQ(r.duplicate_triangles, 0u) << what;
  EXPECT_EQ(r.vertices, m.numVertices()) << what << ": unreferenced vertices";
}

/// Max |distance to the analytic surface| over the vertices, and max normal angle (degrees)
/// against the analytic outward normal -grad f.
std::pair<double, double> vertexErrors(const Mesh& m, const AnalyticField& f, double tau) {
  double max_err = 0, max_angle = 0;
  for (size_t i = 0; i < m.numVertices(); ++i) {
    const Vec3 p = m.vertex(i);
    max_err = std::max(max_err, f.distanceToSurface(p, tau));
    const Vec3 n = m.normal(i), truth = normalize(-f.gradient(p));
    max_angle = std::max(max_angle, std::acos(std::clamp(dot(n, truth), -1.0, 1.0)) * 180 / M_PI);
  }
  return {max_err, max_angle};
}

constexpr double kR = 16;
const Vec3 kCentre(23.7, 24.2, 23.4);  // off the grid symmetry, so no sample is exactly on tau

}  // namespace

TEST(MarchingTetra, SingleInsideVoxelIsClosed) {
  for (Split split : {Split::five, Split::six}) {
    Volume<uint8_t> v(3, 3, 3);
    v.at(1, 1, 1) = 200;
    MtStats st;
    const Mesh m = marchingTetrahedra(v, 100, mtOptions(split), &st);
    EXPECT_EQ(st.cells_visited, 8u);
    EXPECT_EQ(st.tetrahedra_visited, 8u * (split == Split::five ? 5 : 6));
    EXPECT_EQ(st.vertices, transverseSegments(v, 100, false, split));
    EXPECT_EQ(st.triangles, m.numTriangles());
    expectClosedOriented(m, splitName(split));
    EXPECT_EQ(meshTopology(m).euler, 2);
    EXPECT_GT(signedVolume(m), 0);
    for (size_t i = 0; i < m.numVertices(); ++i)  // normals point away from the voxel
      EXPECT_GT(dot(m.normal(i), normalize(m.vertex(i) - Vec3(1, 1, 1))), 0.7);
  }
}

TEST(MarchingTetra, SphereIsClosedAccurateAndCountsMatch) {
  const sources::Sphere f(kCentre, kR);
  const Volume<float> v = sources::sampleField(f, 48, 48, 48, {1, 1, 1});
  const double exact = 4.0 / 3.0 * M_PI * kR * kR * kR;
  for (Split split : {Split::five, Split::six}) {
    MtStats st;
    const Mesh m = marchingTetrahedra(v, 0.0, mtOptions(split), &st);
    const std::string what = std::string("sphere ") + splitName(split);
    expectClosedOriented(m, what);
    const TopologyReport r = meshTopology(m);
    EXPECT_EQ(r.euler, 2) << what;
    EXPECT_EQ(r.components, 1u) << what;
    EXPECT_EQ(st.cells_visited, 47u * 47u * 47u);
    EXPECT_EQ(st.tetrahedra_visited, st.cells_visited * (split == Split::five ? 5u : 6u));
    EXPECT_GT(st.transverse_tetrahedra, 0u);
    EXPECT_EQ(st.vertices, transverseSegments(v, 0.0, false, split)) << what;
    EXPECT_EQ(st.vertices, m.numVertices());
    EXPECT_EQ(st.triangles, m.numTriangles());
    // Linear interpolation of f = R - |p - c| along a segment of length h misses the root by at
    // most ~ h^2 / (8 R): 1/128 on edges, 3/128 = 0.023 voxels on body diagonals.
    const auto [err, angle] = vertexErrors(m, f, 0.0);
    std::printf(
        "[ MT sphere ] %s-split R=16 in 48^3: max dist %.5f voxels, max normal error %.3f deg, "
        "%zu vertices, %zu triangles, %llu transverse tetrahedra\n",
        splitName(split), err, angle, m.numVertices(), m.numTriangles(),
        static_cast<unsigned long long>(st.transverse_tetrahedra));
    EXPECT_LT(err, 0.025) << what;
    EXPECT_LT(angle, 0.5) << what;
    for (size_t i = 0; i < m.numVertices(); ++i) ASSERT_NEAR(length(m.normal(i)), 1.0, 1e-5);
    EXPECT_NEAR(signedVolume(m), exact, 0.01 * exact) << what;
  }
}

TEST(MarchingTetra, TorusHasEulerZero) {
  const sources::Torus f(Vec3(23.6, 24.3, 23.8), 14.0, 5.0);
  const Volume<float> v = sources::sampleField(f, 48, 48, 48, {1, 1, 1});
  for (Split split : {Split::five, Split::six}) {
    MtStats st;
    const Mesh m = marchingTetrahedra(v, 0.0, mtOptions(split), &st);
    const std::string what = std::string("torus ") + splitName(split);
    expectClosedOriented(m, what);
    const TopologyReport r = meshTopology(m);
    EXPECT_EQ(r.euler, 0) << what;
    EXPECT_EQ(r.components, 1u) << what;
    EXPECT_EQ(st.vertices, transverseSegments(v, 0.0, false, split)) << what;
    // Tube radius 5: h^2 / (8 r) <= 3/40 on body diagonals.
    const auto [err, angle] = vertexErrors(m, f, 0.0);
    std::printf("[ MT torus  ] %s-split R=14 r=5 in 48^3: max dist %.5f voxels, max normal error %.3f deg\n",
                splitName(split), err, angle);
    EXPECT_LT(err, 0.08) << what;
    EXPECT_LT(angle, 2.0) << what;
    const double exact = 2 * M_PI * M_PI * 14.0 * 5.0 * 5.0;
    EXPECT_NEAR(signedVolume(m), exact, 0.02 * exact) << what;
  }
}

TEST(MarchingTetra, RandomNoiseWithShellIsAlwaysClosedAndOriented) {
  // Marching cubes needs a disambiguation here; tetrahedra have none to make.
  std::mt19937 rng(2024);
  for (Split split : {Split::five, Split::six}) {
    for (int trial = 0; trial < 6; ++trial) {
      // Even trials: continuous noise. Odd trials: values {0, 1, 2} with tau = 1, so a third of
      // the samples lie exactly on the threshold (vertices on grid points).
      const bool ties = trial % 2 == 1;
      Volume<float> v(24, 24, 24);
      std::uniform_real_distribution<float> u(0.0f, 1.0f);
      std::uniform_int_distribution<int> d(0, 2);
      for (auto& x : v.values()) x = ties ? float(d(rng)) : u(rng);
      const double tau = ties ? 1.0 : 0.5;
      MtStats st;
      const Mesh m = marchingTetrahedra(v, tau, mtOptions(split, true), &st);
      const std::string what = std::string(splitName(split)) + " trial " + std::to_string(trial);
      ASSERT_EQ(st.cells_visited, 25u * 25u * 25u) << what;
      EXPECT_EQ(st.tetrahedra_visited, st.cells_visited * (split == Split::five ? 5u : 6u));
      EXPECT_EQ(st.vertices, transverseSegments(v, tau, true, split)) << what;
      ASSERT_FALSE(m.empty());
      const TopologyReport r = meshTopology(m);
      EXPECT_TRUE(r.watertight) << what << ": boundary " << r.boundary_edges << " nonmanifold " << r.nonmanifold_edges;
      EXPECT_TRUE(r.oriented) << what << ": inconsistent " << r.inconsistent_edges;
      EXPECT_TRUE(r.manifold) << what << ": nonmanifold vertices " << r.nonmanifold_vertices;
      EXPECT_EQ(r.degenerate_triangles, 0u) << what;
      EXPECT_EQ(r.duplicate_triangles, 0u) << what;
      EXPECT_EQ(r.euler % 2, 0) << what;
      if (!ties) { EXPECT_GT(signedVolume(m), 0) << what; }
    }
  }
}

TEST(MarchingTetra, RandomSmallBinaryVolumesWithShell) {
  // Many tiny volumes exercise every tetrahedron case in both parities and on the shell.
  std::mt19937 rng(7);
  for (Split split : {Split::five, Split::six}) {
    for (int trial = 0; trial < 800; ++trial) {
      const int n = 2 + trial % 3;
      Volume<uint8_t> v(n, n, n);
      std::bernoulli_distribution b(trial % 4 == 0 ? 0.2 : 0.5);
      for (auto& x : v.values()) x = b(rng) ? 1 : 0;
      MtStats st;
      const Mesh m = marchingTetrahedra(v, 0.5, mtOptions(split, true), &st);
      ASSERT_EQ(st.vertices, transverseSegments(v, 0.5, true, split));
      if (m.empty()) continue;
      const TopologyReport r = meshTopology(m);
      ASSERT_EQ(r.boundary_edges, 0u) << splitName(split) << " trial " << trial;
      ASSERT_EQ(r.nonmanifold_edges, 0u) << splitName(split) << " trial " << trial;
      ASSERT_EQ(r.inconsistent_edges, 0u) << splitName(split) << " trial " << trial;
      ASSERT_EQ(r.nonmanifold_vertices, 0u) << splitName(split) << " trial " << trial;
      ASSERT_GT(signedVolume(m), 0) << splitName(split) << " trial " << trial;
    }
  }
}

TEST(MarchingTetra, FiveAndSixSplitBothCloseAndAgreeWithMarchingCubes) {
  const sources::Sphere f(kCentre, kR);
  const Volume<float> v = sources::sampleField(f, 48, 48, 48, {1, 1, 1});
  MtStats s5, s6;
  const Mesh m5 = marchingTetrahedra(v, 0.0, mtOptions(Split::five), &s5);
  const Mesh m6 = marchingTetrahedra(v, 0.0, mtOptions(Split::six), &s6);
  expectClosedOriented(m5, "five");
  expectClosedOriented(m6, "six");
  EXPECT_EQ(s5.cells_visited, s6.cells_visited);
  EXPECT_EQ(s5.tetrahedra_visited, 5 * s5.cells_visited);
  EXPECT_EQ(s6.tetrahedra_visited, 6 * s6.cells_visited);
  const Mesh mc = marchingCubes(v, 0.0);
  // More triangles than marching cubes (thesis §2.3), same enclosed volume to within 0.5 %.
  EXPECT_GT(m5.numTriangles(), mc.numTriangles());
  EXPECT_GT(m6.numTriangles(), m5.numTriangles());
  EXPECT_NEAR(signedVolume(m5), signedVolume(mc), 0.005 * signedVolume(mc));
  EXPECT_NEAR(signedVolume(m6), signedVolume(mc), 0.005 * signedVolume(mc));
  std::printf("[ MT vs MC  ] sphere 48^3: MC %zu tri, MT5 %zu tri, MT6 %zu tri\n", mc.numTriangles(), m5.numTriangles(),
              m6.numTriangles());
}

TEST(MarchingTetra, ShellClosesSurfacesTouchingTheBorder) {
  const sources::Sphere f(Vec3(4.3, 24.2, 23.4), kR);  // leaves the volume through x = 0
  const Volume<float> v = sources::sampleField(f, 48, 48, 48, {1, 1, 1});
  for (Split split : {Split::five, Split::six}) {
    const Mesh open = marchingTetrahedra(v, 0.0, mtOptions(split));
    const TopologyReport ro = meshTopology(open);
    EXPECT_GT(ro.boundary_edges, 0u);
    EXPECT_EQ(ro.nonmanifold_edges, 0u);
    EXPECT_TRUE(ro.oriented);
    EXPECT_EQ(ro.euler, 1);  // a disc
    MtStats st;
    const Mesh closed = marchingTetrahedra(v, 0.0, mtOptions(split, true), &st);
    EXPECT_EQ(st.cells_visited, 49u * 49u * 49u);
    expectClosedOriented(closed, std::string("clipped sphere ") + splitName(split));
    const TopologyReport rc = meshTopology(closed);
    EXPECT_EQ(rc.euler, 2);
    EXPECT_EQ(rc.components, 1u);
    EXPECT_GT(signedVolume(closed), 0);
    // Cap vertices lie on x = 0 with the outward border normal -x.
    size_t cap = 0;
    for (size_t i = 0; i < closed.numVertices(); ++i)
      if (closed.vertex(i).x == 0.0 && closed.normal(i) == Vec3(-1, 0, 0)) ++cap;
    EXPECT_GT(cap, 100u);
  }
}

TEST(MarchingTetra, ReflectedAndAnisotropicGridsStayOutwardOriented) {
  for (const Vec3 spacing : {Vec3(1, 1, 2), Vec3(-1, 1, 1), Vec3(0.75, -1, -1.5)}) {
    const Vec3 origin(spacing.x < 0 ? 47 : 0, spacing.y < 0 ? 47 : 0, spacing.z < 0 ? 70 : 0);
    // World centre mapped from the index position kCentre.
    const Vec3 c = origin + cmul(Vec3(23.7, 24.2, 16.4), spacing);
    const sources::Sphere f(c, 10.0);
    const Volume<float> v = sources::sampleField(f, 48, 48, 34, spacing, origin);
    for (Split split : {Split::five, Split::six}) {
      const Mesh m = marchingTetrahedra(v, 0.0, mtOptions(split));
      expectClosedOriented(m, "spacing");
      EXPECT_GT(signedVolume(m), 0) << spacing;
      for (size_t i = 0; i < m.numVertices(); ++i) ASSERT_GT(dot(m.normal(i), m.vertex(i) - c), 0) << spacing;
    }
  }
}

TEST(MarchingTetra, AnyVolumeIntegerTypesAndErrors) {
  const sources::Sphere f(kCentre, kR);
  const Volume<float> vf = sources::sampleField(f, 48, 48, 48, {1, 1, 1});
  Volume<uint16_t> v16(48, 48, 48);
  for (size_t i = 0; i < v16.size(); ++i)
    v16.values()[i] = uint16_t(std::clamp(1000.0 + 50.0 * vf.values()[i], 0.0, 65535.0));
  const AnyVolume any = v16;
  MtStats a, b;
  const Mesh m1 = marchingTetrahedra(any, 1000.5, {}, &a);
  const Mesh m2 = marchingTetrahedra(v16, 1000.5, {}, &b);
  EXPECT_EQ(m1.triangles, m2.triangles);
  EXPECT_EQ(a.vertices, b.vertices);
  expectClosedOriented(m1, "uint16");
  EXPECT_THROW(marchingTetrahedra(vf, std::nan(""), {}), InputError);
  // Degenerate grids: nothing to march without the shell; one inside voxel with it.
  Volume<uint8_t> one(1, 1, 1);
  one.at(0, 0, 0) = 1;
  MtStats s;
  EXPECT_TRUE(marchingTetrahedra(one, 0.5, {}, &s).empty());
  EXPECT_EQ(s.cells_visited, 0u);
  const Mesh cube = marchingTetrahedra(one, 0.5, mtOptions(Split::five, true), &s);
  EXPECT_EQ(s.cells_visited, 8u);
  expectClosedOriented(cube, "single voxel with shell");
  EXPECT_EQ(meshTopology(cube).euler, 2);
}
