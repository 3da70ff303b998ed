// Data and entry points of the packet closest-distance kernel (closest_packet_kernel.inc), shared
// by its generic and AVX2 builds. Deliberately free of other project headers so that the AVX2
// translation unit compiles no inline function that generic code could also link against.
#pragma once

#include <cstdint>

namespace voxlab::voxelise::packet_kernel {

/// BVH node: float box (rounded outwards, relative to the BVH centre); inner nodes have their
/// first child at index + 1 and the second at `first_or_second`; leaves have count > 0
/// triangles from `first_or_second`.
struct Node {
  float lo[3], hi[3];
  uint32_t first_or_second;
  uint32_t count;  ///< triangles of a leaf (0: inner node), | kHasCylinder
};
constexpr uint32_t kHasCylinder = 0x80000000u;
constexpr uint32_t kCountMask = 0x7fffffffu;

/// A cylinder around a flat-ish subtree (|n·(x − c)| <= t, in-plane |x − c| <= r): its distance
/// is a lower bound that, unlike the box's, stays tight for points far above the patch.
struct Cylinder {
  float c[3], n[3], t, r;
};

/// Precomputed triangle (relative to the BVH centre), stored in leaf order.
struct Tri {
  double a[3], b[3], c[3];
  double ab[3], bc[3], ca[3];
  double inv_ab, inv_bc, inv_ca;  ///< 1 / |edge|^2 (0 for a zero-length edge)
  double nu[3];                   ///< unit normal (0 when degenerate)
  double nab[3], nbc[3], nca[3];  ///< in-plane inward edge normals nu x edge
  double face;                    ///< 1: the plane distance applies inside; 0: degenerate
  uint32_t id;                    ///< mesh triangle index
  uint32_t pad;
};

/// The same triangle in float for the screening pass (an approximate distance, errors far below
/// the query margin): only (point, triangle) pairs it cannot rule out get the exact double test.
struct TriF {
  float a[3], b[3], c[3];
  float ab[3], bc[3], ca[3];
  float inv_ab, inv_bc, inv_ca;
  float nu[3];
  float nab[3], nbc[3], nca[3];
  float face;
  float pad[3];
};

/// The disc around a triangle (centroid, unit normal, radius rounded up generously): the first,
/// cheapest test of a (point, triangle) pair, stored apart so that it is all a leaf visit reads
/// for the triangles it rules out.
struct Disc {
  float sc[3], sr;
  float nu[3], pad;
};

struct QueryArgs {
  const Node* nodes;
  const Cylinder* cyls;  ///< per node (used where the node has kHasCylinder)
  const Tri* tris;
  const TriF* trisf;
  const Disc* discs;
  const uint32_t* slot;  ///< mesh triangle -> index in tris
  int n;                 ///< points, <= 64
  const double* x;       ///< relative to the BVH centre
  const double* y;
  const double* z;
  const double* bound2;  ///< squared upper bounds or null
  const uint32_t* seeds;
  int nseeds;
  double margin;  ///< absolute slack added to the bounds for the float box test
  double* d2;     ///< out: squared distances
  uint32_t* tri;  ///< out: mesh triangle indices
  uint64_t nodes_visited;
  uint64_t tests;  ///< (point, triangle) pairs tested (disc lower bound)
  uint64_t pairs;  ///< of those, float distance estimates
  uint64_t exact;  ///< (point, triangle) exact double distances
};

void queryGeneric(QueryArgs& a);
void queryAvx2(QueryArgs& a);
/// The squared point–triangle distance of the kernel (generic build), p relative to the centre.
double pairDistance2(const Tri& t, double x, double y, double z);

}  // namespace voxlab::voxelise::packet_kernel
