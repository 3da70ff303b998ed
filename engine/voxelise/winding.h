// Generalised winding numbers (Jacobson et al. 2013) of triangle meshes that may have holes,
// non-manifold edges, degenerate and duplicate triangles, and the boundary caps that make them
// cheap on a grid.
//
// The winding number is linear in the mesh seen as a 2-chain. Let ∂M be the chain boundary of
// M (directed edges whose uses do not cancel; vertices welded by position). Closing every
// connected component of ∂M with a cone C from the component's centroid gives a closed chain
// M' = M + C, whose winding number is an integer: the signed count of crossings along any ray.
// Then w_M(p) = w_M'(p) − w_C(p) exactly. The cap term is evaluated exactly (solid angles of
// the few cap triangles) only where a cheap bound on |w_C| (BoundaryCaps::bound) reaches 1/4;
// elsewhere |w_C| < 1/2, so there |w_M(p)| >= 1/2 ⇔ w_M'(p) != 0.
#pragma once

#include <array>
#include <cmath>
#include <cstddef>
#include <vector>

#include "core/mesh.h"
#include "core/vec.h"

namespace voxlab::voxelise {

/// Signed solid angle of triangle abc seen from p (Van Oosterom & Strackee 1983), in [−2π, 2π].
double triangleSolidAngle(const Vec3& p, const Vec3& a, const Vec3& b, const Vec3& c);

/// Exact generalised winding number of the mesh at p: Σ solid angles / 4π (O(triangles)).
double windingNumberBrute(const Mesh& mesh, const Vec3& p);

/// @brief One connected component of the chain boundary, closed by a cone.
struct CapComponent {
  Vec3 apex;                          ///< the cone apex: mean of the component's vertices (float-rounded)
  double radius = 0;                  ///< largest |vertex − apex|
  std::vector<std::array<Vec3, 3>> triangles;  ///< cone triangles (apex, b, a) for each edge a→b of ∂M
  /// The distinct rim vertices, and per cone triangle the indices of its b and a among them (so an
  /// evaluation measures each rim vertex once; empty: measured per triangle).
  std::vector<Vec3> rim_vertices;
  std::vector<std::array<uint32_t, 2>> triangle_vertices;
  size_t edges = 0;                   ///< boundary edges (with multiplicity) of this component
  int multiplicity = 1;               ///< largest |net use| of its edges (the cap is that many sheets)
};

struct BoundaryCaps {
  std::vector<CapComponent> components;
  size_t boundary_edges = 0;  ///< directed boundary edges of M with multiplicity
  size_t cap_triangles = 0;
  /// The cap triangles as one mesh (world coordinates), e.g. to add to a ray caster.
  Mesh capMesh() const;
  /// Exact w_C(p): solid angles of every cap triangle / 4π, in a fixed order.
  double winding(const Vec3& p) const;
  /// w_C(p) summed exactly over the components whose bound term is at least `eps`; the others'
  /// bound is returned in `rest` (so |w_C(p) − result| <= rest where the bounds hold).
  double windingPartial(const Vec3& p, double eps, double& rest) const;
  /// @brief Upper bound of |w_C(p)| where it is below 1/2: Σ over components of multiplicity ×
  /// (1 − sqrt(1 − r²/d²)) / 2, the solid angle fraction of the component's bounding ball (radius
  /// r, distance d from its apex); a component whose ball holds p adds 1/2 ("unknown"). It holds
  /// for caps whose view from p does not fold over itself; the voxeliser evaluates exactly where
  /// the bound reaches 1/4, which tolerates two folds.
  double bound(const Vec3& p) const;
};

/// The contribution of one component to BoundaryCaps::bound at squared distance d2.
inline double capBoundTerm(double r, double d2) {
  if (d2 <= r * r) return 0.5;
  return 0.5 * (1.0 - std::sqrt(1.0 - r * r / d2));
}

/// @brief The chain boundary of the mesh and its cone caps. Vertices are welded by exact
/// position first, so seams with duplicated vertices cancel.
BoundaryCaps makeBoundaryCaps(const Mesh& mesh);

/// M + caps as one mesh (closed as a chain: every directed edge cancels).
Mesh closeWithCaps(const Mesh& mesh, const BoundaryCaps& caps);

/// @brief Hierarchical fast winding number (Barill et al., SIGGRAPH 2018) of a triangle soup with
/// a rigorous bound on its truncation error, so a decision against a threshold can be certified
/// or handed to the exact sum.
///
/// A bounding volume hierarchy over the triangles (median splits, leaves of at most 8); each node
/// keeps its area-weighted centroid c, the radius r of a ball about c holding all its vertices,
/// the sum N of its triangles' area vectors and M = Σ area × (farthest vertex from c). A node
/// whose centre is farther than beta·r from p is replaced by its dipole N·(c − p) / (4π|c − p|³);
/// by Taylor's theorem with |D(y/|y|³)| = 2/|y|³ the error of that term is at most
/// 2M / (4π (|c − p| − r)³). Nearer nodes are opened; leaves are summed exactly.
class FastWinding {
 public:
  FastWinding() = default;
  explicit FastWinding(std::vector<std::array<Vec3, 3>> triangles);
  bool empty() const { return nodes_.empty(); }
  size_t numTriangles() const { return tris_.size(); }
  /// The triangles in the tree's order.
  const std::vector<std::array<Vec3, 3>>& triangles() const { return tris_; }
  /// The approximation w̃(p); `err` receives the bound on |w(p) − w̃(p)| (rounding aside).
  double evaluate(const Vec3& p, double beta, double& err) const;
  /// An upper bound of |w(q)| for every q within distance h of c (a whole run of voxels at
  /// once). Returns +inf as soon as the bound reaches `limit` (or a triangle meets the ball).
  double boundInBall(const Vec3& c, double h, double beta, double limit) const;
  /// Exact Σ solid angles / 4π in the tree's triangle order (the reference of the tests).
  double exact(const Vec3& p) const;

 private:
  struct Node {
    Vec3 c, n;         // centre, Σ area vectors
    double r = 0;      // ball radius about c
    double m = 0;      // Σ area × farthest vertex distance from c (≤ area · r)
    double area = 0;   // Σ |area vector|
    uint32_t first = 0, count = 0;  // leaf: triangles [first, first + count)
    uint32_t left = 0, right = 0;   // inner: children (count == 0)
  };
  uint32_t build(uint32_t first, uint32_t count);
  std::vector<std::array<Vec3, 3>> tris_;
  std::vector<Node> nodes_;
};

/// The cap triangles of every component (with multiplicity) as a FastWinding tree.
FastWinding capWindingTree(const BoundaryCaps& caps);

/// @brief Caps for the fast winding number: the chain boundary (welded as makeBoundaryCaps)
/// split into closed directed loops, each triangulated by halving (the run of loop vertices a..b
/// closed by its chord is the triangle (a, b, mid) and the runs a..mid, mid..b). M plus these
/// triangles is closed as a chain, like the cone caps, but the triangles shrink with the runs,
/// so clusters of them are small and far clusters become dipoles (a cone fan's slices all reach
/// its apex). `boundary_edges` receives the directed boundary edges with multiplicity.
std::vector<std::array<Vec3, 3>> halvingCapTriangles(const Mesh& mesh, size_t* boundary_edges = nullptr);

}  // namespace voxlab::voxelise
