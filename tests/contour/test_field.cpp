// Volume construction from contours (§6.9-6.10): the narrow band and the sectors change the work,
// never the surface; the field is invariant to contour order, orientation, start point and slice
// order, and a keyhole reconstructs like nested contours; phantom accuracy within the goals.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <random>

#include <tbb/task_arena.h>

#include "contour/field.h"
#include "contour/phantoms.h"
#include "contour/slice_mesh.h"
#include "core/error.h"
#include "io/vdb_io.h"
#include "isosurface/marching_cubes.h"
#include "metrics/embree_render.h"
#include "metrics/mesh_distance.h"
#include "metrics/mesh_topology.h"

using namespace voxlab;

// What this file takes from the metrics (voxlab::metrics).
using voxlab::metrics::EmbreeScene;
using voxlab::metrics::meshTopology;
using voxlab::metrics::meshVolume;
using voxlab::metrics::Overlap;
using voxlab::metrics::solidOverlap;
using voxlab::metrics::SurfaceDistance;
using voxlab::metrics::surfaceDistance;
using voxlab::metrics::TopologyReport;
using namespace voxlab::contour;

namespace {

constexpr double kPi = 3.14159265358979323846;

FieldOptions gridOpts(const SyntheticCase& c) {
  FieldOptions o;
  o.nx = o.ny = c.grid;
  o.has_extent = true;
  o.x0 = o.y0 = 0;
  o.x1 = o.y1 = c.resolution;
  return o;
}

void expectSameMesh(const Mesh& a, const Mesh& b) {
  ASSERT_EQ(a.positions.size(), b.positions.size());
  ASSERT_EQ(a.triangles, b.triangles);
  EXPECT_EQ(a.positions, b.positions);
  EXPECT_EQ(a.normals, b.normals);
}

double maxAbsDiff(const Volume<float>& a, const Volume<float>& b) {
  EXPECT_EQ(a.dims(), b.dims());
  double m = 0;
  for (size_t i = 0; i < a.size(); ++i) m = std::max(m, double(std::fabs(a.data()[i] - b.data()[i])));
  return m;
}

Contour circle(double cx, double cy, double r, int n, int start = 0, bool reverse = false) {
  Contour c;
  for (int i = 0; i < n; ++i) {
    int k = reverse ? (start - i + n) % n : (start + i) % n;
    double a = 2 * kPi * k / n;
    c.points.push_back({cx + r * std::cos(a), cy + r * std::sin(a)});
  }
  return c;
}

}  // namespace

TEST(ContourField, NarrowBandAndSectorsGiveTheSameSurfaceAsTheFullField) {
  for (const auto& name : syntheticCaseNames()) {
    SCOPED_TRACE(name);
    SyntheticCase c = syntheticCase(name);
    FieldOptions full = gridOpts(c), fast = gridOpts(c);
    full.narrow_band = false, full.sectors = 0;
    FieldStats sf, sb;
    Volume<float> vf = buildField(c.stack, full, &sf), vb = buildField(c.stack, fast, &sb);
    expectSameMesh(isosurface::marchingCubes(vf, 0.0), isosurface::marchingCubes(vb, 0.0));
    // Every voxel given a distance has exactly the full field's value (sectors find the nearest).
    EXPECT_LT(sb.distance_voxels, sf.distance_voxels);
    // naive: every grid point (but those exactly on a contour) against every segment of its slice
    uint64_t all = 0, most = 0;
    for (const auto& sl : c.stack.slices) {
      uint64_t n = sliceSegments(sl, true).size();
      all += uint64_t(c.grid) * c.grid * n, most = std::max(most, n);
    }
    EXPECT_LE(sf.distance_computations, all);
    EXPECT_GE(sf.distance_computations, all - sf.on_contour * most);
    EXPECT_LT(sb.distance_computations * 10, sf.distance_computations) << "band + sectors: an order of magnitude fewer";
  }
}

TEST(ContourField, BandIsExactWithSubdivisionsLinearAndCubic) {
  SyntheticCase c = syntheticCase("1_2_3");
  for (auto between : {FieldOptions::Between::linear, FieldOptions::Between::cubic}) {
    FieldOptions full = gridOpts(c), band = gridOpts(c);
    full.z_subdivisions = band.z_subdivisions = 4;
    full.between = band.between = between;
    full.narrow_band = false;
    Mesh mf = isosurface::marchingCubes(buildField(c.stack, full), 0.0);
    Mesh mb = isosurface::marchingCubes(buildField(c.stack, band), 0.0);
    ASSERT_EQ(mf.triangles, mb.triangles);
    EXPECT_EQ(mf.positions, mb.positions);  // positions only use band voxels (monotone in z)
    if (between == FieldOptions::Between::linear) EXPECT_EQ(mf.normals, mb.normals);
  }
}

TEST(ContourField, SectorsFindTheNearestSegmentExactly) {
  SyntheticCase c = syntheticCase("spiral");
  FieldOptions a = gridOpts(c), b = gridOpts(c);
  a.narrow_band = b.narrow_band = false;
  a.sectors = 0, b.sectors = 24;
  FieldStats sa, sb;
  Volume<float> va = buildField(c.stack, a, &sa), vb = buildField(c.stack, b, &sb);
  EXPECT_EQ(va.values(), vb.values());
  EXPECT_LT(sb.distance_computations * 5, sa.distance_computations);
}

TEST(ContourField, SectorDistancesTwoAtATimeEqualTheSegmentByOneSearchOnEveryCase) {
  // The sector search measures its segments two at a time (SSE2) and takes a branch-free clamp;
  // every voxel must still read the nearest segment's distance bit for bit, as the one-by-one
  // search over all segments (segmentDistance2) gives it, on every synthetic case and sector count.
  for (const auto& name : syntheticCaseNames()) {
    SyntheticCase c = syntheticCase(name);
    FieldOptions a = gridOpts(c);
    a.narrow_band = false, a.sectors = 0;
    const Volume<float> va = buildField(c.stack, a);
    for (int sectors : {1, 7, 16}) {
      SCOPED_TRACE(name + " sectors " + std::to_string(sectors));
      FieldOptions b = a;
      b.sectors = sectors;
      EXPECT_EQ(va.values(), buildField(c.stack, b).values());
    }
  }
}

TEST(ContourField, InvariantToOrderOrientationStartPointAndSliceOrder) {
  SyntheticCase c = syntheticCase("3to5");
  FieldOptions o = gridOpts(c);
  Volume<float> ref = buildField(c.stack, o);
  ContourStack s = c.stack;
  std::mt19937 rng(7);
  for (auto& sl : s.slices) {
    std::shuffle(sl.contours.begin(), sl.contours.end(), rng);
    for (auto& ct : sl.contours) {
      std::reverse(ct.points.begin(), ct.points.end());
      std::rotate(ct.points.begin(), ct.points.begin() + long(rng() % ct.points.size()), ct.points.end());
    }
  }
  std::reverse(s.slices.begin(), s.slices.end());
  EXPECT_LE(maxAbsDiff(ref, buildField(s, o)), 1e-6);
  // A repeated closing point changes nothing either.
  ContourStack r = c.stack;
  for (auto& sl : r.slices)
    for (auto& ct : sl.contours) ct.points.push_back(ct.points.front());
  EXPECT_LE(maxAbsDiff(ref, buildField(r, o)), 1e-6);
}

TEST(ContourField, KeyholeReconstructsLikeNestedContours) {
  // An annulus on the middle slice, as two nested circles and as one keyhole contour (outer
  // circle, a zero-width channel in, the inner circle the other way round, the channel out).
  const int n = 48;
  Contour outer = circle(50, 50, 30, n), inner = circle(50, 50, 12, n);
  Contour key;
  for (int i = 0; i <= n; ++i) key.points.push_back(outer.points[size_t(i % n)]);
  for (int i = 0; i <= n; ++i) key.points.push_back(inner.points[size_t((n - i) % n)]);
  // key: outer 0..n-1, back to outer[0], channel to inner[0], inner backwards to inner[0], channel back (closing edge)
  ContourStack nested, keyhole;
  for (double z : {0.0, 10.0, 20.0}) {
    ContourSlice a, b;
    a.z = b.z = z;
    if (z == 10.0) {
      a.contours = {outer, inner};
      b.contours = {key};
    } else {
      a.contours = b.contours = {outer};
    }
    nested.slices.push_back(a);
    keyhole.slices.push_back(b);
  }
  FieldOptions o;
  o.cell_size = 1;
  FieldStats sk;
  Volume<float> vn = buildField(nested, o), vk = buildField(keyhole, o, &sk);
  EXPECT_GT(sk.segments_cancelled, 0u);
  EXPECT_LE(maxAbsDiff(vn, vk), 1e-6);
  Mesh mn = isosurface::marchingCubes(vn, 0.0), mk = isosurface::marchingCubes(vk, 0.0);
  EXPECT_EQ(mn.triangles, mk.triangles);
  TopologyReport t = meshTopology(mk);
  EXPECT_TRUE(t.watertight);
  // Without cancellation the channel is a zero line of the field: the surfaces differ.
  o.cancel_channels = false;
  EXPECT_GT(maxAbsDiff(vn, buildField(keyhole, o)), 0.5);
}

TEST(ContourField, NestedContoursGiveHolesAndInteriorObjects) {
  SyntheticCase c = syntheticCase("interior");
  Mesh m = isosurface::marchingCubes(buildField(c.stack, gridOpts(c)), 0.0);
  TopologyReport t = meshTopology(m);
  EXPECT_TRUE(t.watertight);
  EXPECT_EQ(t.components, 2u);  // the outer surface and the cavity's
  EXPECT_EQ(t.euler, 4);
  // The cavity is empty: removing the inner contours adds about its volume (r 35 over a gap of 40).
  ContourStack solid = c.stack;
  for (auto& sl : solid.slices) sl.contours.resize(1);
  double cavity = meshVolume(isosurface::marchingCubes(buildField(solid, gridOpts(c)), 0.0)) - meshVolume(m);
  EXPECT_GT(cavity, 0.5 * kPi * 35 * 35 * 40);
  EXPECT_LT(cavity, 2.0 * kPi * 35 * 35 * 40);
}

TEST(ContourField, DecisionFunctionIsBlockyAndCapsClose) {
  SyntheticCase c = syntheticCase("1to2");
  FieldOptions o = gridOpts(c);
  o.function = FieldOptions::Function::decision;
  FieldStats st;
  Volume<float> v = buildField(c.stack, o, &st);
  EXPECT_EQ(st.distance_computations, 0u);
  auto [lo, hi] = rangeOf(AnyVolume(v));
  EXPECT_EQ(lo, -1);
  EXPECT_EQ(hi, 1);
  for (auto caps : {FieldOptions::Caps::flat, FieldOptions::Caps::half}) {
    FieldOptions d = gridOpts(c);
    d.caps = caps;
    EXPECT_TRUE(meshTopology(isosurface::marchingCubes(buildField(c.stack, d), 0.0)).watertight);
  }
  FieldOptions open = gridOpts(c);
  open.caps = FieldOptions::Caps::none;
  EXPECT_GT(meshTopology(isosurface::marchingCubes(buildField(c.stack, open), 0.0)).boundary_edges, 0u);
}

TEST(ContourField, ThreadCountDoesNotChangeTheField) {
  SyntheticCase c = syntheticCase("spiral");
  Volume<float> a = buildField(c.stack, gridOpts(c));
  Volume<float> b;
  {
    tbb::task_arena one(1);
    one.execute([&] { b = buildField(c.stack, gridOpts(c)); });
  }
  EXPECT_EQ(a.values(), b.values());
}

TEST(ContourField, BadInputIsAClearError) {
  ContourStack empty;
  FieldOptions o;
  o.cell_size = 1;
  EXPECT_THROW(buildField(empty, o), InputError);
  SyntheticCase c = syntheticCase("1to2");
  FieldOptions both = gridOpts(c);
  both.cell_size = 1;
  try {
    buildField(c.stack, both);
    FAIL();
  } catch (const InputError& e) { EXPECT_NE(std::string(e.what()).find("exactly one of 'grid'"), std::string::npos); }
}

TEST(ContourSliceMesh, SphereCutsAreCirclesAndPlanesAreCentred) {
  Phantom ph = phantom("sphere");
  Mesh m = phantomMesh(ph, 0.5);
  ContourStack st = sliceMesh(m, 2.5, false, 0);
  ASSERT_EQ(st.slices.size(), 16u);
  EXPECT_NEAR(st.slices.front().z, -18.75, 1e-9);
  EXPECT_NEAR(st.slices.back().z, 18.75, 1e-9);
  for (const auto& s : st.slices) {
    ASSERT_EQ(s.contours.size(), 1u);
    double r = std::sqrt(400 - s.z * s.z);
    for (const auto& p : s.contours[0].points) EXPECT_NEAR(std::hypot(p.x, p.y), r, 0.02);
  }
  ContourStack tx = sliceMesh(phantomMesh(phantom("torus_x"), 0.5), 2.5, false, 0);
  size_t two = 0;
  for (const auto& s : tx.slices) two += s.contours.size() == 2;
  EXPECT_GT(two, 0u);  // the slices branch 2 <-> 1
}

TEST(ContourPhantoms, SphereReconstructionMeetsTheAccuracyGoals) {
  // Sphere r = 20 sliced every 2.5 units, 1-unit grid: the accuracy goals of the contour
  // reconstruction (README "Surfaces from contours": mean, HD95, max, Dice, volume).
  Phantom ph = phantom("sphere");
  Mesh truth = phantomMesh(ph, 0.25);
  ContourStack st = sliceMesh(truth, 2.5, false, 0);
  FieldOptions o;
  o.cell_size = 1;
  Mesh rec = isosurface::marchingCubes(buildField(st, o), 0.0);
  TopologyReport t = meshTopology(rec);
  EXPECT_TRUE(t.watertight);
  EXPECT_EQ(t.components, 1u);
  EXPECT_EQ(t.euler, 2);
  EmbreeScene sr(rec), stt(truth);
  SurfaceDistance d = surfaceDistance(rec, sr, truth, stt);
  EXPECT_LE(d.mean, 0.10);
  EXPECT_LE(d.hd95, 0.5);
  EXPECT_LE(d.max, 0.4 * 2.5);
  Overlap ov = solidOverlap(rec, truth, 0.25);
  EXPECT_GE(ov.dice, 0.99);
  EXPECT_LE(std::fabs(meshVolume(rec) / meshVolume(truth) - 1), 0.01);
  EXPECT_NEAR(meshVolume(truth), ph.exact_volume, 0.002 * ph.exact_volume);
}

TEST(ContourField, SparseGridHoldsTheBandAndSavesToVdb) {
  SyntheticCase c = syntheticCase("1to4");
  FieldOptions o = gridOpts(c);
  const std::string path = (std::filesystem::temp_directory_path() / "voxlab_contour_field.vdb").string();
  o.vdb_path = path;
  FieldStats st;
  Volume<float> v = buildField(c.stack, o, &st);
  EXPECT_GT(st.vdb_active_voxels, 0u);
  EXPECT_LT(st.vdb_active_voxels, st.grid_points / 2);  // sparse: only the band is active
  Volume<float> back = io::readVdb(path);               // covers the active voxels' bounding box
  Vec3 o0 = back.origin();
  for (int64_t k = 0; k < back.nz(); ++k)
    for (int64_t j = 0; j < back.ny(); ++j)
      for (int64_t i = 0; i < back.nx(); ++i) {
        Vec3 ijk = v.worldToIndex(back.indexToWorld(Vec3(double(i), double(j), double(k))));
        ASSERT_NEAR(ijk.x, std::round(ijk.x), 1e-6);
        float a = v.at(int64_t(std::llround(ijk.x)), int64_t(std::llround(ijk.y)), int64_t(std::llround(ijk.z)));
        ASSERT_EQ(a, back.at(i, j, k)) << "at " << o0;
      }
  std::filesystem::remove(path);
  // Without the grid the dense field is the same wherever the tiler looks.
  FieldOptions d = gridOpts(c);
  d.vdb = false;
  expectSameMesh(isosurface::marchingCubes(v, 0.0), isosurface::marchingCubes(buildField(c.stack, d), 0.0));
}
