// Marching Cubes 33: derived tables, closed surfaces on analytic shapes and white noise,
// every sign configuration, agreement with marching cubes where nothing is ambiguous,
// topology invariance under exact trilinear upsampling, counters, timings (disabled test).
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <functional>
#include <limits>
#include <map>
#include <random>
#include <set>
#include <string>

#include "core/error.h"
#include "isosurface/marching_cubes.h"
#include "isosurface/mc33.h"
#include "isosurface/mc33_tables.h"
#include "isosurface/mc_tables.h"
#include "iso_test_util.h"
#include "metrics/mesh_topology.h"

#if __has_include("io/raw_reader.h")
#include "io/raw_reader.h"
#endif

using namespace voxlab;

// What this file takes from the metrics (voxlab::metrics).
using voxlab::metrics::meshTopology;
using voxlab::metrics::TopologyReport;
using namespace voxlab::isosurface;
using voxlab::isotest::makeVolume;
using voxlab::isotest::signedVolume;
using voxlab::isotest::transverseEdges;

namespace {

/// Closed, manifold, consistently oriented; returns the report.
TopologyReport expectClosed(const Mesh& m, const std::string& what) {
  const TopologyReport r = meshTopology(m);
  EXPECT_EQ(r.boundary_edges, 0u) << what;
  EXPECT_EQ(r.nonmanifold_edges, 0u) << what;
  EXPECT_EQ(r.inconsistent_edges, 0u) << what;
  EXPECT_EQ(r.nonmanifold_vertices, 0u) << what;
  EXPECT_EQ(r.degenerate_triangles, 0u) << what;
  EXPECT_EQ(r.duplicate_triangles, 0u) << what;
  EXPECT_EQ(r.vertices, m.numVertices()) << what << ": unreferenced vertices";
  return r;
}

Mc33Options withShell() {
  Mc33Options o;
  o.shell = true;
  return o;
}

Volume<float> noise(int n, uint32_t seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<float> d(0.0f, 1.0f);
  Volume<float> v(n, n, n);
  for (auto& x : v.values()) x = d(rng);
  return v;
}

/// Coarse integer noise trilinearly upsampled by `f` (exact in float: multiples of 1/f^3).
Volume<float> upsample(const Volume<float>& c, int f) {
  const int64_t n = (c.nx() - 1) * f + 1;
  Volume<float> v(n, n, n);
  for (int64_t k = 0; k < n; ++k)
    for (int64_t j = 0; j < n; ++j)
      for (int64_t i = 0; i < n; ++i)
        v.at(i, j, k) = float(c.sample(Vec3(double(i) / f, double(j) / f, double(k) / f)));
  return v;
}

}  // namespace

TEST(Mc33Tables, DerivedWithoutFallbacks) {
  const auto& T = mc33detail::tables();
  const auto& r = T.report;
  std::printf(
      "[ mc33     ] %u entries, %u distinct tilings, %u tube tilings (%u through an interior ring), "
      "%u interior fans, %u tube fallbacks\n",
      r.entries, r.tilings, r.tunnels, r.ring_tubes, r.interior_fans, r.tube_fallbacks);
  EXPECT_EQ(r.disk_fallbacks, 0u) << "every polygon < 8 vertices triangulated without the interior vertex";
  // Table combinations of interior outcomes that the trilinear interpolant cannot produce
  // (e.g. an inside and an outside join at once) fall back to disks; the random tests below
  // check that no realisable cell hits one.
  EXPECT_GT(r.tunnels, 0u);
  EXPECT_GT(r.ring_tubes, 0u);
  // Every edge inside a tiling (not one of its boundary face segments) joins points on two
  // cube edges without a common cube face, or has an interior endpoint: a neighbouring cell
  // can never produce the same edge, so meshes have no non-manifold edges.
  auto faces = [](int e) {
    const auto& a = kMcVertexOffset[size_t(kMcEdgeVertices[size_t(e)][0])];
    const auto& b = kMcVertexOffset[size_t(kMcEdgeVertices[size_t(e)][1])];
    unsigned m = 0;
    for (int ax = 0; ax < 3; ++ax)
      if (a[size_t(ax)] == b[size_t(ax)]) m |= 1u << (2 * ax + a[size_t(ax)]);
    return m;
  };
  int max_ntri = 0;
  for (const auto& tl : T.tilings) {
    max_ntri = std::max(max_ntri, int(tl.ntri));
    ASSERT_LE(int(tl.ntri), kMc33MaxTriangles);
    ASSERT_LE(int(tl.ninterior), kMc33MaxInterior);
    EXPECT_TRUE(tl.ninterior == 0 || tl.ninterior == 1 || tl.ninterior == 3);
    EXPECT_EQ(tl.ring, tl.ninterior == 3);
    std::map<std::pair<int, int>, int> uses;
    for (int t = 0; t < tl.ntri; ++t)
      for (int k = 0; k < 3; ++k) {
        const int a = tl.verts[3 * t + k], b = tl.verts[3 * t + (k + 1) % 3];
        ASSERT_LT(a, 12 + tl.ninterior);
        ++uses[{std::min(a, b), std::max(a, b)}];
      }
    for (const auto& [e, n] : uses) {
      EXPECT_LE(n, 2);
      if (e.second < 12 && (faces(e.first) & faces(e.second)))
        EXPECT_EQ(n, 1) << "in-face edge " << e.first << "-" << e.second;
    }
  }
  std::printf("[ mc33     ] largest tiling: %d triangles\n", max_ntri);
  for (unsigned c = 0; c < 256; ++c) {
    const auto& ci = T.cases[c];
    // Without ambiguity the tiling is the marching-cubes one.
    if (ci.simple) EXPECT_EQ(T.tilings[T.entries[ci.entry_base].tiling[0]].ntri, mcCaseTable()[c].ntri) << c;
    // Complementary cases have the same ambiguous faces.
    EXPECT_EQ(ci.namb, T.cases[255 - c].namb);
  }
}

// Triangle counts per MC33 subcase, as in Vega's MC33_all_tables (marching_cubes_33_c.h):
// over random cells of every one of the 256 cases, the triangle counts that occur are those
// of the subcases of its class, and no cell falls back to disks. Counts are split by the
// interior vertices used: none, one fan vertex (7.3, 10.2, 12.2, 13.3, 13.4), or an interior
// ring (7.4.2, 10.1.2, 12.1.2, 13.5.2: Vega's count + 6, as no strip avoids in-face rungs).
TEST(Mc33Tables, SubcaseTriangleCountsMatchVega) {
  struct Rep {
    const char* name;
    unsigned c;
    std::set<int> plain, fan, ring;
  };
  const std::vector<Rep> reps = {
      {"1", 0x01, {1}, {}, {}},
      {"2", 0x03, {2}, {}, {}},
      {"3 (3.1 2, 3.2 4)", 0x09, {2, 4}, {}, {}},
      {"4 (4.1.1 2, 4.1.2 6)", 0x81, {2, 6}, {}, {}},
      {"5", 0x07, {3}, {}, {}},
      {"6 (6.1.1 3, 6.1.2 7, 6.2 5)", 0x83, {3, 5, 7}, {}, {}},
      {"7 (7.1 3, 7.2 5, 7.3 9, 7.4.1 5, 7.4.2 9+6)", 0x16, {3, 5}, {9}, {15}},
      {"8", 0x0F, {2}, {}, {}},
      {"9", 0x17, {4}, {}, {}},
      {"10 (10.1.1 4, 10.1.2 8+6, 10.2 8)", 0x99, {4}, {8}, {14}},
      {"11 / 14 (mirror images)", 0x8B, {4}, {}, {}},  // path 0-1-3-7
      {"12 (12.1.1 4, 12.1.2 8+6, 12.2 8)", 0x1E, {4}, {8}, {14}},
      {"13 (13.1 4, 13.2 6, 13.3 10, 13.4 12, 13.5.1 6, 13.5.2 10+6)", 0x69, {4, 6}, {10, 12}, {16}},
  };
  // Class of a case: the smallest index over the 48 cube symmetries and complementation.
  auto canonical = [](unsigned c) {
    unsigned best = 255;
    const int perms[6][3] = {{0, 1, 2}, {0, 2, 1}, {1, 0, 2}, {1, 2, 0}, {2, 0, 1}, {2, 1, 0}};
    for (const auto& p : perms)
      for (int flip = 0; flip < 8; ++flip)
        for (int comp = 0; comp < 2; ++comp) {
          unsigned m = 0;
          for (int i = 0; i < 8; ++i) {
            const int x[3] = {i & 1, (i >> 1) & 1, (i >> 2) & 1};
            int y[3];
            for (int a = 0; a < 3; ++a) y[a] = x[p[a]] ^ ((flip >> a) & 1);
            const int j = y[0] | y[1] << 1 | y[2] << 2;
            if (((c >> i) & 1) != unsigned(comp)) m |= 1u << j;
          }
          best = std::min(best, m);
        }
    return best;
  };
  std::map<unsigned, const Rep*> by_class;
  for (const Rep& r : reps) by_class[canonical(r.c)] = &r;
  ASSERT_EQ(by_class.size(), reps.size());
  std::mt19937 rng(2718);
  std::uniform_real_distribution<double> mag(1e-3, 1.0);
  std::map<const Rep*, std::array<std::set<int>, 4>> seen;  // by ninterior
  int fallbacks = 0;
  for (unsigned c = 1; c < 255; ++c) {
    auto it = by_class.find(canonical(c));
    ASSERT_NE(it, by_class.end()) << "case " << c << " has no class";
    for (int trial = 0; trial < 4000; ++trial) {
      double f[8];
      for (int i = 0; i < 8; ++i) f[i] = ((c >> i) & 1) ? mag(rng) : -mag(rng);
      uint64_t a = 0, b = 0;
      const auto& tl = mc33detail::lookup(c, f, a, b);
      fallbacks += tl.fallback;
      ASSERT_LE(int(tl.ninterior), 3);
      seen[it->second][tl.ninterior].insert(tl.ntri);
    }
  }
  EXPECT_EQ(fallbacks, 0);
  for (const Rep& r : reps) {
    const auto& s = seen[&r];
    auto str = [](const std::set<int>& x) {
      std::string o;
      for (int n : x) o += " " + std::to_string(n);
      return o.empty() ? std::string(" -") : o;
    };
    std::printf("[ mc33     ] class %-56s counts seen:%s | fan%s | ring%s\n", r.name, str(s[0]).c_str(),
                str(s[1]).c_str(), str(s[3]).c_str());
    EXPECT_EQ(s[0], r.plain) << r.name;
    EXPECT_EQ(s[1], r.fan) << r.name;
    EXPECT_TRUE(s[2].empty()) << r.name;
    EXPECT_EQ(s[3], r.ring) << r.name;
  }
}

TEST(Mc33, AnalyticSphereAndTorusAreClosed) {
  const Vec3 c(31.7, 32.2, 31.4);
  const auto sphere = makeVolume<float>(64, 64, 64, [&](const Vec3& p) { return 20.0 - length(p - c); });
  Mc33Stats st;
  const Mesh ms = mc33(sphere, 0.0, withShell(), &st);
  TopologyReport r = expectClosed(ms, "sphere");
  EXPECT_EQ(r.components, 1u);
  EXPECT_EQ(r.euler, 2);
  EXPECT_TRUE(r.watertight && r.manifold && r.oriented);
  EXPECT_NEAR(signedVolume(ms), 4.0 / 3.0 * M_PI * 8000.0, 0.01 * 4.0 / 3.0 * M_PI * 8000.0);
  // Row trimming examines the cells around the surface only, never fewer than the transverse ones.
  EXPECT_LT(st.cells_visited, 65u * 65u * 65u / 2);
  EXPECT_GE(st.cells_visited, st.transverse_cells);
  for (size_t i = 0; i < ms.numVertices(); ++i) ASSERT_GT(dot(ms.normal(i), ms.vertex(i) - c), 0);

  const Vec3 tc(32.3, 31.6, 32.1);
  const auto torus = makeVolume<float>(64, 64, 64, [&](const Vec3& p) {
    const Vec3 d = p - tc;
    const double q = std::sqrt(d.x * d.x + d.y * d.y) - 20.0;
    return 8.0 - std::sqrt(q * q + d.z * d.z);
  });
  const Mesh mt = mc33(torus, 0.0, withShell());
  r = expectClosed(mt, "torus");
  EXPECT_EQ(r.components, 1u);
  EXPECT_EQ(r.euler, 0);
  EXPECT_GT(signedVolume(mt), 0);
}

TEST(Mc33, EqualsMarchingCubesWithoutAmbiguousFaces) {
  const Vec3 c(31.7, 32.2, 31.4);
  const auto v = makeVolume<float>(64, 64, 64, [&](const Vec3& p) { return 20.0 - length(p - c); });
  for (bool shell : {false, true}) {
    Mc33Options o;
    o.shell = shell;
    McOptions mo;
    mo.shell = shell;
    Mc33Stats st;
    McStats ms;
    const Mesh a = mc33(v, 0.0, o, &st);
    const Mesh b = marchingCubes(v, 0.0, mo, &ms);
    EXPECT_EQ(st.ambiguous_face_tests, 0u);
    EXPECT_EQ(st.interior_tests, 0u);
    EXPECT_EQ(st.interior_vertices, 0u);
    EXPECT_EQ(st.triangles, ms.triangles);
    EXPECT_EQ(st.vertices, ms.vertices);
    EXPECT_EQ(st.transverse_cells, ms.transverse_cells);
    // The same triangles in the same order; vertices numbered by edge row instead of first use.
    ASSERT_EQ(a.triangles.size(), b.triangles.size());
    size_t differ = 0;
    for (size_t n = 0; n < a.triangles.size(); ++n)
      differ +=
          a.vertex(a.triangles[n]) != b.vertex(b.triangles[n]) || a.normal(a.triangles[n]) != b.normal(b.triangles[n]);
    EXPECT_EQ(differ, 0u);
  }
}

TEST(Mc33, WhiteNoiseIsClosedManifoldAndOriented) {
  int run = 0;
  for (int n : {32, 48}) {
    const auto v = noise(n, uint32_t(1000 + n));
    for (double tau : {0.2, 0.35, 0.5, 0.65, 0.8}) {
      Mc33Stats st;
      const Mesh m = mc33(v, tau, withShell(), &st);
      const std::string what = "noise " + std::to_string(n) + " tau " + std::to_string(tau);
      const TopologyReport r = expectClosed(m, what);
      EXPECT_EQ(r.euler % 2, 0) << what;
      EXPECT_GT(signedVolume(m), 0) << what;
      EXPECT_EQ(st.vertices, transverseEdges(v, tau, true) + st.interior_vertices) << what;
      EXPECT_EQ(st.triangles, m.numTriangles());
      EXPECT_GT(st.ambiguous_face_tests, 0u);
      EXPECT_GT(st.interior_tests, 0u);
      if (run++ == 0)
        std::printf(
            "[ mc33     ] noise 32^3 tau 0.2: %zu tris, %llu face tests, %llu interior tests, %llu interior vertices\n",
            m.numTriangles(), (unsigned long long)st.ambiguous_face_tests, (unsigned long long)st.interior_tests,
            (unsigned long long)st.interior_vertices);
    }
  }
  // uint8 noise with thresholds that many samples hit exactly.
  std::mt19937 rng(77);
  std::uniform_int_distribution<int> d(0, 7);
  Volume<uint8_t> b(40, 40, 40);
  for (auto& x : b.values()) x = uint8_t(d(rng) * 32);
  for (double tau : {0.0, 32.0, 96.0, 128.0, 224.0}) {
    const Mesh m = mc33(b, tau, withShell());
    expectClosed(m, "uint8 noise tau " + std::to_string(tau));
  }
}

TEST(Mc33, UpsampledNoiseKeepsTheTrilinearTopology) {
  // Upsampling by trilinear interpolation (exact here) samples the same trilinear interpolant,
  // so a topologically correct extractor gives the same Euler characteristic and components.
  int mc_differs = 0, cases = 0;
  for (uint32_t seed : {1u, 2u, 3u}) {
    std::mt19937 rng(seed);
    std::uniform_int_distribution<int> d(0, 255);
    Volume<float> coarse(12, 12, 12);
    for (auto& x : coarse.values()) x = float(d(rng));
    const Volume<float> fine = upsample(coarse, 4);
    for (double tau : {64.3, 100.3, 127.3, 150.7, 190.1}) {
      const Mesh mc = mc33(coarse, tau, withShell());
      const Mesh mf = mc33(fine, tau, withShell());
      const std::string what = "seed " + std::to_string(seed) + " tau " + std::to_string(tau);
      const TopologyReport rc = expectClosed(mc, what + " coarse");
      const TopologyReport rf = expectClosed(mf, what + " fine");
      EXPECT_EQ(rc.euler, rf.euler) << what;
      EXPECT_EQ(rc.components, rf.components) << what;
      McOptions mo;
      mo.shell = true;
      const TopologyReport pc = meshTopology(marchingCubes(coarse, tau, mo));
      const TopologyReport pf = meshTopology(marchingCubes(fine, tau, mo));
      mc_differs += pc.euler != pf.euler || pc.components != pf.components;
      ++cases;
    }
  }
  std::printf("[ mc33     ] upsampled noise: plain marching cubes changes topology in %d of %d cases\n", mc_differs,
              cases);
}

TEST(Mc33, EverySignConfigurationClosesUp) {
  std::mt19937 rng(4242);
  std::uniform_real_distribution<double> mag(0.0, 1.0);
  std::bernoulli_distribution on_tau(0.05);
  const double tau = 0.5;
  std::map<int, int> ntri_hist;
  for (unsigned c = 0; c < 256; ++c) {
    for (int trial = 0; trial < 150; ++trial) {
      // Single cell with the shell: the shell cells close it.
      Volume<float> v(2, 2, 2);
      double vals[8];
      for (int i = 0; i < 8; ++i) {
        const bool in = (c >> i) & 1;
        double x = in ? tau + mag(rng) : tau - 1e-3 - mag(rng);
        if (in && on_tau(rng)) x = tau;
        const auto& o = kMcVertexOffset[size_t(i)];
        v.at(o[0], o[1], o[2]) = float(x);
        vals[i] = double(v.at(o[0], o[1], o[2]));
      }
      Mc33CellTiling tl;
      mc33TileCell(vals, tau, tl);
      ++ntri_hist[tl.ntri];
      const Mesh m = mc33(v, tau, withShell());
      const TopologyReport r = meshTopology(m);
      if (c != 0) {
        ASSERT_TRUE(r.watertight && r.manifold && r.oriented) << "case " << c << " trial " << trial;
        ASSERT_EQ(r.duplicate_triangles, 0u);
      }
    }
  }
  for (auto [n, k] : ntri_hist) std::printf("[ mc33     ] single cells with %2d triangles: %d\n", n, k);
  // 2x2x2-cell blocks of random values with the shell.
  std::uniform_real_distribution<float> u(0.0f, 1.0f);
  for (int trial = 0; trial < 3000; ++trial) {
    Volume<float> v(3, 3, 3);
    for (auto& x : v.values()) x = u(rng);
    const Mesh m = mc33(v, 0.5, withShell());
    if (m.empty()) continue;
    const TopologyReport r = meshTopology(m);
    ASSERT_TRUE(r.watertight && r.manifold && r.oriented) << "block trial " << trial;
    ASSERT_EQ(r.euler % 2, 0);
  }
}

TEST(Mc33, TileCellIsCounterClockwiseFromOutside) {
  // Corner 0 inside: one triangle around vertex 0 whose normal points away from it.
  const double v[8] = {1, 0, 0, 0, 0, 0, 0, 0};
  Mc33CellTiling t;
  mc33TileCell(v, 0.5, t);
  ASSERT_EQ(t.ntri, 1);
  const Vec3 p[3] = {{0.5, 0, 0}, {0, 0.5, 0}, {0, 0, 0.5}};
  auto pos = [&](int e) { return e == 0 ? p[0] : e == 1 ? p[1] : p[2]; };
  const Vec3 n = cross(pos(t.verts[1]) - pos(t.verts[0]), pos(t.verts[2]) - pos(t.verts[0]));
  EXPECT_GT(n.x + n.y + n.z, 0);
  // Case 4 (vertices 0 and 7 inside, strongly): 4.1.2 tunnel when the interior joins them.
  const double tun[8] = {1, -0.1, -0.1, -0.1, -0.1, -0.1, -0.1, 1};
  Mc33Stats st;
  mc33TileCell(tun, 0.0, t, &st);
  EXPECT_EQ(t.ntri, 6);
  EXPECT_EQ(st.interior_tests, 1u);
  const double sep[8] = {0.1, -1, -1, -1, -1, -1, -1, 0.1};
  mc33TileCell(sep, 0.0, t, &st);
  EXPECT_EQ(t.ntri, 2);
  EXPECT_EQ(t.ninterior, 0);
}

TEST(Mc33, InteriorPointsAreThoseOfTheExtractor) {
  // Random cells until both a fan (one interior vertex) and a ring (three) have been seen: the
  // points lie inside the cell, the fan vertex is the mean of the edge points, and mc33() on
  // the single cell puts its interior vertices there.
  std::mt19937 rng(8086);
  std::uniform_real_distribution<float> u(0.0f, 1.0f);
  int fans = 0, rings = 0;
  for (int trial = 0; trial < 200000 && (fans < 20 || rings < 20); ++trial) {
    Volume<float> cell(2, 2, 2);
    double v[8];
    for (int i = 0; i < 8; ++i) {
      const auto& o = kMcVertexOffset[size_t(i)];
      cell.at(o[0], o[1], o[2]) = u(rng);
      v[i] = cell.at(o[0], o[1], o[2]);
    }
    Mc33CellTiling t;
    Mc33Stats st;
    mc33TileCell(v, 0.5, t, &st);
    if (t.ninterior == 0) continue;
    ASSERT_TRUE(t.ninterior == 1 || t.ninterior == 3);
    EXPECT_EQ(st.ring_tubes, t.ninterior == 3 ? 1u : 0u);
    (t.ninterior == 1 ? fans : rings) += 1;
    Vec3 p[kMc33MaxInterior];
    mc33InteriorPoints(v, 0.5, t, p);
    unsigned c = 0;
    for (int i = 0; i < 8; ++i) c |= unsigned(v[i] >= 0.5) << i;
    Vec3 mean;
    int n = 0;
    for (int e = 0; e < 12; ++e) {
      if (!((mcTransverseEdges(uint8_t(c)) >> e) & 1)) continue;
      const int a = kMcEdgeVertices[size_t(e)][0], b = kMcEdgeVertices[size_t(e)][1];
      const double s = (0.5 - v[a]) / (v[b] - v[a]);
      const auto& oa = kMcVertexOffset[size_t(a)];
      const auto& ob = kMcVertexOffset[size_t(b)];
      mean += Vec3(oa[0] + s * (ob[0] - oa[0]), oa[1] + s * (ob[1] - oa[1]), oa[2] + s * (ob[2] - oa[2]));
      ++n;
    }
    mean = mean / double(n);
    if (t.ninterior == 1) {
      EXPECT_NEAR(length(p[0] - mean), 0, 1e-12);
    } else {
      for (int k = 0; k < 3; ++k) EXPECT_LT(length(p[k] - mean), 0.5);  // around the cell's interior point
      EXPECT_GT(length(p[0] - p[1]) * length(p[1] - p[2]) * length(p[2] - p[0]), 0);
    }
    Mc33Stats ms;
    const Mesh m = mc33(cell, 0.5, Mc33Options{}, &ms);
    ASSERT_EQ(ms.interior_vertices, t.ninterior);
    ASSERT_EQ(ms.ring_tubes, t.ninterior == 3 ? 1u : 0u);
    ASSERT_EQ(m.numTriangles(), t.ntri);
    for (int k = 0; k < t.ninterior; ++k) {
      EXPECT_TRUE(p[k].x > 0 && p[k].x < 1 && p[k].y > 0 && p[k].y < 1 && p[k].z > 0 && p[k].z < 1);
      bool found = false;
      for (size_t i = 0; i < m.numVertices(); ++i)
        found = found || length(m.vertex(i) - p[k]) < 1e-6;  // float positions
      EXPECT_TRUE(found) << "interior vertex " << k;
    }
  }
  EXPECT_GE(fans, 20);
  EXPECT_GE(rings, 20);
}

TEST(Mc33, CountersAreDeterministic) {
  const auto v = noise(32, 99);
  Mc33Stats a, b;
  const Mesh ma = mc33(v, 0.5, withShell(), &a);
  const Mesh mb = mc33(v, 0.5, withShell(), &b);
  EXPECT_EQ(a.ambiguous_face_tests, b.ambiguous_face_tests);
  EXPECT_EQ(a.interior_tests, b.interior_tests);
  EXPECT_EQ(a.interior_vertices, b.interior_vertices);
  EXPECT_EQ(ma.triangles, mb.triangles);
  EXPECT_GT(a.interior_tests, 0u);
  EXPECT_GT(a.interior_vertices, 0u);
  EXPECT_GT(a.ambiguous_face_tests, a.interior_tests);
  // The per-cell function counts the same tests as the extractor.
  Mc33Stats cells;
  for (int k = 0; k + 1 < 32; ++k)
    for (int j = 0; j + 1 < 32; ++j)
      for (int i = 0; i + 1 < 32; ++i) {
        double vals[8];
        for (int c = 0; c < 8; ++c) vals[c] = v.at(i + (c & 1), j + ((c >> 1) & 1), k + ((c >> 2) & 1));
        Mc33CellTiling t;
        mc33TileCell(vals, 0.5, t, &cells);
      }
  Mc33Stats noshell;
  mc33(v, 0.5, Mc33Options{}, &noshell);
  EXPECT_EQ(cells.ambiguous_face_tests, noshell.ambiguous_face_tests);
  EXPECT_EQ(cells.interior_tests, noshell.interior_tests);
  EXPECT_EQ(cells.ring_tubes, noshell.ring_tubes);
}

TEST(Mc33, TypesSpacingAndErrors) {
  auto f = [](const Vec3& p) { return 100.0 + 10.0 * (5.0 - length(p - Vec3(6.2, 5.7, 6.4))); };
  const auto vf = makeVolume<float>(13, 12, 14, [&](const Vec3& p) { return std::round(f(p)); });
  const auto v8 = makeVolume<uint8_t>(13, 12, 14, [&](const Vec3& p) { return std::round(f(p)); });
  const auto v16 = makeVolume<int16_t>(13, 12, 14, [&](const Vec3& p) { return std::round(f(p)); });
  const auto vu16 = makeVolume<uint16_t>(13, 12, 14, [&](const Vec3& p) { return std::round(f(p)); });
  const Mesh ref = mc33(vf, 100.0);
  for (const AnyVolume& any : {AnyVolume(v8), AnyVolume(v16), AnyVolume(vu16), AnyVolume(vf)}) {
    const Mesh m = mc33(any, 100.0);
    EXPECT_EQ(m.triangles, ref.triangles);
    EXPECT_EQ(m.positions, ref.positions);
  }
  EXPECT_THROW(mc33(vf, std::nan("")), InputError);
  // Mirrored frames stay counter-clockwise from outside, on noise too.
  Volume<float> nv = noise(16, 5);
  nv.setSpacing({-1.0, 2.0, 0.5});
  const Mesh m = mc33(nv, 0.5, withShell());
  expectClosed(m, "mirrored noise");
  EXPECT_GT(signedVolume(m), 0);
  Mc33Options mesh_normals = withShell();
  mesh_normals.normals = Mc33Options::Normals::mesh;
  const Mesh mm = mc33(nv, 0.5, mesh_normals);
  EXPECT_EQ(mm.normals.size(), mm.positions.size());
  // Degenerate grid: a single slice closes with the shell.
  Volume<float> slice(5, 5, 1);
  slice.at(2, 2, 0) = 1;
  EXPECT_TRUE(mc33(slice, 0.5).empty());
  expectClosed(mc33(slice, 0.5, withShell()), "slice");
}

// Timings (run with --gtest_also_run_disabled_tests --gtest_filter='Mc33Bench*').
TEST(Mc33Bench, DISABLED_TimingVersusMarchingCubes) {
  auto time = [](const auto& fn) {
    double best = 1e30;
    for (int r = 0; r < 3; ++r) {
      const auto t0 = std::chrono::steady_clock::now();
      fn();
      best = std::min(best, std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count());
    }
    return best;
  };
  auto report = [&](const char* name, const auto& vol, double tau) {
    size_t t33 = 0, tmc = 0;
    Mc33Stats st;
    const double a = time([&] { t33 = mc33(vol, tau, Mc33Options{}, &st).numTriangles(); });
    const double b = time([&] { tmc = marchingCubes(vol, tau, McOptions{}).numTriangles(); });
    std::printf(
        "[ mc33     ] %-22s tau %-7g mc33 %.3f s (%zu tris, %llu face tests, %llu interior tests)  "
        "marchingCubes %.3f s (%zu tris)  ratio %.2f\n",
        name, tau, a, t33, (unsigned long long)st.ambiguous_face_tests, (unsigned long long)st.interior_tests, b, tmc,
        a / b);
  };
  const auto v = noise(256, 2024);
  report("noise 256^3 float", v, 0.5);
#if __has_include("io/raw_reader.h")
  const std::string dir = std::string(VOXLAB_SOURCE_DIR) + "/../shared/data/volumes/cthead";
  if (std::FILE* fp = std::fopen((dir + "/CThead.1").c_str(), "rb")) {
    std::fclose(fp);
    io::RawOptions o;
    o.path = dir + "/CThead.%d";
    o.nx = 256, o.ny = 256, o.nz = 113;
    o.type = VoxelType::u16;
    o.big_endian = true;
    o.spacing = {1, 1, 2};
    const AnyVolume any = io::readRaw(o);
    const auto& ct = std::get<Volume<uint16_t>>(any);
    report("CThead 256x256x113", ct, 600.0);
    report("CThead 256x256x113", ct, 1200.0);
  } else {
    std::printf("[ mc33     ] CThead not found under %s\n", dir.c_str());
  }
#endif
}

TEST(Mc33, SingleCellTopologyMatchesUpsampledCell) {
  // A cell of integer values against the same trilinear cell upsampled x4 (exact), both
  // closed by the shell: the same Euler characteristic and components.
  std::mt19937 rng(31337);
  std::uniform_int_distribution<int> d(0, 255);
  int mismatches = 0, trials = 0, fallbacks = 0;
  for (int trial = 0; trial < 20000; ++trial) {
    Volume<float> cell(2, 2, 2);
    double vals[8];
    for (int i = 0; i < 8; ++i) {
      const auto& o = kMcVertexOffset[size_t(i)];
      cell.at(o[0], o[1], o[2]) = float(d(rng));
      vals[i] = cell.at(o[0], o[1], o[2]);
    }
    const double tau = 127.5;
    unsigned c = 0;
    double f[8];
    for (int i = 0; i < 8; ++i) {
      f[i] = vals[i] - tau;
      c |= unsigned(vals[i] >= tau) << i;
    }
    if (c == 0 || c == 255) continue;
    uint64_t a = 0, b = 0;
    const auto& tl = mc33detail::lookup(c, f, a, b);
    fallbacks += tl.fallback;
    const TopologyReport rc = meshTopology(mc33(cell, tau, withShell()));
    const TopologyReport rf = meshTopology(mc33(upsample(cell, 4), tau, withShell()));
    ++trials;
    if (rc.euler != rf.euler || rc.components != rf.components) {
      if (++mismatches <= 10) {
        std::printf("mismatch case 0x%02x ntri %d fallback %d: euler %lld/%lld comps %llu/%llu vals", c, tl.ntri,
                    int(tl.fallback), (long long)rc.euler, (long long)rf.euler, (unsigned long long)rc.components,
                    (unsigned long long)rf.components);
        for (double x : vals) std::printf(" %g", x);
        std::printf("\n");
      }
    }
  }
  std::printf("[ mc33     ] single cells: %d mismatches, %d fallbacks in %d trials\n", mismatches, fallbacks, trials);
  EXPECT_EQ(mismatches, 0);
  EXPECT_EQ(fallbacks, 0);
}

// Larger white noise: tubes whose strip would need rungs inside a cube face (7.4.2, 10.1.2,
// 12.1.2, 13.5.2) are common enough that, before interior rings, two neighbouring cells chose
// the same in-face rung (an edge of 4 triangles) a few times per extraction.
TEST(Mc33, LargeWhiteNoiseIsManifold) {
  for (uint32_t seed : {1u, 2u, 3u}) {
    const auto v = noise(64, seed);
    for (double tau : {0.3, 0.5, 0.7}) {
      Mc33Stats st;
      const Mesh m = mc33(v, tau, withShell(), &st);
      const std::string what = "noise 64 seed " + std::to_string(seed) + " tau " + std::to_string(tau);
      const TopologyReport r = meshTopology(m);
      EXPECT_EQ(r.boundary_edges, 0u) << what;
      EXPECT_EQ(r.nonmanifold_edges, 0u) << what;
      EXPECT_EQ(r.nonmanifold_vertices, 0u) << what;
      EXPECT_EQ(r.inconsistent_edges, 0u) << what;
      EXPECT_EQ(r.degenerate_triangles, 0u) << what;
      EXPECT_TRUE(r.watertight && r.manifold && r.oriented) << what;
      EXPECT_GT(st.ring_tubes, 0u) << what << ": the interior-ring path is covered";
      EXPECT_EQ(st.vertices, m.numVertices()) << what;
    }
  }
}

// Stress (run with --gtest_also_run_disabled_tests): 128^3 noise, many thresholds (~5 s each,
// mostly meshTopology()).
TEST(Mc33Bench, DISABLED_LargeNoiseIsClosed) {
  for (uint32_t seed : {1u, 2u, 3u}) {
    const auto v = noise(128, seed);
    for (double tau : {0.1, 0.3, 0.5, 0.7, 0.9}) {
      Mc33Stats st;
      const Mesh m = mc33(v, tau, withShell(), &st);
      const TopologyReport r =
          expectClosed(m, "noise 128 seed " + std::to_string(seed) + " tau " + std::to_string(tau));
      std::printf("[ mc33     ] noise 128^3 seed %u tau %.2f: %zu tris, %llu ring tubes, %llu non-manifold edges\n",
                  seed, tau, m.numTriangles(), (unsigned long long)st.ring_tubes,
                  (unsigned long long)r.nonmanifold_edges);
    }
  }
}
