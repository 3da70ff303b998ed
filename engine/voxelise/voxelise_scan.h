// The row scan conversion shared by the dense state field (voxelise_state.cpp) and the sparse
// voxeliser (voxelise_sparse_blocks.cpp): triangles projected on the yz plane with exactly
// antisymmetric edge functions and a top-left tie rule, their crossings with x rows, and the cap
// components near a row for the winding sign's bound. One definition, so both paths give every
// voxel the same state.
#pragma once

#include <cstdint>
#include <vector>

#include "core/mesh.h"
#include "voxelise/voxelise.h"
#include "voxelise/winding.h"

namespace voxlab::voxelise::voxelise_internal {

struct P2 {
  double y, z;
};
inline double orient(P2 a, P2 b, P2 p) { return (b.y - a.y) * (p.z - a.z) - (b.z - a.z) * (p.y - a.y); }
inline bool lexLess(P2 a, P2 b) { return a.y < b.y || (a.y == b.y && a.z < b.z); }
/// Edge function evaluated in a canonical vertex order, so that it is exactly antisymmetric
/// (E(a, b, p) == −E(b, a, p) bit for bit): a shared edge is judged identically by both triangles.
inline double edgeFn(P2 a, P2 b, P2 p) { return lexLess(a, b) ? orient(a, b, p) : -orient(b, a, p); }
/// Tie rule for a point exactly on an edge: the triangle whose oriented edge u -> v points up
/// (or left when horizontal) owns it, so of two triangles across an edge exactly one counts it.
inline bool owns(P2 u, P2 v) {
  const double dz = v.z - u.z, dy = v.y - u.y;
  return dz > 0 || (dz == 0 && dy < 0);
}

/// A triangle projected on the yz plane for the row scan conversion.
struct ScanTri {
  P2 v[3];
  bool own[3];      // owns its edge i -> i+1 when the point is exactly on it
  double sigma[3];  // +-1: interior side of edge i
  Vec3 a, n;        // plane (ccw normal)
  int step;         // winding change when the row passes it going +x
  bool cap;
  int64_t j0, j1, k0, k1;
};

struct Crossing {
  double x;
  uint32_t tri;
  int step;
  bool cap;
  bool operator<(const Crossing& o) const { return x < o.x || (x == o.x && tri < o.tri); }
};

/// The scan triangle of abc, or false when no row crosses it transversally.
bool makeScanTri(const Vec3& a, const Vec3& b, const Vec3& c, bool cap, const VoxeliseOptions& o, ScanTri& t);

inline bool covers(const ScanTri& t, P2 p) {
  for (int i = 0; i < 3; ++i) {
    const double e = t.sigma[i] * edgeFn(t.v[i], t.v[(i + 1) % 3], p);
    if (e < 0 || (e == 0 && !t.own[i])) return false;
  }
  return true;
}

/// The scan triangles (the mesh's, then the caps') and per z slice the ones whose rows it may
/// cross (CSR, in triangle order: deterministic).
struct ScanLists {
  std::vector<ScanTri> tris;
  std::vector<uint32_t> kstart, klist;
};
ScanLists scanLists(const Mesh& mesh, const BoundaryCaps& caps, const VoxeliseOptions& o, int64_t nz);

/// A cap component near a row: its bound on |w_C| is summed per voxel.
struct NearCap {
  double ax, dyz2, r;
  int m;
};

/// The caps near the row (y, z), into `near`; the others add at most capBoundTerm(r, (8r)^2)
/// each, a constant tail, which is returned.
double nearCaps(const BoundaryCaps& caps, double y, double zk, std::vector<NearCap>& near);

/// Where along the row a cap can matter (its bound term may reach its share of 1/4 − tail):
/// voxel ranges, widened by a voxel, merged. Elsewhere |w_C| < 1/4 and the sign is wind != 0.
void capRanges(const std::vector<NearCap>& near, double tail, int64_t nx, double x0, double hx,
               std::vector<std::pair<int64_t, int64_t>>& ranges);

}  // namespace voxlab::voxelise::voxelise_internal
