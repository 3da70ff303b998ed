// sparseExtract() (isosurface/sparse_extract.h): on every kind of sparse grid (a level-set sphere,
// a bunny made by meshToLevelSet, a fog volume with inactive tiles of other values, a uint8 grid,
// an empty grid) the triangles of marchingCubes() on the densified samples, vertex for vertex
// (positions and normals bit for bit, compared as sorted sets), with the same counters; the
// stages iso.marching_cubes and iso.fast give the dense stages' meshes on a sparse input.
#include <gtest/gtest.h>
#include <openvdb/openvdb.h>
#include <openvdb/tools/LevelSetSphere.h>
#include <openvdb/tools/MeshToVolume.h>
#include <tbb/global_control.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <random>
#include <vector>

#include "core/error.h"
#include "core/mesh_file.h"
#include "core/sparse_volume.h"
#include "core/sparse_volume_vdb.h"
#include "core/stage.h"
#include "io/vdb_grid.h"
#include "isosurface/fast.h"
#include "isosurface/marching_cubes.h"
#include "isosurface/sparse_extract.h"

using namespace voxlab;
using isosurface::McOptions;
using isosurface::McStats;
using isosurface::SparseExtractOptions;
using isosurface::SparseExtractStats;

namespace {

/// A vertex as the bit patterns of its position and normal.
using Vert = std::array<uint32_t, 6>;

Vert vertOf(const Mesh& m, uint32_t v) {
  Vert out{};
  std::memcpy(out.data(), &m.positions[3 * size_t(v)], 12);
  if (!m.normals.empty()) std::memcpy(out.data() + 3, &m.normals[3 * size_t(v)], 12);
  return out;
}

std::vector<Vert> vertexSet(const Mesh& m) {
  std::vector<Vert> out(m.numVertices());
  for (size_t v = 0; v < m.numVertices(); ++v) out[v] = vertOf(m, uint32_t(v));
  std::sort(out.begin(), out.end());
  return out;
}

/// The triangles as ranks of their vertices in the sorted vertex set `verts`, each rotated so the
/// smallest comes first (the orientation is kept), sorted.
std::vector<std::array<uint32_t, 3>> triangleSet(const Mesh& m, const std::vector<Vert>& verts) {
  std::vector<uint32_t> rank(m.numVertices());
  for (size_t v = 0; v < m.numVertices(); ++v)
    rank[v] = uint32_t(std::lower_bound(verts.begin(), verts.end(), vertOf(m, uint32_t(v))) - verts.begin());
  std::vector<std::array<uint32_t, 3>> out(m.numTriangles());
  for (size_t t = 0; t < m.numTriangles(); ++t) {
    std::array<uint32_t, 3> tri = {rank[m.triangles[3 * t]], rank[m.triangles[3 * t + 1]],
                                   rank[m.triangles[3 * t + 2]]};
    std::rotate(tri.begin(), std::min_element(tri.begin(), tri.end()), tri.end());
    out[t] = tri;
  }
  std::sort(out.begin(), out.end());
  return out;
}

/// The same surface: equal vertex sets (so no vertex is duplicated or lost) and triangle sets.
void expectSameMesh(const Mesh& dense, const Mesh& sparse, const std::string& what) {
  ASSERT_EQ(dense.numVertices(), sparse.numVertices()) << what;
  ASSERT_EQ(dense.numTriangles(), sparse.numTriangles()) << what;
  const std::vector<Vert> dv = vertexSet(dense), sv = vertexSet(sparse);
  ASSERT_TRUE(dv == sv) << what << ": vertex positions / normals differ";
  EXPECT_TRUE(triangleSet(dense, dv) == triangleSet(sparse, sv)) << what << ": triangles differ";
}

void expectSameCounters(const McStats& d, const McStats& s, const std::string& what) {
  EXPECT_EQ(d.transverse_cells, s.transverse_cells) << what;
  EXPECT_EQ(d.ambiguous_cells, s.ambiguous_cells) << what;
  EXPECT_EQ(d.interior_vertices, s.interior_vertices) << what;
  EXPECT_EQ(d.triangles, s.triangles) << what;
  EXPECT_EQ(d.vertices, s.vertices) << what;
}

/// Dense marching cubes of densify(s) against the sparse extraction (serial and parallel with
/// trimming, two brick sizes), for one threshold and options; returns the serial stats.
SparseExtractStats compareAt(const SparseVolume& s, double tau, const McOptions& mc, const std::string& what) {
  const AnyVolume dense = densify(s);
  McStats ds;
  const Mesh dm = isosurface::marchingCubes(dense, tau, mc, &ds);
  SparseExtractStats first;
  for (const int brick : {16, 8})
    for (const bool parallel : {false, true}) {
      SparseExtractOptions o;
      o.mc = mc;
      o.brick_cells = brick;
      o.parallel = parallel;
      o.trim = parallel;
      SparseExtractStats ss;
      const Mesh sm = isosurface::sparseExtract(s, tau, o, &ss);
      const std::string w = what + " tau=" + std::to_string(tau) + " brick=" + std::to_string(brick) +
                            (parallel ? " parallel" : " serial");
      expectSameMesh(dm, sm, w);
      expectSameCounters(ds, ss.mc, w);
      EXPECT_EQ(ss.bricks_candidate, ss.bricks_skipped + ss.bricks_visited) << w;
      if (brick == 16 && !parallel) first = ss;
    }
  EXPECT_EQ(isosurface::sparseSampleRange(s), rangeOf(dense)) << what;
  return first;
}

/// Every option the tiler has, at a few thresholds.
void compareAll(const SparseVolume& s, const std::vector<double>& taus, const std::string& what) {
  for (const double tau : taus)
    for (const bool shell : {false, true})
      for (const auto amb :
           {McOptions::Ambiguity::none, McOptions::Ambiguity::asymptotic, McOptions::Ambiguity::mc33}) {
        McOptions mc;
        mc.shell = shell;
        mc.ambiguity = amb;
        compareAt(s, tau, mc, what + (shell ? " shell" : "") + " amb=" + std::to_string(int(amb)));
      }
  McOptions mesh_normals;
  mesh_normals.normals = McOptions::Normals::mesh;
  compareAt(s, taus.front(), mesh_normals, what + " mesh normals");
  McOptions facial;
  facial.ambiguity = McOptions::Ambiguity::facial;
  compareAt(s, taus.front(), facial, what + " facial");
}

SparseVolume levelSetSphere(float radius, float voxel, float half_width) {
  io::initVdb();
  auto g = openvdb::tools::createLevelSetSphere<openvdb::FloatGrid>(radius, openvdb::Vec3f(1.3f, -2.1f, 0.7f), voxel,
                                                                    half_width);
  return wrapGrid(openvdb::FloatGrid::ConstPtr(g));
}

/// A fog volume whose active box holds inactive 8^3 and 128^3 tiles (values above and below
/// tau), inactive leaf voxels with their own values, active tiles and leaves of noise.
SparseVolume fogWithTiles() {
  io::initVdb();
  auto g = openvdb::FloatGrid::create(0.f);
  g->setTransform(openvdb::math::Transform::createLinearTransform(0.5));
  auto& t = g->tree();
  std::mt19937 rng(7);
  std::uniform_real_distribution<float> u(0.f, 4.f);
  t.setValueOn(openvdb::Coord(-20, -13, -9), 1.f);  // the active box's corners
  t.setValueOn(openvdb::Coord(150, 141, 139), 3.f);
  for (int n = 0; n < 3000; ++n) {  // leaf voxels, active and inactive (then tiles over some)
    const openvdb::Coord c(int(rng() % 170) - 20, int(rng() % 154) - 13, int(rng() % 148) - 9);
    if (n % 3) t.setValueOn(c, u(rng));
    else t.setValueOff(c, u(rng));
  }
  t.addTile(2, openvdb::Coord(0, 0, 0), 5.f, false);    // 128^3 inactive, above tau
  t.addTile(1, openvdb::Coord(-16, 0, 0), 5.f, false);  // 8^3 next to it, same side
  t.addTile(1, openvdb::Coord(128, 8, 16), 4.f, false);
  t.addTile(1, openvdb::Coord(136, 8, 16), 1.f, false);  // 8^3 tiles on both sides of tau
  t.addTile(1, openvdb::Coord(40, 136, 64), 3.f, true);  // an active tile
  return wrapGrid(openvdb::FloatGrid::ConstPtr(g));
}

/// uint8 blobs on a zero background, sparsified with tolerance 0.
SparseVolume uint8Blobs() {
  Volume<uint8_t> v(70, 60, 50, {1, 1, 2}, {-5, 3, 2});
  for (int64_t k = 0; k < v.nz(); ++k)
    for (int64_t j = 0; j < v.ny(); ++j)
      for (int64_t i = 0; i < v.nx(); ++i) {
        const double a = std::hypot(i - 25.0, j - 30.0, k - 20.0), b = std::hypot(i - 50.0, j - 28.0, k - 30.0);
        v.at(i, j, k) =
            uint8_t(std::clamp(255.0 * (std::max(1 - a / 18, 0.0) + std::max(1 - b / 12, 0.0)), 0.0, 255.0));
      }
  return sparsify(AnyVolume(v), 0, 0);
}

}  // namespace

TEST(SparseExtract, LevelSetSphereIsTheDenseRunsSurface) {
  const SparseVolume s = levelSetSphere(9.f, 0.5f, 3.f);
  compareAll(s, {0.0, 0.37, -0.8}, "sphere");
}

TEST(SparseExtract, LevelSetSkipsTheBandsOneSidedBricks) {
  const SparseVolume s = levelSetSphere(30.f, 0.5f, 3.f);
  McOptions mc;
  const SparseExtractStats st = compareAt(s, 0.0, mc, "large sphere");
  EXPECT_GT(st.bricks_skipped, 0u) << "bricks of the band's outer leaves hold no crossing";
  EXPECT_GT(st.bricks_visited, 0u);
  // The working set follows the bricks, not the box: far below the densified volume.
  Index3 lo, hi;
  s.activeBounds(lo, hi);
  const double box_bytes = 4.0 * double(hi[0] - lo[0] + 1) * double(hi[1] - lo[1] + 1) * double(hi[2] - lo[2] + 1);
  EXPECT_LT(double(st.mc.work_bytes), box_bytes / 100);
  // Outside the band's values: no brick can cross.
  SparseExtractStats out;
  EXPECT_EQ(isosurface::sparseExtract(s, 7.0, {}, &out).numTriangles(), 0u);
  EXPECT_EQ(out.bricks_visited, 0u);
}

TEST(SparseExtract, BunnyLevelSetIsTheDenseRunsSurface) {
  const std::filesystem::path path = "../shared/data/meshes/bunny_lowres.obj";
  if (!std::filesystem::exists(path)) GTEST_SKIP() << path << " is absent (../shared/data)";
  const Mesh m = readMeshFile(path.string());
  io::initVdb();
  std::vector<openvdb::Vec3s> pts(m.numVertices());
  for (size_t v = 0; v < pts.size(); ++v)
    pts[v] = openvdb::Vec3s(m.positions[3 * v], m.positions[3 * v + 1], m.positions[3 * v + 2]);
  std::vector<openvdb::Vec3I> tris(m.numTriangles());
  for (size_t t = 0; t < tris.size(); ++t)
    tris[t] = openvdb::Vec3I(m.triangles[3 * t], m.triangles[3 * t + 1], m.triangles[3 * t + 2]);
  Vec3 lo{1e30, 1e30, 1e30}, hi{-1e30, -1e30, -1e30};
  for (size_t v = 0; v < pts.size(); ++v)
    for (int a = 0; a < 3; ++a) {
      lo[a] = std::min(lo[a], double(pts[v][a]));
      hi[a] = std::max(hi[a], double(pts[v][a]));
    }
  const double extent = std::max({hi.x - lo.x, hi.y - lo.y, hi.z - lo.z});
  const auto xf = openvdb::math::Transform::createLinearTransform(extent / 96);
  auto g = openvdb::tools::meshToLevelSet<openvdb::FloatGrid>(*xf, pts, tris, 3.f);
  compareAll(wrapGrid(openvdb::FloatGrid::ConstPtr(g)), {0.0, 0.21}, "bunny");
}

TEST(SparseExtract, FogVolumeWithInactiveTilesOfOtherValues) {
  const SparseVolume s = fogWithTiles();
  const SparseExtractStats st = compareAt(s, 2.0, {}, "fog");
  EXPECT_GT(st.mc.triangles, 1000u) << "the tile faces are surfaces too";
  compareAll(s, {2.0, 4.5, 0.5}, "fog");
}

TEST(SparseExtract, Uint8GridIsTheDenseRunsSurface) {
  const SparseVolume s = uint8Blobs();
  ASSERT_EQ(s.type(), VoxelType::u8);
  compareAll(s, {100.0, 30.5, 250.0}, "uint8");
}

TEST(SparseExtract, EmptyGridGivesAnEmptyMesh) {
  io::initVdb();
  const SparseVolume s = wrapGrid(openvdb::FloatGrid::ConstPtr(openvdb::FloatGrid::create(1.f)));
  SparseExtractStats st;
  for (const bool shell : {false, true}) {
    SparseExtractOptions o;
    o.mc.shell = shell;
    EXPECT_EQ(isosurface::sparseExtract(s, 0.5, o, &st).numTriangles(), 0u);
    EXPECT_EQ(st.bricks_candidate, 0u);
  }
  EXPECT_EQ(isosurface::sparseSampleRange(s), std::make_pair(0.0, 0.0));
  EXPECT_THROW(isosurface::sparseExtract(s, std::nan(""), {}), InputError);
}

TEST(SparseExtract, OutputDoesNotDependOnTheThreadCount) {
  const SparseVolume s = levelSetSphere(14.f, 0.5f, 3.f);
  SparseExtractOptions o;
  o.parallel = o.trim = true;
  Mesh one, two;
  {
    tbb::global_control c(tbb::global_control::max_allowed_parallelism, 1);
    one = isosurface::sparseExtract(s, 0.0, o);
  }
  {
    tbb::global_control c(tbb::global_control::max_allowed_parallelism, 2);
    two = isosurface::sparseExtract(s, 0.0, o);
  }
  EXPECT_EQ(one.positions, two.positions);
  EXPECT_EQ(one.normals, two.normals);
  EXPECT_EQ(one.triangles, two.triangles);
}

TEST(SparseExtract, RotatedGridsAreRefused) {
  io::initVdb();
  auto g = openvdb::FloatGrid::create(0.f);
  g->tree().setValueOn(openvdb::Coord(1, 2, 3), 1.f);
  auto xf = openvdb::math::Transform::createLinearTransform(1.0);
  xf->preRotate(0.3, openvdb::math::Z_AXIS);
  g->setTransform(xf);
  EXPECT_THROW(wrapGrid(openvdb::FloatGrid::ConstPtr(g)), InputError);
}

// ---- the stages -------------------------------------------------------------------------------

namespace {

/// Runs stage `name` with its defaults and `threshold` on one input item; returns the context.
std::unique_ptr<StageContext> runStage(const std::string& name, double tau, Item item, bool shell = false) {
  static std::map<std::string, std::unique_ptr<Params>> keep;
  const StageInfo* info = Registry::find(name);
  EXPECT_NE(info, nullptr) << name;
  auto p = std::make_unique<Params>();
  for (const ParamSpec& s : info->params) p->set(s.name, s.def);
  p->set("threshold", tau);
  p->set("shell", shell);
  auto ctx = std::make_unique<StageContext>(*info, *p);
  keep[name + std::to_string(tau) + (item.sparse ? "s" : "d") + (shell ? "1" : "0")] = std::move(p);
  ctx->setInput("volume", std::move(item));
  Registry::create(name)->run(*ctx);
  return ctx;
}

Item sparseItem(const SparseVolume& s) {
  Item it;
  it.sparse = std::make_shared<const SparseVolume>(s);
  return it;
}
Item denseItem(const SparseVolume& s) {
  Item it;
  it.volume = std::make_shared<const AnyVolume>(densify(s));
  return it;
}

}  // namespace

TEST(SparseExtractStages, MarchingCubesAndFastOnASparseInputGiveTheDenseStagesMesh) {
  const SparseVolume s = fogWithTiles();
  for (const char* name : {"iso.marching_cubes", "iso.fast"}) {
    const StageInfo* info = Registry::find(name);
    ASSERT_NE(info, nullptr);
    EXPECT_EQ(info->input("volume")->storage, Storage::either) << name;
    for (const bool shell : {false, true}) {
      const auto sc = runStage(name, 2.0, sparseItem(s), shell);
      const auto dc = runStage(name, 2.0, denseItem(s), shell);
      const Mesh& sm = *sc->outputs().at("mesh").mesh;
      const Mesh& dm = *dc->outputs().at("mesh").mesh;
      expectSameMesh(dm, sm, name);
      for (const char* c : {"triangles", "vertices", "transverse_cells", "ambiguous_cells"})
        EXPECT_EQ(sc->counters().at(c), dc->counters().at(c)) << name << " " << c;
      EXPECT_GT(sc->counters().at("sparse_bricks_visited"), 0) << name;
      EXPECT_EQ(dc->counters().at("sparse_bricks_visited"), 0) << name;
      EXPECT_LT(sc->counters().at("cells_visited"), dc->counters().at("cells_visited")) << name;
      EXPECT_TRUE(sc->warnings().empty()) << name;
    }
  }
}

TEST(SparseExtractStages, ThresholdOutsideTheSamplesWarnsAsTheDensePathDoes) {
  const SparseVolume s = fogWithTiles();  // samples 0 ... 5 (the 5 only in inactive tiles)
  for (const char* name : {"iso.marching_cubes", "iso.fast"})
    for (const double tau : {4.9, 5.5, -1.0}) {
      const auto sc = runStage(name, tau, sparseItem(s));
      const auto dc = runStage(name, tau, denseItem(s));
      EXPECT_EQ(sc->warnings(), dc->warnings()) << name << " " << tau;
    }
  io::initVdb();
  const auto ec =
      runStage("iso.fast", 0.5, sparseItem(wrapGrid(openvdb::FloatGrid::ConstPtr(openvdb::FloatGrid::create(1.f)))));
  ASSERT_EQ(ec->warnings().size(), 1u);
  EXPECT_NE(ec->warnings()[0].find("no active voxels"), std::string::npos);
  EXPECT_EQ(ec->outputs().at("mesh").mesh->numTriangles(), 0u);
}
