// Marching Cubes 33 lookup tables (internal to mc33.cpp and its tests): derived at start-up
// from the topological rules documented in isosurface/mc33.h, not transcribed.
#pragma once

#include <array>
#include <cstdint>
#include <vector>

#include "isosurface/mc33.h"

namespace voxlab::isosurface::mc33detail {

/// Vertex id of the first interior vertex in a tiling (ids 0..11 are the cube-edge vertices).
inline constexpr uint8_t kInterior = 12;
inline constexpr int kMaxTriangles = kMc33MaxTriangles;

/// One tiling: `ntri` triangles, vertex ids 0..11 (cube edges) or 12..12+ninterior-1
/// (interior vertices): ninterior = 1 for a polygon fanned around one interior vertex, 3 for a
/// tube through a ring of three interior vertices (`ring`).
struct Tiling {
  uint8_t ntri = 0;
  uint8_t ninterior = 0;
  bool ring = false;
  bool fallback = false;  ///< an interior join that could not be realised (disks instead)
  uint8_t verts[3 * kMaxTriangles] = {};
};

/// An ambiguous face of a case: its inside diagonal (in0, in1) and outside diagonal.
struct AmbiguousFace {
  uint8_t face = 0;  ///< face id 0..5: x=0, x=1, y=0, y=1, z=0, z=1
  uint8_t in0 = 0, in1 = 0, out0 = 0, out1 = 0;
};

/// @brief The interior (z-sweep) tests. Line l (0..3) is the vertical cube edge from vertex l
/// (z = 0) to vertex l + 4 (z = 1). Bit b of a sweep mask:
///  0: inside  cross-section diagonal lines {0, 3} joined at some 0 < z < 1
///  1: inside  cross-section diagonal lines {1, 2} joined
///  2: outside cross-section diagonal lines {0, 3} joined
///  3: outside cross-section diagonal lines {1, 2} joined
inline constexpr int kSweepLines[4][4] = {{0, 3, 1, 2}, {1, 2, 0, 3}, {0, 3, 1, 2}, {1, 2, 0, 3}};
inline constexpr bool kSweepInside[4] = {true, true, false, false};

/// Per (case, ambiguous-face results): which interior tests matter, and the tiling per outcome.
struct Entry {
  uint8_t sweep_mask = 0;    ///< interior tests that could join two boundary regions
  uint16_t tiling[16] = {};  ///< index into Tables::tilings by (outcome bits & sweep_mask)
};

struct CaseInfo {
  uint8_t namb = 0;  ///< number of ambiguous faces
  AmbiguousFace amb[6];
  uint32_t entry_base = 0;  ///< first entry; entry index = base + face-result bits
  bool simple = false;      ///< no ambiguous face and no interior test: plain MC tiling
};

/// Build statistics, checked by the tests.
struct BuildReport {
  uint32_t entries = 0, tilings = 0;
  uint32_t tunnels = 0;         ///< (case, faces, outcome) combinations that build a tube
  uint32_t interior_fans = 0;   ///< polygons of >= 8 vertices fanned around the interior vertex
  uint32_t disk_fallbacks = 0;  ///< polygons < 8 that needed the interior vertex (no valid diagonals)
  uint32_t tube_fallbacks = 0;  ///< interior joins that could not be realised as one tube
  uint32_t ring_tubes = 0;      ///< tubes with no strip avoiding in-face rungs, built through a ring
};

struct Tables {
  std::array<CaseInfo, 256> cases;
  std::vector<Entry> entries;
  std::vector<Tiling> tilings;
  BuildReport report;
};

/// The tables, built once (thread-safe static initialisation).
const Tables& tables();

/// @brief Interior test `bit` (see kSweepLines) on corner values f[i] = v[i] - threshold
/// (all finite): is there a z in (0, 1) where the cross-section's two diagonal corners on
/// the given lines have the given sign, the other two the opposite sign, and the diagonal is
/// joined through the cross-section's saddle? (Maximum of the quadratic saddle numerator.)
bool sweepJoin(const double f[8], int bit);

/// @brief The tiling of case c (1..254) for f[i] = v[i] - threshold: face tests, interior
/// tests where they matter, table lookup. Increments the two test counters.
const Tiling& lookup(unsigned c, const double f[8], uint64_t& face_tests, uint64_t& interior_tests);

/// @brief Cell-local positions of a tiling's interior vertices (see mc33InteriorPoints()).
/// @param v corner values, @param tau threshold, @param c the cell's case (inside bits)
void interiorPoints(const double v[8], double tau, unsigned c, const uint8_t* verts, int ntri, int ninterior,
                    Vec3* out);

}  // namespace voxlab::isosurface::mc33detail
