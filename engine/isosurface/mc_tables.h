// Marching-cubes case table (thesis §2.2.2-2.2.3): the 20 base tilings of Table 2.3 and the
// full 256-case table derived from them with the rotations of Table 2.1 and the
// transpositions (reflections) of Table 2.2.
//
// ---------------------------------------------------------------------------------------------
// Cube numbering (Figure 2.3 is a picture that is not in the text; inferred as follows)
//
// Vertices: vertex i sits at corner offset (x, y, z) = (i & 1, (i >> 1) & 1, (i >> 2) & 1).
//   0 (0,0,0)  1 (1,0,0)  2 (0,1,0)  3 (1,1,0)  4 (0,0,1)  5 (1,0,1)  6 (0,1,1)  7 (1,1,1)
//   Deduction: read as vertex permutations, the three transpositions of Table 2.2 are
//   i -> i^4 (xy), i -> i^1 (yz), i -> i^2 (zx): three commuting reflections, so bit 0, 1, 2 of
//   the vertex number is the coordinate normal to the yz, zx, xy plane, i.e. x, y, z. Table 2.1
//   agrees: rotation about x keeps bit 0 and cycles 0-2-6-4 / 1-3-7-5 (4-cycles around the two
//   x faces), about y keeps bit 1, about z keeps bit 2. This fixes the numbering up to flipping
//   axes; the right-handed choice with vertex 0 at the origin is the one under which every
//   triangle of Table 2.3 is counter-clockwise seen from outside (a left-handed choice would
//   make all of them clockwise), so no printed triangle needed flipping.
//
// Edges: edge e joins vertices (a, b) = kMcEdgeVertices[e] (a < b, a is the lower end):
//   0 (0,1) x   1 (0,2) y   2 (2,3) x   3 (1,3) y      bottom face z = 0
//   4 (4,5) x   5 (4,6) y   6 (6,7) x   7 (5,7) y      top face z = 1 (= bottom edge + 4)
//   8 (0,4) z   9 (2,6) z  10 (3,7) z  11 (1,5) z      verticals
//   Deduction from Table 2.3, each step forced by the transverse edges of a case:
//   case 1 (vertex 0 in) uses {0,1,8} = the edges at vertex 0; case 3 (0,1 in) uses
//   {1,3,8,11}, so edge 0 = (0,1) and 3, 11 are at vertex 1; case 6 (1,2 in) puts 1, 2, 9 at
//   vertex 2, so 1 = (0,2), 8 = (0,4); case 7's pentagon 8-9-2-3-11 (fan 8,11,9 / 9,11,2 /
//   2,11,3) gives 9 = (2,6), 2 = (2,3), 3 = (1,3), 11 = (1,5); case 15 gives 10 = (3,7);
//   case 25's quad 5,4,0,1 gives 4 = (4,5), 5 = (4,6); case 60 gives 7 = (5,7), leaving
//   6 = (6,7), which cases 105/107/111/126/127 confirm.
//
// Case index: bit i set iff vertex i is inside or on the surface, value >= tau (eq. 2.5).
// Triangles are listed as edge triples, counter-clockwise seen from outside: the normal
// (e1 - e0) x (e2 - e0) points from the inside corners to the outside corners.
//
// Transforms: a row of Table 2.1/2.2 lists, under the header b7 ... b0, the old bit that
// becomes that new bit (new b[i] = old b[p[i]]); the geometric map is old vertex p[i] ->
// new vertex i. With the right-handed numbering that is a -90 degree turn about x and z but
// +90 about y (reading the rows the other way round swaps the signs); the turn direction does
// not matter for the group closure, only that each row is a cube symmetry (tested).
//
// Thesis findings (see mcThesisBaseCases() / mcBaseCases()):
//  * case 7, third triangle printed "2, 11 3": a missing comma, read as 2, 11, 3.
//  * orientation: all 20 printed entries are already counter-clockwise from outside; none
//    was flipped.
//  * consistency: 7 of the 9 ambiguous base cases (6, 22, 25, 30, 60, 105, 107) separate the
//    two inside vertices on every ambiguous face, but 61 and 111 join them (they cut off the
//    outside corners instead). Derived exhaustively, the thesis table therefore cracks on
//    ambiguous faces: all 120 cases that have an ambiguous face meet a neighbour whose
//    segments differ (Figure 2.6's pair 130 | 235 is one of them: 235 is in 111's class).
//    mcBaseCases() replaces 61 and 111 by tilings that separate the inside vertices; the
//    derived table is then consistent on every face of every case.
// ---------------------------------------------------------------------------------------------
#pragma once

#include <array>
#include <cstdint>
#include <string>
#include <vector>

namespace voxlab::isosurface {

/// Corner offset (x, y, z) of cube vertex i.
inline constexpr std::array<std::array<int, 3>, 8> kMcVertexOffset = {
    {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {1, 1, 0}, {0, 0, 1}, {1, 0, 1}, {0, 1, 1}, {1, 1, 1}}};

/// Vertices (a, b) of cube edge e, a the lower end along the edge's axis.
inline constexpr std::array<std::array<int, 2>, 12> kMcEdgeVertices = {
    {{0, 1}, {0, 2}, {2, 3}, {1, 3}, {4, 5}, {4, 6}, {6, 7}, {5, 7}, {0, 4}, {2, 6}, {3, 7}, {1, 5}}};

/// Axis (0 = x, 1 = y, 2 = z) along which edge e runs.
inline constexpr std::array<int, 12> kMcEdgeAxis = {0, 1, 0, 1, 0, 1, 0, 1, 2, 2, 2, 2};

/// Most triangles any case uses (5: cases derived from 61 and 107).
inline constexpr int kMcMaxTriangles = 5;

/// @brief The tiling of one case: `ntri` triangles, edge triples in `edges`, -1 after the last.
struct McCase {
  uint8_t ntri = 0;
  int8_t edges[16] = {-1, -1, -1, -1, -1, -1, -1, -1, -1, -1, -1, -1, -1, -1, -1, -1};
};

/// A base case of Table 2.3: its case index and tiling.
struct McBaseCase {
  uint8_t index = 0;
  McCase tiling;
};

/// The generators of Tables 2.1 and 2.2.
enum class McTransform : uint8_t { rotX, rotY, rotZ, transXY, transYZ, transZX };
inline constexpr std::array<McTransform, 6> kMcTransforms = {McTransform::rotX,    McTransform::rotY,
                                                             McTransform::rotZ,    McTransform::transXY,
                                                             McTransform::transYZ, McTransform::transZX};

/// "rotX", ..., "transZX".
const char* mcTransformName(McTransform t);
/// Transpositions are reflections: they reverse triangle winding.
inline bool mcTransformIsReflection(McTransform t) { return t >= McTransform::transXY; }

/// @brief The row of Table 2.1/2.2 for `t`, verbatim: row[c] is the old bit number printed in
/// column c of the header "b7 b6 b5 b4 b3 b2 b1 b0".
const std::array<int, 8>& mcTransformRow(McTransform t);
/// @brief Geometric vertex map of `t`: old vertex v goes to new vertex map[v].
std::array<int, 8> mcTransformVertexMap(McTransform t);
/// @brief Edge map of `t`: old edge e goes to new edge map[e].
std::array<int, 12> mcTransformEdgeMap(McTransform t);
/// @brief Case index after applying `t` (new b[i] = old b[p[i]]).
uint8_t mcApplyTransform(uint8_t c, McTransform t);
/// @brief Tiling after applying `t`: edges mapped, winding reversed for transpositions.
McCase mcApplyTransform(const McCase& tiling, McTransform t);

/// @brief Table 2.3 as printed (with case 7's missing comma restored), in the thesis order.
const std::vector<McBaseCase>& mcThesisBaseCases();
/// @brief The base tilings the library uses: Table 2.3 with cases 61 and 111 replaced by
/// tilings that separate the inside vertices on their ambiguous face (see the file comment):
///   61: 3,10,9  0,3,9  0,9,5  5,7,11  0,5,11   (one heptagon around outside vertices 1, 6, 7)
///  111: 6,5,8  10,6,8  7,10,8  4,7,8           (one hexagon around outside vertices 4, 7)
const std::vector<McBaseCase>& mcBaseCases();

/// How a case was produced: t_n(...t_1(base)) with transforms = {t_1, ..., t_n}.
struct McCaseOrigin {
  uint8_t base_case = 0;
  std::vector<McTransform> transforms;
};

struct McDerivedTable {
  std::array<McCase, 256> cases;
  std::array<McCaseOrigin, 256> origins;
};

/// @brief Derives all 256 cases from base tilings by group closure under the six generators
/// (breadth first, bases in the given order, generators in kMcTransforms order, so each case
/// gets a shortest transform sequence). Cases 0 and 255 are empty.
/// @param bases base tilings; each triangle must use only transverse edges of its case.
/// @throws std::invalid_argument if a base tiling uses a non-transverse edge, a base case is
/// derivable from an earlier one, or the bases do not cover all 254 non-trivial cases.
McDerivedTable deriveMcTable(const std::vector<McBaseCase>& bases);

/// @brief The library's case table, derived once from mcBaseCases().
const std::array<McCase, 256>& mcCaseTable();
/// @brief For each case of mcCaseTable(), its base case and transform sequence.
const std::array<McCaseOrigin, 256>& mcCaseOrigins();
/// @brief Readable origin, e.g. "rotY(rotX(3))" or "3" for a base case.
std::string describeMcOrigin(uint8_t c);
/// @brief Bit e set iff edge e is transverse (its two vertices are on different sides) in case c.
uint16_t mcTransverseEdges(uint8_t c);

}  // namespace voxlab::isosurface
