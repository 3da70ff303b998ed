// The acceleration traversals of thesis §2.4-2.5 and iso.fast against brute-force marching cubes:
// identical meshes (the shared tiler), the counter claims (index visits exactly the transverse
// cells on 8-bit data, the octree fewer cells than brute force, BONO node counts as the thesis's
// place[] loop), the ambiguity sub-cases, and iso.fast's thread-count independence.
#include <gtest/gtest.h>
#include <tbb/global_control.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstring>
#include <random>
#include <tuple>
#include <vector>

#include "core/cpu.h"
#include "isosurface/cell_index.h"
#include "isosurface/chain_of_cubes.h"
#include "isosurface/fast.h"
#include "isosurface/fast_cells.h"
#include "isosurface/inside_bits.h"
#include "isosurface/marching_cubes.h"
#include "isosurface/mc33.h"
#include "isosurface/mc_subcases.h"
#include "isosurface/mc_tables.h"
#include "isosurface/octree.h"
#include "isosurface/tiler_impl.h"
#include "io/io_test_util.h"
#include "io/raw_reader.h"
#include "io/volume_io.h"
#include "metrics/mesh_topology.h"

using namespace voxlab;

// What this file takes from the metrics (voxlab::metrics).
using voxlab::metrics::meshTopology;
using namespace voxlab::isosurface;

namespace {

template <class T>
Volume<T> noise(int64_t n, uint32_t seed, double lo, double hi) {
  Volume<T> v(n, n + 1, n + 2);
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(lo, hi);
  for (auto& x : v.values()) x = T(u(rng));
  return v;
}

Volume<float> sphere(int64_t n, double r) {
  Volume<float> v(n, n, n);
  const double c = 0.5 * double(n - 1);
  for (int64_t k = 0; k < n; ++k)
    for (int64_t j = 0; j < n; ++j)
      for (int64_t i = 0; i < n; ++i)
        v.at(i, j, k) = float(r - std::sqrt((i - c) * (i - c) + (j - c) * (j - c) + (k - c) * (k - c)));
  return v;
}

void expectSameMesh(const Mesh& a, const Mesh& b) {
  EXPECT_EQ(a.positions, b.positions);
  EXPECT_EQ(a.normals, b.normals);
  EXPECT_EQ(a.triangles, b.triangles);
}

/// @brief The same surface in the same triangle order, whatever the vertex numbering: equal counts,
/// and every triangle corner at the same position with the same normal.
void expectSameSurface(const Mesh& a, const Mesh& ref) {
  ASSERT_EQ(a.numVertices(), ref.numVertices());
  ASSERT_EQ(a.numTriangles(), ref.numTriangles());
  ASSERT_EQ(a.normals.size(), ref.normals.size());
  size_t bad = 0;
  for (size_t c = 0; c < a.triangles.size(); ++c) {
    const uint32_t u = a.triangles[c], v = ref.triangles[c];
    // Bit for bit: a NaN sample gives the same NaN on both sides.
    bad += std::memcmp(&a.positions[3 * u], &ref.positions[3 * v], 3 * sizeof(float)) != 0;
    if (!a.normals.empty()) bad += std::memcmp(&a.normals[3 * u], &ref.normals[3 * v], 3 * sizeof(float)) != 0;
  }
  EXPECT_EQ(bad, 0u);
}

/// Triangles as sorted position triples, rotated to start at the smallest corner: the same
/// surface whatever the vertex numbering.
std::vector<std::array<float, 9>> canonicalTriangles(const Mesh& m) {
  std::vector<std::array<float, 9>> out;
  for (size_t t = 0; t < m.numTriangles(); ++t) {
    std::array<std::array<float, 3>, 3> p;
    for (int c = 0; c < 3; ++c)
      for (int d = 0; d < 3; ++d) p[size_t(c)][size_t(d)] = m.positions[3 * m.triangles[3 * t + size_t(c)] + size_t(d)];
    const size_t s = size_t(std::min_element(p.begin(), p.end()) - p.begin());
    std::array<float, 9> q;
    for (int c = 0; c < 3; ++c)
      for (int d = 0; d < 3; ++d) q[size_t(3 * c + d)] = p[(s + size_t(c)) % 3][size_t(d)];
    out.push_back(q);
  }
  std::sort(out.begin(), out.end());
  return out;
}

Vec3 edgeMid(int e) {
  const auto& ev = kMcEdgeVertices[size_t(e)];
  Vec3 p;
  for (int v : ev)
    for (int d = 0; d < 3; ++d) p[d] += 0.5 * kMcVertexOffset[size_t(v)][size_t(d)];
  return p;
}

Vec3 areaVector(const int8_t* edges, int ntri) {
  Vec3 s;
  for (int t = 0; t < ntri; ++t)
    s += cross(edgeMid(edges[3 * t + 1]) - edgeMid(edges[3 * t]), edgeMid(edges[3 * t + 2]) - edgeMid(edges[3 * t]));
  return s;
}

const McOptions::Ambiguity kModes[] = {McOptions::Ambiguity::none, McOptions::Ambiguity::facial,
                                       McOptions::Ambiguity::asymptotic, McOptions::Ambiguity::mc33};

}  // namespace

TEST(McSubcases, AmbiguousFacesAreTheDiagonalOnes) {
  // Case 5 (vertices 0 and 2 inside) has no diagonal face; case 9 (0 and 3) has face z=0.
  EXPECT_EQ(mcAmbiguousFaces(0x05), 0);
  EXPECT_EQ(mcAmbiguousFaces(0x09), 1 << 4);
  EXPECT_EQ(mcAmbiguousFaces(105), 0x3f);  // the checkerboard: all six faces
  for (int c = 0; c < 256; ++c) EXPECT_EQ(mcAmbiguousFaces(uint8_t(c)), mcAmbiguousFaces(uint8_t(255 - c))) << c;
}

TEST(McSubcases, TracedTilingsMatchTheTableWhereNothingIsAmbiguous) {
  const auto& table = mcCaseTable();
  for (int c = 1; c < 255; ++c) {
    if (mcAmbiguousFaces(uint8_t(c))) continue;
    SCOPED_TRACE(c);
    const McSubcase sc = mcTraceSubcase(uint8_t(c), 0);
    // Same edge points, same orientation (area vectors agree in direction; for cases whose
    // loops close inside, e.g. two opposite corners, compare the per-loop sums via the total).
    uint16_t used = 0;
    EXPECT_EQ(sc.ncentres, 0);
    for (int t = 0; t < 3 * sc.ntri; ++t) used |= uint16_t(1u << sc.edges[t]);
    EXPECT_EQ(used, mcTransverseEdges(uint8_t(c)));
    const Vec3 a = areaVector(sc.edges, sc.ntri), b = areaVector(table[size_t(c)].edges, table[size_t(c)].ntri);
    if (length(b) > 1e-9) EXPECT_GT(dot(a, b), 0.0);
  }
}

TEST(McSubcases, ComplementaryDecisionsGiveOppositeOrientation) {
  // Case c with its inside corners connected on a face is the complement 255-c with them
  // separated there; the two tilings are the same surface, reversed.
  for (int c = 1; c < 255; ++c) {
    const uint8_t amb = mcAmbiguousFaces(uint8_t(c));
    if (!amb) continue;
    for (int m = 0; m < 64; ++m) {
      if (m & ~amb) continue;
      const McSubcase a = mcTraceSubcase(uint8_t(c), uint8_t(m));
      const McSubcase b = mcTraceSubcase(uint8_t(255 - c), uint8_t(amb & ~m));
      ASSERT_EQ(a.ntri, b.ntri) << c << " " << m;
      if (a.ncentres || b.ncentres) continue;  // centre fans: positions are not edge midpoints
      const Vec3 va = areaVector(a.edges, a.ntri), vb = areaVector(b.edges, b.ntri);
      EXPECT_NEAR(va.x, -vb.x, 1e-9);
      EXPECT_NEAR(va.y, -vb.y, 1e-9);
      EXPECT_NEAR(va.z, -vb.z, 1e-9);
    }
  }
}

TEST(Ambiguity, FaceDecisionsCloseTheSurfaceOnNoise) {
  for (uint32_t seed : {1u, 2u, 3u}) {
    const Volume<float> v = noise<float>(20, seed, 0, 1);
    McOptions o;
    o.shell = true;
    McStats plain_st;
    const auto plain = meshTopology(marchingCubes(v, 0.5, o, &plain_st));
    for (auto mode : {McOptions::Ambiguity::facial, McOptions::Ambiguity::asymptotic}) {
      o.ambiguity = mode;
      McStats st;
      const auto rep = meshTopology(marchingCubes(v, 0.5, o, &st));
      EXPECT_EQ(rep.boundary_edges, 0u) << seed;
      EXPECT_EQ(rep.nonmanifold_edges, 0u) << seed;
      EXPECT_EQ(rep.duplicate_triangles, 0u) << seed;
      EXPECT_EQ(rep.inconsistent_edges, 0u) << seed;
      EXPECT_GT(st.ambiguous_cells, 0u);
      EXPECT_EQ(st.transverse_cells, plain_st.transverse_cells);
      EXPECT_NE(st.triangles, plain_st.triangles);
    }
    o.ambiguity = McOptions::Ambiguity::none;
    EXPECT_EQ(plain_st.ambiguous_cells, 0u);
    // The library's plain table separates the inside corners of every ambiguous face (cases 61
    // and 111 retiled, see mc_tables.h), so it is closed too, but with another topology.
    EXPECT_EQ(plain.boundary_edges, 0u) << seed;
  }
}

TEST(Octree, NodeCountIsTheThesisFormula) {
  for (auto dims :
       {std::array<int64_t, 3>{256, 256, 113}, {2, 2, 2}, {3, 3, 3}, {33, 17, 5}, {64, 64, 64}, {65, 9, 130}}) {
    for (bool shell : {false, true}) {
      Volume<uint8_t> v(dims[0], dims[1], dims[2]);
      const BonoOctree t = BonoOctree::build(AnyVolume(v), shell);
      EXPECT_EQ(t.numNodes(), BonoOctree::thesisNodeCount(t.grid())) << dims[0] << "x" << dims[1] << "x" << dims[2];
      EXPECT_GT(t.numLeaves(), 0u);
    }
  }
  // The thesis's example: CThead with a shell is 258 x 258 x 115 points, ranges 256, 256, 113,
  // k = 8, so depth 9 (root plus levels for k = 8 ... 1).
  Volume<uint16_t> ct(256, 256, 113);
  const BonoOctree t = BonoOctree::build(AnyVolume(ct), true);
  EXPECT_EQ(t.depth(), 9);
  EXPECT_LT(t.bytes(), ct.bytes());  // "the space required never exceeds the size of the data set"
}

template <class T>
void expectTraversalsMatchBruteForce(const Volume<T>& v, double tau) {
  const AnyVolume av(v);
  for (bool shell : {false, true}) {
    const BonoOctree tree = BonoOctree::build(av, shell);
    const CellIndex index = CellIndex::build(av, shell, 256);
    for (auto mode : kModes) {
      SCOPED_TRACE(testing::Message() << "tau " << tau << " shell " << shell << " mode " << int(mode));
      McOptions o;
      o.shell = shell;
      o.ambiguity = mode;
      McStats mc, oc, ix, ch;
      OctreeQueryStats oq;
      IndexQueryStats iq;
      const Mesh ref = marchingCubes(v, tau, o, &mc);
      // The traversals tile on iso.fast's row passes: the same triangles in the same order,
      // vertices numbered by edge row.
      expectSameSurface(extractOctree(tree, av, tau, o, &oc, &oq), ref);
      expectSameSurface(extractIndexed(index, av, tau, o, &ix, &iq), ref);
      ChainOptions co;
      co.seed_mode = ChainOptions::Seeds::scan;
      expectSameSurface(extractChain(av, tau, o, co, &ch), ref);
      EXPECT_EQ(oc.transverse_cells, mc.transverse_cells);
      EXPECT_EQ(ix.transverse_cells, mc.transverse_cells);
      EXPECT_EQ(ch.transverse_cells, mc.transverse_cells);
      EXPECT_LE(oc.cells_visited, mc.cells_visited);
      EXPECT_EQ(oq.candidate_cells, oc.cells_visited);
      EXPECT_EQ(iq.candidate_cells, ix.cells_visited);
      // Fully indexed integer data: the candidates are exactly the transverse cells.
      if (index.full()) EXPECT_EQ(ix.cells_visited, mc.transverse_cells);
      // Chain of cubes examines only transverse cells once tracking (scan seeds examine all).
      EXPECT_EQ(ch.cells_visited, mc.transverse_cells);
    }
  }
}

TEST(Traversals, IdenticalMeshesOnNoiseAndSpheres) {
  const Volume<uint8_t> n8 = noise<uint8_t>(14, 7, 0, 256);
  for (double tau : {0.0, 1.0, 99.5, 128.0, 200.0, 255.0, 300.0}) expectTraversalsMatchBruteForce(n8, tau);
  const Volume<float> nf = noise<float>(12, 8, -1, 1);
  for (double tau : {-0.5, 0.0, 0.25}) expectTraversalsMatchBruteForce(nf, tau);
  const Volume<uint16_t> n12 = noise<uint16_t>(12, 9, 0, 4096);
  for (double tau : {400.0, 2047.5}) expectTraversalsMatchBruteForce(n12, tau);
  expectTraversalsMatchBruteForce(sphere(24, 9.5), 0.0);
}

TEST(Traversals, IdenticalMeshesOnThinAndWideGrids) {
  // One cell per row (the index query's row of a cell number is then the number itself) and rows
  // of three mask words (runs of octree leaves crossing word boundaries).
  for (const Index3 d : {Index3{2, 9, 7}, Index3{150, 5, 4}, Index3{129, 3, 3}}) {
    Volume<uint8_t> v(d[0], d[1], d[2]);
    std::mt19937 rng{uint32_t(d[0])};
    std::uniform_int_distribution<int> u(0, 255);
    for (auto& x : v.values()) x = uint8_t(u(rng));
    for (double tau : {60.0, 128.0, 200.0}) expectTraversalsMatchBruteForce(v, tau);
  }
}

TEST(CellMask, SetRunEqualsSettingEachCell) {
  Volume<uint8_t> v(200, 4, 4);  // 199 x 3 x 3 cells
  const CellGrid g = CellGrid::of(v, false);
  std::mt19937 rng(7);
  for (int trial = 0; trial < 200; ++trial) {
    CellMask a(g), b(g);
    std::uniform_int_distribution<int64_t> ui(0, g.cx());
    int64_t i0 = ui(rng), i1 = ui(rng);
    if (i0 > i1) std::swap(i0, i1);
    a.setRun(i0, i1, 1, 1);
    for (int64_t i = i0; i < i1; ++i) b.set(i, 1, 1);
    for (int64_t i = 0; i < g.cx(); ++i) ASSERT_EQ(a.test(i, 1, 1), b.test(i, 1, 1)) << i0 << ".." << i1 << " at " << i;
    ASSERT_EQ(a.count(), uint64_t(i1 - i0));
    if (i0 == g.cx()) continue;
    b.clear();
    b.setInRow(2 + g.cy() * 1, i0);  // row j + cy k of cell (i0, 2, 1)
    EXPECT_TRUE(b.test(i0, 2, 1));
    EXPECT_EQ(b.count(), 1u);
  }
}

TEST(Index, FullIndexVisitsExactlyTheTransverseCellsOn8BitData) {
  // 8-bit sphere-like data (smooth, so most cells are far from any threshold).
  Volume<uint8_t> v(40, 40, 40);
  for (int64_t k = 0; k < 40; ++k)
    for (int64_t j = 0; j < 40; ++j)
      for (int64_t i = 0; i < 40; ++i)
        v.at(i, j, k) = uint8_t(std::clamp(
            255.0 - 12.0 * std::sqrt(double((i - 20) * (i - 20) + (j - 19) * (j - 19) + (k - 21) * (k - 21))), 0.0,
            255.0));
  const AnyVolume av(v);
  const CellIndex idx = CellIndex::build(av, false, 256);
  ASSERT_TRUE(idx.full());
  for (double tau = 0; tau <= 256; tau += 7.25) {
    McStats mc, ix;
    marchingCubes(v, tau, {}, &mc);
    extractIndexed(idx, av, tau, {}, &ix);
    EXPECT_EQ(ix.cells_visited, mc.transverse_cells) << tau;
  }
  // With fewer buckets than grey levels the index is a superset.
  const CellIndex coarse = CellIndex::build(av, false, 16);
  EXPECT_FALSE(coarse.full());
  McStats mc, ix;
  marchingCubes(v, 130, {}, &mc);
  extractIndexed(coarse, av, 130, {}, &ix);
  EXPECT_GT(ix.cells_visited, mc.transverse_cells);
  EXPECT_LT(ix.cells_visited, mc.cells_visited);
}

TEST(Octree, VisitsFewerCellsThanBruteForce) {
  const Volume<float> v = sphere(48, 15);
  const BonoOctree tree = BonoOctree::build(AnyVolume(v), true);
  McOptions o;
  o.shell = true;
  McStats mc, oc;
  OctreeQueryStats q;
  marchingCubes(v, 0, o, &mc);
  extractOctree(tree, AnyVolume(v), 0, o, &oc, &q);
  EXPECT_LT(oc.cells_visited * 4, mc.cells_visited);
  EXPECT_GE(oc.cells_visited, mc.transverse_cells);
  EXPECT_LT(q.nodes_visited, tree.numNodes());
}

TEST(ChainOfCubes, TracksOneSurfaceAndReportsWhatItMissed) {
  // Two separate spheres: a ray from the centre along +x finds only the one on the right.
  Volume<float> v(48, 24, 24);
  for (int64_t k = 0; k < 24; ++k)
    for (int64_t j = 0; j < 24; ++j)
      for (int64_t i = 0; i < 48; ++i) {
        const double d1 = std::sqrt((i - 12.0) * (i - 12.0) + (j - 11.5) * (j - 11.5) + (k - 11.5) * (k - 11.5));
        const double d2 = std::sqrt((i - 35.0) * (i - 35.0) + (j - 11.5) * (j - 11.5) + (k - 11.5) * (k - 11.5));
        v.at(i, j, k) = float(7.3 - std::min(d1, d2));
      }
  const AnyVolume av(v);
  ChainOptions co;  // ray
  McStats st, mc;
  ChainStats cs;
  const Mesh m = extractChain(av, 0, {}, co, &st, &cs);
  marchingCubes(v, 0, {}, &mc);
  EXPECT_EQ(cs.seed_cells, 1u);
  EXPECT_GT(st.transverse_cells, mc.transverse_cells / 3);
  EXPECT_LT(st.transverse_cells, mc.transverse_cells);
  EXPECT_EQ(meshTopology(m).components, 1u);
  EXPECT_TRUE(meshTopology(m).watertight);
  const CellMask reached = trackSurface(av, 0, false, co);
  EXPECT_EQ(reached.count(), cs.tracked_cells);
  const MissedReport rep = missedByTracking(av, 0, false, reached);
  EXPECT_EQ(rep.missed_components, 1u);
  EXPECT_EQ(rep.missed_cells + cs.tracked_cells, mc.transverse_cells);
  // A given seed on the left sphere's surface finds the left one.
  co.seed_mode = ChainOptions::Seeds::given;
  co.seeds = {{19, 11, 11}};
  ChainStats cl;
  extractChain(av, 0, {}, co, nullptr, &cl);
  EXPECT_EQ(cl.seed_cells, 1u);
  EXPECT_EQ(cl.tracked_cells + cs.tracked_cells, mc.transverse_cells);
}

/// Uniform noise in rows of three 64-bit words (131 samples), with a NaN sample and one at 0.5.
Volume<float> wideRowNoise(std::mt19937& rng) {
  Volume<float> f(131, 9, 7);
  std::uniform_real_distribution<double> u(0, 1);
  for (auto& x : f.values()) x = float(u(rng));
  f.at(64, 3, 3) = std::numeric_limits<float>::quiet_NaN();
  f.at(63, 4, 2) = 0.5f;
  return f;
}

TEST(Fast, SameTrianglesAsMarchingCubesAndIndependentOfThreads) {
  const Volume<float> nf = noise<float>(30, 11, 0, 1);
  const Volume<float> sp = sphere(40, 13.2);
  for (const Volume<float>* v : {&nf, &sp}) {
    for (auto mode : kModes) {
      for (bool shell : {false, true}) {
        FastOptions fo;
        fo.mc.shell = shell;
        fo.mc.ambiguity = mode;
        fo.chunk_slabs = 3;
        const Mesh ref = marchingCubes(*v, 0.5 * (v == &nf), fo.mc);
        Mesh one, two;
        FastStats s1, s2;
        {
          tbb::global_control c(tbb::global_control::max_allowed_parallelism, 1);
          one = fastExtract(AnyVolume(*v), 0.5 * (v == &nf), fo, &s1);
        }
        {
          tbb::global_control c(tbb::global_control::max_allowed_parallelism, 2);
          two = fastExtract(AnyVolume(*v), 0.5 * (v == &nf), fo, &s2);
        }
        expectSameMesh(one, two);
        expectSameSurface(one, ref);
        EXPECT_EQ(s1.mc.transverse_cells, s2.mc.transverse_cells);
        // Trimming examines no more cells than brute force.
        McStats mc;
        marchingCubes(*v, 0.5 * (v == &nf), fo.mc, &mc);
        EXPECT_LE(s1.mc.cells_visited, mc.cells_visited);
        EXPECT_EQ(s1.mc.transverse_cells, mc.transverse_cells);
      }
    }
  }
  // On the sphere, trimming skips most of the empty space.
  McStats mc;
  FastStats fs;
  marchingCubes(sp, 0, {}, &mc);
  fastExtract(AnyVolume(sp), 0, {}, &fs);
  EXPECT_LT(fs.mc.cells_visited * 2, mc.cells_visited);
}

TEST(Fast, SameSurfaceOnEveryVoxelTypeRowWidthAndFrame) {
  // Rows wider than one 64-bit word (with the shell the bits are offset by one), samples equal to
  // the threshold, NaN samples, a mirrored frame, mesh normals and the printed table.
  auto check = [](const AnyVolume& av, double tau, const McOptions& mo) {
    SCOPED_TRACE(testing::Message() << "type " << av.index() << " tau " << tau << " shell " << mo.shell << " ambiguity "
                                    << int(mo.ambiguity) << " normals " << int(mo.normals));
    FastOptions fo;
    fo.mc = mo;
    fo.chunk_slabs = 2;
    FastStats fs;
    McStats mc;
    const Mesh m = fastExtract(av, tau, fo, &fs);
    const Mesh ref = std::visit([&](const auto& v) { return marchingCubes(v, tau, mo, &mc); }, av);
    expectSameSurface(m, ref);
    EXPECT_TRUE(std::all_of(m.positions.begin(), m.positions.end(), [](float x) { return std::isfinite(x); }));
    EXPECT_EQ(fs.mc.transverse_cells, mc.transverse_cells);
    EXPECT_EQ(fs.mc.ambiguous_cells, mc.ambiguous_cells);
    EXPECT_EQ(fs.mc.interior_vertices, mc.interior_vertices);
    EXPECT_GT(m.numTriangles(), 0u);
  };
  std::mt19937 rng(3);
  const Volume<float> f = wideRowNoise(rng);
  Volume<uint8_t> b(130, 6, 5);
  Volume<int16_t> s(67, 5, 6);
  Volume<uint16_t> w(129, 5, 4);
  for (size_t n = 0; n < b.values().size(); ++n) b.values()[n] = uint8_t(rng() % 256);
  for (size_t n = 0; n < s.values().size(); ++n) s.values()[n] = int16_t(int(rng() % 4001) - 2000);
  for (size_t n = 0; n < w.values().size(); ++n) w.values()[n] = uint16_t(rng() % 65536);
  for (bool shell : {false, true}) {
    for (auto mode : kModes) {
      McOptions mo;
      mo.shell = shell;
      mo.ambiguity = mode;
      check(AnyVolume(f), 0.5, mo);
      check(AnyVolume(b), 128, mo);
      check(AnyVolume(b), 127.5, mo);
      check(AnyVolume(s), -3.2, mo);
      check(AnyVolume(w), 40000, mo);
    }
    McOptions mo;
    mo.shell = shell;
    mo.normals = McOptions::Normals::mesh;
    check(AnyVolume(f), 0.3, mo);
    mo.normals = McOptions::Normals::gradient;
    mo.table = McOptions::Table::thesis_printed;
    check(AnyVolume(b), 100, mo);
  }
  Volume<float> mirrored = f;
  mirrored.setSpacing({-1, 1, 2});
  check(AnyVolume(mirrored), 0.5, {});
  // Beyond the type's range: nothing inside, or everything inside (only the shell's caps).
  McOptions shell;
  shell.shell = true;
  check(AnyVolume(b), -5, shell);
  FastStats fs;
  EXPECT_EQ(fastExtract(AnyVolume(b), 300, {}, &fs).numTriangles(), 0u);
}

/// iso.fast with its SIMD passes (FastOptions::simd) against the scalar ones: the same mesh byte for
/// byte, the same counters, and at least `min_triangles` triangles.
void expectSimdEqualsScalar(const AnyVolume& av, double tau, McOptions::Ambiguity mode, bool shell,
                            uint64_t min_triangles) {
  FastOptions fo;
  fo.mc.ambiguity = mode;
  fo.mc.shell = shell;
  FastStats s1, s0;
  const Mesh simd = fastExtract(av, tau, fo, &s1);
  fo.simd = false;
  const Mesh scalar = fastExtract(av, tau, fo, &s0);
  expectSameMesh(simd, scalar);
  EXPECT_GE(simd.numTriangles(), min_triangles);
  EXPECT_EQ(s1.mc.cells_visited, s0.mc.cells_visited);
  EXPECT_EQ(s1.mc.transverse_cells, s0.mc.transverse_cells);
  EXPECT_EQ(s1.mc.ambiguous_cells, s0.mc.ambiguous_cells);
  EXPECT_EQ(s1.mc.interior_vertices, s0.mc.interior_vertices);
  EXPECT_EQ(s1.mc33.ambiguous_face_tests, s0.mc33.ambiguous_face_tests);
  EXPECT_EQ(s1.mc33.interior_tests, s0.mc33.interior_tests);
}

TEST(Fast, SimdAndScalarPassesGiveTheSameMeshByteForByte) {
  // The AVX-512 cell kernels and AVX2 vertex lanes against the scalar passes (FastOptions::simd):
  // rows of one to three words (the kernels' word loops and trims), every ambiguity mode (planned
  // cells hand control back to the scalar planner in mid-row), a NaN sample and values at tau.
  if (!cpuHasAvx512Gfni()) GTEST_SKIP() << "this CPU lacks AVX-512 VBMI / GFNI: only the scalar passes run";
  std::mt19937 rng(5);
  const Volume<float> f = wideRowNoise(rng);
  const Volume<float> sp = sphere(40, 13.2);
  Volume<uint16_t> w(70, 6, 5);
  for (size_t n = 0; n < w.values().size(); ++n) w.values()[n] = uint16_t(rng() % 65536);
  const std::tuple<AnyVolume, double> cases[] = {{AnyVolume(f), 0.5}, {AnyVolume(sp), 0.0}, {AnyVolume(w), 40000}};
  for (const auto& [av, tau] : cases) {
    for (auto mode : kModes) {
      for (bool shell : {false, true}) {
        SCOPED_TRACE(testing::Message() << "type " << av.index() << " ambiguity " << int(mode) << " shell " << shell);
        expectSimdEqualsScalar(av, tau, mode, shell, 1);
      }
    }
  }
}

TEST(Fast, SimdAndScalarPassesAgreeOnTheSharedVolumes) {
  // Real scans: CThead (uint16, tau 400), the MNI152 T1 head (uint8), the hydrogen field (float)
  // and the iron protein (uint8), with and without the shell, plain and MC33.
  if (!cpuHasAvx512Gfni()) GTEST_SKIP() << "this CPU lacks AVX-512 VBMI / GFNI: only the scalar passes run";
  REQUIRE_SHARED_VOLUMES(vols);
  io::RawOptions ro;
  ro.path = vols + "/cthead/CThead.%d";
  ro.nx = 256, ro.ny = 256, ro.nz = 113;
  ro.type = VoxelType::u16;
  ro.big_endian = true;
  const std::tuple<AnyVolume, double> cases[] = {{io::readRaw(ro), 400},
                                                 {io::readVolume(vols + "/mni152_t1.nii.gz"), 90},
                                                 {io::readVolume(vols + "/hydrogen.nrrd"), 0.1},
                                                 {io::readVolume(vols + "/ironprot.nrrd"), 40}};
  for (const auto& [av, tau] : cases) {
    for (auto mode : {McOptions::Ambiguity::none, McOptions::Ambiguity::mc33}) {
      for (bool shell : {false, true}) {
        SCOPED_TRACE(testing::Message() << "type " << av.index() << " tau " << tau << " mc33 "
                                        << (mode == McOptions::Ambiguity::mc33) << " shell " << shell);
        expectSimdEqualsScalar(av, tau, mode, shell, 1000);
      }
    }
  }
}

TEST(FastCells, CasesOfAWordAreCaseAtOfEachCell) {
  if (!cpuHasAvx512Gfni()) GTEST_SKIP() << "this CPU lacks AVX-512 VBMI / GFNI";
  std::mt19937_64 rng(9);
  for (int words : {1, 2, 3}) {
    std::vector<uint64_t> rows[4];
    for (auto& r : rows) {
      r.resize(size_t(words));
      for (auto& x : r) x = rng();
    }
    rows[2][0] = 0;  // a constant row beside varying ones
    const fast_internal::CellRowBits rb{{rows[0].data(), rows[1].data(), rows[2].data(), rows[3].data()}, words};
    for (int64_t wi = 0; wi < words; ++wi) {
      uint8_t cases[64];
      fast_internal::cellCasesAvx512(rb, wi, cases);
      auto next = [&](const std::vector<uint64_t>& a) {
        return (a[size_t(wi)] >> 1) | (wi + 1 < words ? a[size_t(wi + 1)] << 63 : 0);
      };
      const detail::CellWords q{rows[0][size_t(wi)], next(rows[0]), rows[1][size_t(wi)], next(rows[1]),
                                rows[2][size_t(wi)], next(rows[2]), rows[3][size_t(wi)], next(rows[3])};
      for (int s = 0; s < 64; ++s) EXPECT_EQ(unsigned(cases[s]), q.caseAt(s)) << "word " << wi << " cell " << s;
    }
  }
}

TEST(Fast, MaskedRowPassesEqualTheEdgeCacheTilerOnAnyCellSubset) {
  // The traversals hand a CellMask to iso.fast's row passes. A mask need not hold every transverse
  // cell (chain of cubes tracks one component): only the edges of masked cells get vertices.
  const Volume<float> v = noise<float>(70, 9, 0, 1);  // rows of more than one 64-bit word
  std::mt19937 rng(5);
  for (bool shell : {false, true}) {
    for (auto mode : kModes) {
      SCOPED_TRACE(testing::Message() << "shell " << shell << " mode " << int(mode));
      McOptions o;
      o.shell = shell;
      o.ambiguity = mode;
      Mesh ref;
      detail::CellTiler<float> tiler(v, 0.5, o, ref);
      CellMask mask(tiler.grid());
      for (int64_t k = 0; k < mask.cz(); ++k)
        for (int64_t j = 0; j < mask.cy(); ++j)
          for (int64_t i = 0; i < mask.cx(); ++i)
            if (rng() % 3 == 0 || (k < 4 && j < 5)) mask.set(i, j, k);
      McStats a, b;
      tiler.tileMask(mask, a);
      tiler.finish(a);
      const Mesh rows = detail::tileMaskRows(v, 0.5, o, mask, b);
      expectSameSurface(rows, ref);
      EXPECT_EQ(b.cells_visited, mask.count());
      EXPECT_EQ(b.transverse_cells, a.transverse_cells);
      EXPECT_EQ(b.ambiguous_cells, a.ambiguous_cells);
      EXPECT_EQ(b.interior_vertices, a.interior_vertices);
      // A superset mask (every transverse cell of the rows it touches, as octree and index
      // candidates are) may be tiled row by row: the same surface as the cell-by-cell masked run.
      CellMask super(tiler.grid());
      for (int64_t k = 0; k < mask.cz(); ++k)
        for (int64_t j = 0; j < mask.cy(); ++j)
          if ((j + 2 * k) % 5 != 0)  // leave whole rows out
            for (int64_t i = 0; i < mask.cx(); ++i) {
              const uint8_t cs = tiler.caseOf(i, j, k);
              if ((cs != 0 && cs != 255) || rng() % 4 == 0) super.set(i, j, k);
            }
      McStats c, d;
      const Mesh cell_by_cell = detail::tileMaskRows(v, 0.5, o, super, c, false);
      const Mesh by_rows = detail::tileMaskRows(v, 0.5, o, super, d, true);
      expectSameMesh(by_rows, cell_by_cell);
      EXPECT_EQ(c.cells_visited, d.cells_visited);
      EXPECT_EQ(c.transverse_cells, d.transverse_cells);
      EXPECT_EQ(c.ambiguous_cells, d.ambiguous_cells);
      EXPECT_EQ(c.interior_vertices, d.interior_vertices);
    }
  }
}

TEST(Mc33Mode, TheSharedTilerReproducesTheStandaloneMc33) {
  // The tiler's ambiguity: mc33 and isosurface::mc33() are two implementations around one
  // per-cell tiling (mc33TileCell): the same surface, vertex for vertex.
  for (uint32_t seed : {4u, 5u}) {
    const Volume<float> v = noise<float>(24, seed, 0, 1);
    for (bool shell : {false, true}) {
      McOptions o;
      o.shell = shell;
      o.ambiguity = McOptions::Ambiguity::mc33;
      Mc33Options mo;
      mo.shell = shell;
      McStats st;
      Mc33Stats ms;
      const Mesh a = marchingCubes(v, 0.5, o, &st);
      const Mesh b = mc33(v, 0.5, mo, &ms);
      EXPECT_EQ(canonicalTriangles(a), canonicalTriangles(b));
      EXPECT_EQ(a.numVertices(), b.numVertices());
      EXPECT_EQ(st.interior_vertices, ms.interior_vertices);
      EXPECT_GT(st.interior_vertices, 0u);
      if (shell) {
        const auto rep = meshTopology(a);
        EXPECT_TRUE(rep.watertight);
        EXPECT_TRUE(rep.manifold);
        EXPECT_TRUE(rep.oriented);
      }
    }
  }
}
