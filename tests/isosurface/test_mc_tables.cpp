// The marching-cubes case table: inferred numbering against Tables 2.1-2.3, derivation by group
// closure, orientation, complement behaviour and face-by-face consistency of all 256 cases.
#include <gtest/gtest.h>

#include <algorithm>
#include <map>
#include <set>
#include <sstream>
#include <utility>
#include <vector>

#include "core/vec.h"
#include "isosurface/mc_tables.h"

using namespace voxlab;
using namespace voxlab::isosurface;

namespace {

using Tri = std::array<int, 3>;
using Seg = std::pair<int, int>;  // directed polygon edge between two cube-edge vertices

std::vector<Tri> tris(const McCase& c) {
  std::vector<Tri> v;
  for (int i = 0; i < c.ntri; ++i) v.push_back({c.edges[3 * i], c.edges[3 * i + 1], c.edges[3 * i + 2]});
  return v;
}

bool inside(int c, int v) { return (c >> v) & 1; }

Vec3 corner(int v) {
  const auto& o = kMcVertexOffset[size_t(v)];
  return {double(o[0]), double(o[1]), double(o[2])};
}

Vec3 edgeMid(int e) { return (corner(kMcEdgeVertices[size_t(e)][0]) + corner(kMcEdgeVertices[size_t(e)][1])) * 0.5; }

/// Triangle (at edge midpoints) is counter-clockwise seen from outside: for each of its three
/// edges, the normal has a positive component from the inside corner to the outside corner.
bool orientedOutward(int c, const Tri& t) {
  const Vec3 n = cross(edgeMid(t[1]) - edgeMid(t[0]), edgeMid(t[2]) - edgeMid(t[0]));
  for (int e : t) {
    const int a = kMcEdgeVertices[size_t(e)][0], b = kMcEdgeVertices[size_t(e)][1];
    if (inside(c, a) == inside(c, b)) return false;
    const Vec3 out = inside(c, a) ? corner(b) - corner(a) : corner(a) - corner(b);
    if (dot(n, out) <= 0) return false;
  }
  return true;
}

/// Directed boundary of the tiling of one cell (edges not cancelled by a reversed twin).
std::set<Seg> boundary(const McCase& c) {
  std::set<Seg> b;
  for (const Tri& t : tris(c))
    for (int i = 0; i < 3; ++i) {
      Seg s{t[size_t(i)], t[size_t((i + 1) % 3)]};
      auto rev = b.find({s.second, s.first});
      if (rev != b.end()) b.erase(rev);
      else b.insert(s);
    }
  return b;
}

bool edgeOnFace(int e, int axis, int side) {
  for (int v : kMcEdgeVertices[size_t(e)])
    if (kMcVertexOffset[size_t(v)][size_t(axis)] != side) return false;
  return true;
}

std::set<Seg> faceSegments(const McCase& c, int axis, int side) {
  std::set<Seg> out;
  for (const Seg& s : boundary(c))
    if (edgeOnFace(s.first, axis, side) && edgeOnFace(s.second, axis, side)) out.insert(s);
  return out;
}

int edgeBetween(int a, int b) {
  for (int e = 0; e < 12; ++e) {
    const auto& ev = kMcEdgeVertices[size_t(e)];
    if ((ev[0] == a && ev[1] == b) || (ev[0] == b && ev[1] == a)) return e;
  }
  return -1;
}

/// Vertices of face (axis, side) in the order v, v+u, v+w, v+u+w (diagonals 0-3 and 1-2).
std::vector<int> faceVertices(int axis, int side) {
  std::vector<int> f;
  for (int v = 0; v < 8; ++v)
    if (kMcVertexOffset[size_t(v)][size_t(axis)] == side) f.push_back(v);
  return f;
}

bool ambiguousFace(int c, int axis, int side) {
  const auto f = faceVertices(axis, side);
  return inside(c, f[0]) == inside(c, f[3]) && inside(c, f[1]) == inside(c, f[2]) && inside(c, f[0]) != inside(c, f[1]);
}

bool hasAmbiguousFace(int c) {
  for (int axis = 0; axis < 3; ++axis)
    for (int side = 0; side < 2; ++side)
      if (ambiguousFace(c, axis, side)) return true;
  return false;
}

/// On an ambiguous face each segment cuts off one corner (the common vertex of its two edges).
/// True if some ambiguous face has a segment cutting off an outside corner, i.e. the tiling
/// joins the two inside vertices across that face.
bool joinsInsideOnAmbiguousFace(int c, const McCase& t) {
  for (int axis = 0; axis < 3; ++axis)
    for (int side = 0; side < 2; ++side) {
      if (!ambiguousFace(c, axis, side)) continue;
      for (const Seg& s : faceSegments(t, axis, side)) {
        const auto& p = kMcEdgeVertices[size_t(s.first)];
        const auto& q = kMcEdgeVertices[size_t(s.second)];
        const int common = (p[0] == q[0] || p[0] == q[1]) ? p[0] : p[1];
        if (!inside(c, common)) return true;
      }
    }
  return false;
}

/// Checks every case against every neighbour across each face; returns the cases involved in
/// at least one mismatch (both sides of the pair).
std::set<int> inconsistentCases(const std::array<McCase, 256>& table, std::set<Seg>* bad_pairs = nullptr) {
  std::set<int> bad;
  for (int c = 0; c < 256; ++c)
    for (int axis = 0; axis < 3; ++axis) {
      // Face axis = 1 of c is face axis = 0 of c2; vertex v maps to v ^ (1 << axis).
      const int flip = 1 << axis;
      const auto fv = faceVertices(axis, 1);
      const std::set<Seg> segs = faceSegments(table[size_t(c)], axis, 1);
      std::set<Seg> expected;  // the neighbour must traverse the same segments backwards
      for (const Seg& s : segs) {
        const auto& p = kMcEdgeVertices[size_t(s.first)];
        const auto& q = kMcEdgeVertices[size_t(s.second)];
        expected.insert({edgeBetween(q[0] ^ flip, q[1] ^ flip), edgeBetween(p[0] ^ flip, p[1] ^ flip)});
      }
      for (int c2 = 0; c2 < 256; ++c2) {
        bool compatible = true;
        for (int v : fv) compatible = compatible && inside(c, v) == inside(c2, v ^ flip);
        if (!compatible) continue;
        if (faceSegments(table[size_t(c2)], axis, 0) != expected) {
          bad.insert(c);
          bad.insert(c2);
          if (bad_pairs) bad_pairs->insert({c, c2});
        }
      }
    }
  return bad;
}

std::set<int> orbitOf(const McDerivedTable& t, int base) {
  std::set<int> s;
  for (int c = 0; c < 256; ++c)
    if (t.origins[size_t(c)].base_case == base) s.insert(c);
  return s;
}

std::string list(const std::set<int>& s) {
  std::ostringstream os;
  for (int c : s) os << c << ' ';
  return os.str();
}

}  // namespace

TEST(McTable, TransformsAreCubeSymmetries) {
  std::set<std::array<int, 8>> group;
  group.insert({0, 1, 2, 3, 4, 5, 6, 7});
  for (McTransform t : kMcTransforms) {
    const auto vm = mcTransformVertexMap(t);
    std::set<int> image(vm.begin(), vm.end());
    ASSERT_EQ(image.size(), 8u) << mcTransformName(t);
    for (const auto& ev : kMcEdgeVertices)  // cube edges go to cube edges
      EXPECT_GE(edgeBetween(vm[size_t(ev[0])], vm[size_t(ev[1])]), 0) << mcTransformName(t);
    // Linear part on centred coordinates: columns = images of the three axis steps.
    Vec3 col[3];
    for (int a = 0; a < 3; ++a) col[a] = corner(vm[size_t(1 << a)]) - corner(vm[0]);
    const double det = dot(col[0], cross(col[1], col[2]));
    EXPECT_EQ(det, mcTransformIsReflection(t) ? -1.0 : 1.0) << mcTransformName(t);
    // Order 4 for rotations (about the axis whose coordinate bit they keep), 2 for reflections.
    std::array<int, 8> p{0, 1, 2, 3, 4, 5, 6, 7};
    int order = 0;
    do {
      for (int& x : p) x = vm[size_t(x)];
      ++order;
    } while (p != std::array<int, 8>{0, 1, 2, 3, 4, 5, 6, 7});
    EXPECT_EQ(order, mcTransformIsReflection(t) ? 2 : 4) << mcTransformName(t);
    // Case-bit form agrees with the vertex map.
    for (int c = 0; c < 256; ++c) {
      int expect = 0;
      for (int v = 0; v < 8; ++v)
        if (inside(c, v)) expect |= 1 << vm[size_t(v)];
      EXPECT_EQ(mcApplyTransform(uint8_t(c), t), expect);
    }
  }
  // Transpositions are the coordinate mirrors i ^ 4 (xy), i ^ 1 (yz), i ^ 2 (zx).
  for (int v = 0; v < 8; ++v) {
    EXPECT_EQ(mcTransformVertexMap(McTransform::transXY)[size_t(v)], v ^ 4);
    EXPECT_EQ(mcTransformVertexMap(McTransform::transYZ)[size_t(v)], v ^ 1);
    EXPECT_EQ(mcTransformVertexMap(McTransform::transZX)[size_t(v)], v ^ 2);
  }
  // Rotations keep the coordinate of their axis.
  const McTransform rot[3] = {McTransform::rotX, McTransform::rotY, McTransform::rotZ};
  for (int a = 0; a < 3; ++a)
    for (int v = 0; v < 8; ++v) EXPECT_EQ((mcTransformVertexMap(rot[a])[size_t(v)] >> a) & 1, (v >> a) & 1);
  // The generators span the full octahedral group (48 elements).
  std::vector<std::array<int, 8>> frontier(group.begin(), group.end());
  while (!frontier.empty()) {
    auto g = frontier.back();
    frontier.pop_back();
    for (McTransform t : kMcTransforms) {
      const auto vm = mcTransformVertexMap(t);
      std::array<int, 8> h;
      for (int v = 0; v < 8; ++v) h[size_t(v)] = vm[size_t(g[size_t(v)])];
      if (group.insert(h).second) frontier.push_back(h);
    }
  }
  EXPECT_EQ(group.size(), 48u);
}

TEST(McTable, NumberingMatchesTable23) {
  // Every printed triangle uses only transverse edges, and together they use all of them.
  ASSERT_EQ(mcThesisBaseCases().size(), 20u);
  for (const McBaseCase& b : mcThesisBaseCases()) {
    uint16_t used = 0;
    for (int i = 0; i < 3 * b.tiling.ntri; ++i) used = uint16_t(used | (1u << b.tiling.edges[i]));
    EXPECT_EQ(used, mcTransverseEdges(b.index)) << "case " << int(b.index);
  }
  // Case 1: edges 0, 1, 8 are the three edges at vertex 0.
  for (int e : {0, 1, 8}) EXPECT_EQ(kMcEdgeVertices[size_t(e)][0], 0);
  // Edges are axis-aligned unit steps from their lower vertex.
  for (int e = 0; e < 12; ++e) {
    const Vec3 d = corner(kMcEdgeVertices[size_t(e)][1]) - corner(kMcEdgeVertices[size_t(e)][0]);
    Vec3 unit;
    unit[kMcEdgeAxis[size_t(e)]] = 1;
    EXPECT_EQ(d, unit) << "edge " << e;
  }
}

TEST(McTable, EveryTriangleCounterClockwiseFromOutside) {
  // The printed Table 2.3 needs no flips under the inferred right-handed numbering...
  for (const McBaseCase& b : mcThesisBaseCases())
    for (const Tri& t : tris(b.tiling))
      EXPECT_TRUE(orientedOutward(b.index, t))
          << "thesis case " << int(b.index) << " triangle " << t[0] << "," << t[1] << "," << t[2];
  // ...and neither rotations nor (winding-reversing) transpositions break it in the table.
  const auto& table = mcCaseTable();
  for (int c = 0; c < 256; ++c)
    for (const Tri& t : tris(table[size_t(c)]))
      EXPECT_TRUE(orientedOutward(c, t)) << "case " << c << " from " << describeMcOrigin(uint8_t(c));
}

TEST(McTable, DerivationReproducesBaseCases) {
  const McDerivedTable thesis = deriveMcTable(mcThesisBaseCases());
  for (const McBaseCase& b : mcThesisBaseCases()) {
    EXPECT_EQ(tris(thesis.cases[b.index]), tris(b.tiling)) << "case " << int(b.index);
    EXPECT_EQ(thesis.origins[b.index].base_case, b.index);
    EXPECT_TRUE(thesis.origins[b.index].transforms.empty());
  }
  // The library table keeps 18 base tilings verbatim; 61 and 111 keep their edge set but are
  // re-tiled to separate the inside vertices on their ambiguous face.
  const auto& table = mcCaseTable();
  for (const McBaseCase& b : mcThesisBaseCases()) {
    const McCase& mine = table[b.index];
    uint16_t used = 0;
    for (int i = 0; i < 3 * mine.ntri; ++i) used = uint16_t(used | (1u << mine.edges[i]));
    EXPECT_EQ(used, mcTransverseEdges(b.index));
    if (b.index == 61 || b.index == 111) {
      EXPECT_NE(tris(mine), tris(b.tiling));
      EXPECT_TRUE(joinsInsideOnAmbiguousFace(b.index, b.tiling)) << int(b.index);
      EXPECT_FALSE(joinsInsideOnAmbiguousFace(b.index, mine)) << int(b.index);
    } else {
      EXPECT_EQ(tris(mine), tris(b.tiling)) << "case " << int(b.index);
    }
  }
}

TEST(McTable, DerivationCoversAll254Cases) {
  const auto& table = mcCaseTable();
  const auto& origins = mcCaseOrigins();
  EXPECT_EQ(table[0].ntri, 0);
  EXPECT_EQ(table[255].ntri, 0);
  std::map<int, int> orbit_size;
  for (int c = 1; c < 255; ++c) {
    const McCase& mc = table[size_t(c)];
    ASSERT_GT(mc.ntri, 0) << c;
    ASSERT_LE(mc.ntri, kMcMaxTriangles) << c;
    EXPECT_EQ(mc.edges[3 * mc.ntri], -1);
    uint16_t used = 0;
    for (int i = 0; i < 3 * mc.ntri; ++i) used = uint16_t(used | (1u << mc.edges[i]));
    EXPECT_EQ(used, mcTransverseEdges(uint8_t(c))) << "case " << c;
    // Replaying the recorded transform sequence on the base reproduces the case.
    const McCaseOrigin& o = origins[size_t(c)];
    uint8_t idx = o.base_case;
    McCase t = table[o.base_case];
    for (McTransform tr : o.transforms) {
      idx = mcApplyTransform(idx, tr);
      t = mcApplyTransform(t, tr);
    }
    EXPECT_EQ(idx, c);
    EXPECT_EQ(tris(t), tris(mc)) << "case " << c;
    ++orbit_size[o.base_case];
  }
  EXPECT_EQ(orbit_size.size(), 20u);
  int total = 0;
  for (const auto& kv : orbit_size) total += kv.second;
  EXPECT_EQ(total, 254);
  EXPECT_EQ(orbit_size[1], 8);
  EXPECT_EQ(orbit_size[105], 2);
  EXPECT_EQ(describeMcOrigin(1), "1");
  EXPECT_EQ(describeMcOrigin(2), std::string(mcTransformName(origins[2].transforms[0])) + "(1)");
  // Overlapping or missing bases are rejected.
  auto dup = mcThesisBaseCases();
  dup.push_back(dup[0]);
  dup.back().index = 2;  // case 2 is in the orbit of case 1
  dup.back().tiling = McCase{};
  EXPECT_THROW(deriveMcTable(dup), std::invalid_argument);
  auto missing = mcThesisBaseCases();
  missing.pop_back();
  EXPECT_THROW(deriveMcTable(missing), std::invalid_argument);
}

TEST(McTable, SameFaceSegmentsWhateverTheDerivationPath) {
  // Applying any generator to a case's tiling gives the same polygons (directed boundary) as
  // the table's entry for the image case: the table is invariant under the cube group, not
  // only along the BFS paths. (Diagonals inside a polygon may differ.)
  const auto& table = mcCaseTable();
  for (int c = 0; c < 256; ++c)
    for (McTransform t : kMcTransforms) {
      const McCase moved = mcApplyTransform(table[size_t(c)], t);
      EXPECT_EQ(boundary(moved), boundary(table[mcApplyTransform(uint8_t(c), t)]))
          << "case " << c << " " << mcTransformName(t);
    }
}

TEST(McTable, EveryCaseConsistentWithEveryNeighbour) {
  const auto& table = mcCaseTable();
  // Each cell's polygons are closed within the cell: their boundary lies on the cube faces.
  for (int c = 0; c < 256; ++c)
    for (const Seg& s : boundary(table[size_t(c)])) {
      bool on_face = false;
      for (int axis = 0; axis < 3; ++axis)
        for (int side = 0; side < 2; ++side)
          on_face = on_face || (edgeOnFace(s.first, axis, side) && edgeOnFace(s.second, axis, side));
      EXPECT_TRUE(on_face) << "case " << c << " segment " << s.first << "-" << s.second;
    }
  // All 256 x 6 faces x 16 compatible neighbours: same segments, opposite direction.
  std::set<Seg> pairs;
  const std::set<int> bad = inconsistentCases(table, &pairs);
  EXPECT_TRUE(bad.empty()) << bad.size() << " inconsistent cases: " << list(bad);
  // Every ambiguous face separates the two inside vertices.
  for (int c = 0; c < 256; ++c) EXPECT_FALSE(joinsInsideOnAmbiguousFace(c, table[size_t(c)])) << c;
}

TEST(McTable, ThesisTable23CracksOnAmbiguousFaces) {
  // Derived verbatim, Table 2.3 is NOT consistent: base cases 61 and 111 join the inside
  // vertices on their ambiguous face while 6, 22, 25, 30, 60, 105, 107 separate them. The 36
  // cases of the classes of 61 and 111 are the culprits; since every ambiguous face pattern
  // then meets both behaviours, all 120 cases with an ambiguous face take part in a crack.
  const McDerivedTable thesis = deriveMcTable(mcThesisBaseCases());
  std::set<int> culprits;
  for (int c = 0; c < 256; ++c)
    if (joinsInsideOnAmbiguousFace(c, thesis.cases[size_t(c)])) culprits.insert(c);
  std::set<int> expected_culprits = orbitOf(thesis, 61);
  for (int c : orbitOf(thesis, 111)) expected_culprits.insert(c);
  EXPECT_EQ(culprits, expected_culprits);
  EXPECT_EQ(list(culprits),
            "61 62 91 94 103 110 111 118 122 123 124 125 155 157 159 167 173 181 183 185 188 190 199 203 "
            "211 215 217 218 222 227 229 230 235 237 246 249 ");
  std::set<int> ambiguous;
  for (int c = 0; c < 256; ++c)
    if (hasAmbiguousFace(c)) ambiguous.insert(c);
  EXPECT_EQ(ambiguous.size(), 120u);
  std::set<Seg> pairs;
  EXPECT_EQ(inconsistentCases(thesis.cases, &pairs), ambiguous);
  // Figure 2.6's hole: case 130 (vertices 1, 7 in) with case 235 (2, 4 out) beside it in +x
  // share the ambiguous face 1-3-5-7 / 0-2-4-6, and their segments there differ.
  EXPECT_EQ(pairs.count({130, 235}), 1u);
}

TEST(McTable, ComplementaryCasesHaveReversedSurfaces) {
  // What holds (documented): for the 134 non-trivial cases without an ambiguous face, c and
  // 255 - c have the same polygons traversed in opposite directions (directed boundaries are
  // mutual reverses). For 64 of them the triangles are identical edge triples with reversed
  // winding; the other 70 use a different diagonal inside a quad/pentagon/hexagon, which the
  // exhaustive derivation does not synchronise between complements. For the 120 cases with an
  // ambiguous face the surfaces differ (Figure 2.2): both separate their own inside vertices,
  // so on an ambiguous face c and 255 - c pair the four edges differently.
  const auto& table = mcCaseTable();
  int non_ambiguous = 0, identical_triangles = 0;
  for (int c = 1; c < 255; ++c) {
    const McCase& a = table[size_t(c)];
    const McCase& b = table[size_t(255 - c)];
    if (hasAmbiguousFace(c)) {
      for (int axis = 0; axis < 3; ++axis)
        for (int side = 0; side < 2; ++side) {
          if (!ambiguousFace(c, axis, side)) continue;
          std::set<std::set<int>> ua, ub;
          for (const Seg& s : faceSegments(a, axis, side)) ua.insert({s.first, s.second});
          for (const Seg& s : faceSegments(b, axis, side)) ub.insert({s.first, s.second});
          EXPECT_NE(ua, ub) << "case " << c;
        }
      continue;
    }
    ++non_ambiguous;
    std::set<Seg> rev;
    for (const Seg& s : boundary(b)) rev.insert({s.second, s.first});
    EXPECT_EQ(boundary(a), rev) << "case " << c;
    auto canon = [](Tri t) {  // rotate the smallest edge first, keeping the winding
      std::rotate(t.begin(), std::min_element(t.begin(), t.end()), t.end());
      return t;
    };
    std::set<Tri> ta, tb;
    for (const Tri& t : tris(a)) ta.insert(canon(t));
    for (const Tri& t : tris(b)) tb.insert(canon({t[0], t[2], t[1]}));
    if (ta == tb) ++identical_triangles;
  }
  EXPECT_EQ(non_ambiguous, 134);
  EXPECT_EQ(identical_triangles, 64);
}
