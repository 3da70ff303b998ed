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

}  // namespace voxlab::voxelise
