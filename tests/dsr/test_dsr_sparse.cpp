// Direct surface rendering and the intersection buffer on sparse volumes (engine/dsr/sparse_cells.h):
// the image, byte for byte, and the counters of the dense render of the densified box, for both
// intersection rules and both traversals, on a level-set sphere, a fog volume whose inactive
// tiles hold different values, and a uint8 grid; then through dsr.render / cut.buffer against the
// same stages on the densified box read from NRRD.
#include <gtest/gtest.h>
#include <openvdb/tools/LevelSetSphere.h>

#include <cstring>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>

#include "core/sparse_volume.h"
#include "core/sparse_volume_vdb.h"
#include "driver/config_test_util.h"
#include "dsr/dsr.h"
#include "io/nrrd_reader.h"
#include "io/vdb_grid.h"
#include "io/vdb_io.h"
#include "volren/volren_test_util.h"

using namespace voxlab;
using namespace voxlab::dsr;

namespace {

/// openvdb::tools::createLevelSetSphere off the lattice (centre not on a voxel), half width 3.
SparseVolume levelSetSphere() {
  io::initVdb();
  return wrapGrid(openvdb::FloatGrid::ConstPtr(
      openvdb::tools::createLevelSetSphere<openvdb::FloatGrid>(13.3f, openvdb::Vec3f(1.7f, -2.2f, 0.4f), 1.0f, 3.0f)));
}

/// A fog volume (background 0) whose active box holds inactive 8³ tiles of 0.2 and 0.8 and an
/// active 8³ tile of 1 beside leaves with a ramp: tile faces are surfaces at τ = 0.5, and the
/// box starts off the leaf lattice at negative coordinates.
SparseVolume fogWithTiles() {
  io::initVdb();
  auto g = openvdb::FloatGrid::create(0.0f);
  g->setTransform(openvdb::math::Transform::createLinearTransform(0.5));
  auto& t = g->tree();
  t.addTile(1, openvdb::Coord(0, 0, 0), 0.8f, false);
  t.addTile(1, openvdb::Coord(8, 0, 0), 0.2f, false);
  t.addTile(1, openvdb::Coord(0, 8, 0), 1.0f, true);
  t.addTile(1, openvdb::Coord(8, 8, 8), 0.6f, false);
  auto acc = g->getAccessor();
  for (int k = -5; k < 11; ++k)
    for (int j = 10; j < 19; ++j)
      for (int i = -3; i < 14; ++i) acc.setValue(openvdb::Coord(i, j, k), float(i + 3) / 16.0f);
  acc.setValueOn(openvdb::Coord(-3, -2, -5), 0.3f);  // corners of the active box
  acc.setValueOn(openvdb::Coord(19, 21, 17), 0.9f);
  return wrapGrid(openvdb::FloatGrid::ConstPtr(g));
}

/// A uint8 grid: a solid ball of 200 in a background of 10, voxel size 2, with a shell of 90.
SparseVolume uint8Ball() {
  io::initVdb();
  auto g = UInt8Grid::create(10);
  g->setTransform(openvdb::math::Transform::createLinearTransform(2.0));
  auto acc = g->getAccessor();
  for (int k = -12; k <= 12; ++k)
    for (int j = -12; j <= 12; ++j)
      for (int i = -12; i <= 12; ++i) {
        const int r2 = i * i + j * j + k * k;
        if (r2 <= 64) acc.setValueOn(openvdb::Coord(i, j, k), 200);
        else if (r2 <= 100) acc.setValueOn(openvdb::Coord(i, j, k), 90);
      }
  return wrapGrid(UInt8Grid::ConstPtr(g));
}

Volume<float> denseOf(const SparseVolume& s) { return toFloat(densify(s)); }

void expectSameCounters(const DsrStats& a, const DsrStats& b) {
  EXPECT_EQ(a.rays, b.rays);
  EXPECT_EQ(a.rays_in_box, b.rays_in_box);
  EXPECT_EQ(a.cells_visited, b.cells_visited);
  EXPECT_EQ(a.transverse_tested, b.transverse_tested);
  EXPECT_EQ(a.face_values, b.face_values);
  EXPECT_EQ(a.intersections, b.intersections);
  EXPECT_EQ(a.normals, b.normals);
  EXPECT_EQ(a.hit_pixels, b.hit_pixels);
  EXPECT_EQ(a.blocks_visited, b.blocks_visited);
  EXPECT_EQ(a.reflected_rays, b.reflected_rays);
  EXPECT_EQ(a.texture_samples, b.texture_samples);
  EXPECT_EQ(a.transverse_cells, b.transverse_cells);
  EXPECT_EQ(a.bit_volume_bytes, b.bit_volume_bytes);
}

/// Renders `s` sparse and densified with every rule and traversal from three views; every image
/// and geometry buffer must be the same bytes, every counter the same.
void expectSameRenders(const SparseVolume& s, double tau, DsrOptions o = {}) {
  const Volume<float> dense = denseOf(s);
  const SparseCells cells = sparseCells(std::make_shared<const SparseVolume>(s));
  ASSERT_EQ(cells.frame().n[0], dense.nx());
  EXPECT_EQ(cells.lo, dense.range().first);
  EXPECT_EQ(cells.hi, dense.range().second);
  o.threshold = tau;
  const TransverseBits dbits(dense, {tau}), sbits(cells, {tau});
  ASSERT_EQ(dbits.bytes(), sbits.bytes());
  EXPECT_EQ(std::memcmp(dbits.words(), sbits.words(), dbits.bytes()), 0) << "the bit volumes differ";
  EXPECT_GT(dbits.count(), 0u);
  EXPECT_GT(sbits.blocksExamined(), 0u);
  // The blocks layout (one 512-bit line per non-empty 8³ block): the same cells, from the
  // sparse build as from the dense one, and the same set as the flat rows.
  const TransverseBits dlines(dense, {tau}, Traversal::blocks), slines(cells, {tau}, Traversal::blocks);
  EXPECT_TRUE(dlines == slines) << "the block lines differ";
  EXPECT_EQ(dlines.count(), dbits.count());
  EXPECT_GT(slines.blocksExamined(), 0u);
  for (int64_t k = 0; k + 1 < dense.nz(); ++k)
    for (int64_t j = 0; j + 1 < dense.ny(); ++j)
      for (int64_t i = 0; i + 1 < dense.nx(); ++i)
        ASSERT_EQ(dlines.test(i, j, k), dbits.test(i, j, k)) << "cell " << i << "," << j << "," << k;
  for (const Vec3 angles : {Vec3{0, 0, 0}, Vec3{90, 0, 0}, Vec3{31, 47, 12}})
    for (const Intersection mode : {Intersection::linear, Intersection::exact})
      for (const Traversal trav : {Traversal::plain, Traversal::blocks}) {
        SCOPED_TRACE(testing::Message() << "view " << angles.x << "," << angles.y << "," << angles.z << " exact "
                                        << (mode == Intersection::exact) << " blocks " << (trav == Traversal::blocks));
        o.intersection = mode;
        o.traversal = trav;
        const Camera cam = Camera::fromAngles(angles, dense.worldMin(), dense.worldMax(), 48, 40);
        DsrStats ds, ss;
        const RenderResult d = render(dense, dbits, cam, o, &ds);
        const RenderResult r = render(cells, sbits, cam, o, &ss);
        EXPECT_TRUE(testutil::sameBytes(d.image, r.image));
        EXPECT_TRUE(testutil::sameBytes(d.geometry, r.geometry));
        expectSameCounters(ds, ss);
        EXPECT_GT(ss.hit_pixels, 0u);
        EXPECT_EQ(ds.slot_table_bytes, 0u);
        EXPECT_EQ(ss.slot_table_bytes, cells.bytes());
        if (trav != Traversal::blocks) continue;
        DsrStats dl, sl;  // blocks traversal over the lines: the same pixels and steps
        const RenderResult dlr = render(dense, dlines, cam, o, &dl);
        const RenderResult slr = render(cells, slines, cam, o, &sl);
        EXPECT_TRUE(testutil::sameBytes(d.image, dlr.image));
        EXPECT_TRUE(testutil::sameBytes(d.image, slr.image));
        EXPECT_TRUE(testutil::sameBytes(d.geometry, slr.geometry));
        expectSameCounters(dl, sl);
        EXPECT_EQ(dl.cells_visited, ds.cells_visited);
        EXPECT_EQ(dl.blocks_visited, ds.blocks_visited);
        EXPECT_EQ(dl.bit_volume_bytes, dlines.bytes());
      }
}

}  // namespace

TEST(DsrSparse, LevelSetSphereRendersAsItsDensifiedBox) {
  const SparseVolume s = levelSetSphere();
  expectSameRenders(s, 0.0);
  expectSameRenders(s, 1.25);  // inside the band, off zero
}

TEST(DsrSparse, FogTilesOfDifferentValuesRenderAsTheirDensifiedBox) {
  const SparseVolume s = fogWithTiles();
  expectSameRenders(s, 0.5);
  expectSameRenders(s, 0.25);
}

TEST(DsrSparse, Uint8GridRendersAsItsDensifiedBox) { expectSameRenders(uint8Ball(), 150); }

// Planes, mirrors and texture read the same frame and the same tracer: nothing differs either.
TEST(DsrSparse, PlanesMirrorsAndTextureMatchTheDenseRender) {
  const SparseVolume s = levelSetSphere();
  const Volume<float> dense = denseOf(s);
  DsrOptions o;
  const Vec3 c = (dense.worldMin() + dense.worldMax()) * 0.5;
  o.planes = {{normalize(Vec3{1, 0.2, 0}), -dot(normalize(Vec3{1, 0.2, 0}), c)}};
  o.mirrors = {Mirror{2, -1, {1, 0.8, 0.6}, 0.7}, Mirror{0, 1, {1, 1, 1}, 0.5}};
  o.texture = &dense;
  o.texture_lo = -3;
  o.texture_hi = 3;
  expectSameRenders(s, 0.0, o);
}

TEST(DsrSparse, IntersectionBufferMatchesTheDenseBuffer) {
  for (const SparseVolume& s : {levelSetSphere(), fogWithTiles()}) {
    const Volume<float> dense = denseOf(s);
    const SparseCells cells = sparseCells(std::make_shared<const SparseVolume>(s));
    BufferOptions o;
    o.thresholds = s.isLevelSet() ? std::vector<double>{-1, 0, 1.5} : std::vector<double>{0.25, 0.5, 0.7};
    for (const Intersection mode : {Intersection::linear, Intersection::exact}) {
      o.intersection = mode;
      const Camera cam = Camera::fromAngles({20, 35, 0}, dense.worldMin(), dense.worldMax(), 40, 40);
      DsrStats ds, ss;
      const IntersectionBuffer d = castBuffer(dense, cam, o, &ds);
      const IntersectionBuffer b = castBuffer(cells, cam, o, &ss);
      EXPECT_EQ(d.offsets, b.offsets);
      ASSERT_EQ(d.entries.size(), b.entries.size());
      EXPECT_GT(b.entries.size(), 0u);
      EXPECT_EQ(std::memcmp(d.entries.data(), b.entries.data(), d.entries.size() * sizeof(BufferEntry)), 0);
      expectSameCounters(ds, ss);
      EXPECT_GT(ss.leaf_slots, 0u);
    }
  }
}

TEST(DsrSparse, EmptyAndFlatGridsAreRefusedWithAMessage) {
  io::initVdb();
  const SparseVolume empty = wrapGrid(openvdb::FloatGrid::ConstPtr(openvdb::FloatGrid::create(1.0f)));
  EXPECT_THROW(sparseCells(std::make_shared<const SparseVolume>(empty)), InputError);
  auto g = openvdb::FloatGrid::create(0.0f);
  g->tree().setValueOn(openvdb::Coord(0, 0, 0), 1.0f);
  g->tree().setValueOn(openvdb::Coord(5, 5, 0), 1.0f);  // one voxel thick in z
  const SparseCells flat = sparseCells(std::make_shared<const SparseVolume>(wrapGrid(openvdb::FloatGrid::ConstPtr(g))));
  try {
    (void)TransverseBits(flat, {0.5});
    FAIL() << "a box one voxel thick has no cells";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("at least 2 voxels"), std::string::npos) << e.what();
  }
}

// The stages: a sparse source.vdb into dsr.render and cut.buffer gives the images (EXR, lossless)
// and counters of the same stages on the densified box read from NRRD, with no densify columns.
TEST(DsrSparse, StagesOnASparseSourceEqualTheDenseStages) {
  namespace fs = std::filesystem;
  const fs::path dir = testutil::freshDir("dsr_sparse", "data");
  const SparseVolume s = fogWithTiles();
  io::writeSparseVdb(s, (dir / "fog.vdb").string(), "fog");
  io::writeNrrd(densify(s), (dir / "fog.nrrd").string(), false);
  const std::string steps =
      "steps:\n"
      "  - {stage: dsr.render, label: d, params: {threshold: 0.5, width: 40, height: 32, view: [30, 40, 0], "
      "intersection: exact, traversal: blocks, mirrors: [-z]}}\n"
      "  - {stage: cut.buffer, label: b, params: {thresholds: [0.25, 0.5], width: 40, height: 32}}\n"
      "  - {stage: cut.planes, label: p, params: {thresholds: [0.5], width: 40, height: 32, planes: [1, 0, 0, 0]}}\n"
      "outputs: {images: exr}\nrepeats: 1\n";
  auto run = [&](const std::string& stage, const std::string& file, const std::string& name) {
    return testutil::runYaml("experiment: tests/dsr_sparse\ndatasets:\n  fog: {stage: " + stage +
                                 ", params: {path: " + (dir / file).string() + "}}\n" + steps,
                             "dsr_sparse", name);
  };
  const auto sp = run("source.vdb", "fog.vdb", "sparse");
  const auto dn = run("source.nrrd", "fog.nrrd", "dense");
  ASSERT_EQ(sp.rows.size(), 1u);
  ASSERT_EQ(sp.cell(0, "status"), "ok") << sp.cell(0, "message");
  ASSERT_EQ(dn.cell(0, "status"), "ok") << dn.cell(0, "message");
  for (const std::string col : {"d.rays_in_box", "d.cells_visited", "d.transverse_tested", "d.intersections",
                                "d.hit_pixels", "d.transverse_cells", "d.blocks_visited", "d.reflected_rays",
                                "b.entries", "b.cells_visited", "p.entries", "p.drawn_pixels"})
    EXPECT_EQ(sp.cell(0, col), dn.cell(0, col)) << col;
  EXPECT_GT(testutil::num(sp, 0, "d.hit_pixels"), 0);
  EXPECT_GT(testutil::num(sp, 0, "d.leaf_slots"), 0);
  EXPECT_EQ(testutil::num(dn, 0, "d.leaf_slots"), 0);
  for (const std::string col : {"d.densify_bytes", "b.densify_bytes", "p.densify_bytes"})  // read sparse: no copy
    EXPECT_TRUE(sp.cell(0, col) == "" || sp.cell(0, col) == "0") << col << " = " << sp.cell(0, col);
  auto bytes = [](const fs::path& p) {
    std::ifstream f(p, std::ios::binary);
    return std::string(std::istreambuf_iterator<char>(f), {});
  };
  const fs::path so = dir.parent_path() / "sparse" / "out" / "images",
                 dd = dir.parent_path() / "dense" / "out" / "images";
  int compared = 0;
  for (const auto& e : fs::directory_iterator(so)) {
    const fs::path twin = dd / e.path().filename();
    ASSERT_TRUE(fs::exists(twin)) << twin;
    EXPECT_EQ(bytes(e.path()), bytes(twin)) << e.path().filename();
    ++compared;
  }
  EXPECT_EQ(compared, 4);  // d.image, d.geometry, b.image, p.image
}
