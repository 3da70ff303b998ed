// Ambiguous faces and the sub-case tables of thesis §2.2.4 / §2.3.2.
//
// A face is ambiguous when its two inside corners are diagonally opposite (Figure 2.7). The
// plain case table fixes one tiling per case, so two cells sharing an ambiguous face may split
// it differently and leave a hole (Figure 2.6). With a face decision — the face's inside corners
// "connected" (the face centre is inside) or "separated" — both cells split the face the same way
// and the surface closes. The decision value is either the facial average (the bilinear value at
// the face centre, Wilhelms & Van Gelder, §2.2.4) or the asymptotic decider (the bilinear value
// at the crossing of the hyperbola's asymptotes, Nielson & Hamann, §2.3.2); the corners are
// connected iff that value >= tau (the "inside or on" rule of eq. 2.5).
//
// The sub-case table is derived, not typed in: for a case and a set of face decisions, each face
// contributes the segments between its edge intersections (exit -> entry walking the face
// counter-clockwise seen from outside the cube), the segments are chained into closed loops and
// each loop is fanned into triangles counter-clockwise seen from outside the surface. Cases with
// no ambiguous face use the main table (their face segments are unique, so they match).
#pragma once

#include <array>
#include <cstdint>

namespace voxlab::isosurface {

/// Corners of face f in counter-clockwise order seen from outside the cube; faces are
/// 0: x=0, 1: x=1, 2: y=0, 3: y=1, 4: z=0, 5: z=1.
const std::array<std::array<int, 4>, 6>& mcFaceVertices();

/// Bit f set iff face f is ambiguous in case c (its inside corners are diagonally opposite).
uint8_t mcAmbiguousFaces(uint8_t c);

/// @brief A sub-case tiling: up to 12 triangles over the edge points 0-11 and up to two loop
/// centres 12, 13. A loop that cannot be triangulated without a diagonal inside a cube face
/// (which the neighbouring cell could repeat, giving non-manifold edges) is fanned around an
/// extra vertex at the mean of its points; `centre_loop[c]` holds the edges of that loop.
struct McSubcase {
  uint8_t ntri = 0;
  uint8_t ncentres = 0;
  uint16_t centre_loop[2] = {0, 0};
  int8_t edges[36] = {};
};

/// @brief Tiling of case c with the given face decisions: bit f of `connect` set means the
/// inside corners of face f are connected; bits of faces that are not ambiguous are ignored.
/// Computed once for all (case, decisions) pairs and cached.
const McSubcase& mcSubcase(uint8_t c, uint8_t connect);

/// @brief Traces the loops of case c with decisions `connect` (uncached; used to build the
/// table and by tests). Faces that are not ambiguous have a unique segment set.
McSubcase mcTraceSubcase(uint8_t c, uint8_t connect);

/// Face decision value of a face with corners (a, b, c, d) in cyclic order.
/// facial average: (a + b + c + d) / 4.
inline double mcFacialAverage(double a, double b, double c, double d) { return 0.25 * (a + b + c + d); }
/// asymptotic decider: (a c - b d) / (a + c - b - d), the bilinear value at the asymptotes' crossing.
/// For an ambiguous face the denominator is never zero (a, c on one side of tau, b, d on the other).
inline double mcAsymptoticDecider(double a, double b, double c, double d) { return (a * c - b * d) / (a + c - b - d); }

}  // namespace voxlab::isosurface
