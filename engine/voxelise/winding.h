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
#include <cstdint>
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
  Vec3 apex;                                   ///< the cone apex: mean of the component's vertices (float-rounded)
  double radius = 0;                           ///< largest |vertex − apex|
  std::vector<std::array<Vec3, 3>> triangles;  ///< cone triangles (apex, b, a) for each edge a→b of ∂M
  /// The distinct rim vertices, and per cone triangle the indices of its b and a among them (so an
  /// evaluation measures each rim vertex once; empty: measured per triangle).
  std::vector<Vec3> rim_vertices;
  std::vector<std::array<uint32_t, 2>> triangle_vertices;
  size_t edges = 0;      ///< boundary edges (with multiplicity) of this component
  int multiplicity = 1;  ///< largest |net use| of its edges (the cap is that many sheets)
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

/// @brief The voxeliser's decision at one point p whose closed-chain winding number (M + caps,
/// from the row crossings) is `wind`: w_M(p) = wind − w_C(p), exact over the components whose
/// bound term reaches 0.02, all components where that cannot decide. Returns the estimate of
/// w_M(p); `slack` receives how far the true value may lie from it.
double capDecisiveWinding(const BoundaryCaps& caps, const Vec3& p, int wind, double& slack);

/// @brief The rim ∂C of the caps for the Biot–Savart bound on |∇w_C|: off the cap triangles w_C
/// is harmonic and |∇w_C(p)| <= Σ_e len_e / (4π dist(p, e)²) over the rim edges (with
/// multiplicity). Edges sorted along a Morton curve per component and grouped by 8 under a
/// bounding ball, so a far component or group is bounded at once.
class RimBound {
 public:
  explicit RimBound(const BoundaryCaps& caps);
  /// Upper bound of |∇w_C| over the ball (centre, half); infinite when the ball reaches the rim.
  double gradient(const Vec3& centre, double half) const;
  /// The same for component c of the caps alone.
  double componentGradient(size_t c, const Vec3& centre, double half) const;

 private:
  struct Edge {
    Vec3 a, b;
    double len;
  };
  struct Group {
    Vec3 c;
    double r = 0, len = 0;
    uint32_t e0 = 0, e1 = 0;
  };
  struct Component {
    Vec3 apex;
    double radius = 0, length = 0;
    std::vector<Edge> edges;
    std::vector<Group> groups;
  };
  std::vector<Component> comps_;
};

/// True unless the closed box (centre, half extents) provably misses every triangle of the cap
/// component (its ball, then the separating-axis test of Akenine-Möller 2001 per triangle).
bool boxMayMeetCap(const CapComponent& comp, const Vec3& centre, const Vec3& half);

/// Exact w of one cap component at p (its cone's solid angles / 4π).
double componentWinding(const CapComponent& comp, const Vec3& p);

/// @brief A grid of voxels whose signs wait for w_C: state[v] == kWindingPending marks them and
/// wind[v] holds their closed-chain winding number.
struct WindingGrid {
  int64_t nx = 0, ny = 0, nz = 0;
  Vec3 origin, spacing;
  int8_t* state = nullptr;       ///< in: kWindingPending where undecided; out: +1 inside, −1 outside
  const int8_t* wind = nullptr;  ///< closed-chain winding number per voxel (read where pending)
  /// Index in the whole voxel grid of this grid's voxel (0, 0, 0): positions are origin + (first
  /// + (i, j, k)) * spacing, so a block of the grid evaluates the whole grid's positions bit for bit.
  std::array<int64_t, 3> first{0, 0, 0};
};
constexpr int8_t kWindingPending = 2;

struct WindingBlockCounters {
  uint64_t exact_voxels = 0;       ///< pending voxels evaluated one by one (near components exactly)
  uint64_t fallback_voxels = 0;    ///< of those, decided by capDecisiveWinding (the far interval could not)
  uint64_t block_evaluations = 0;  ///< exact evaluations of w_C at block centres
  uint64_t block_voxels = 0;       ///< pending voxels decided by the bound of a block
  /// Blocks decided at once by level: edge length 8, 4, 2 (less in the grid's last tiles).
  std::array<uint64_t, 3> accepted{};
};

/// @brief Decides every pending voxel, block by block (8^3 tiles halved down to single voxels).
/// Per tile, the components far from it are summed once at its centre, within a bound of 0.02
/// (their gradient bounds times the tile's radius); the near ones are evaluated exactly. A block
/// whose box misses the near cap triangles has w_C within G·r of its value at the centre (G:
/// RimBound of the near components over the ball of radius r, the box's half diagonal); when
/// that interval (widened by the far bound and 1e-9) holds no half-integer, w_C lies strictly
/// between m − 1/2 and m + 1/2, so each voxel is inside iff wind != m, as the exact evaluation
/// decides. Otherwise the block is halved; single voxels (and blocks of at most two pending
/// voxels) are decided by their near components and the far interval, or where that interval
/// reaches |w_M| = 1/2 by capDecisiveWinding. Counters and states do not depend on the thread
/// count.
/// `rim` is RimBound(caps), the one the row scan's walk already built.
WindingBlockCounters decideWindingBlocks(const BoundaryCaps& caps, const RimBound& rim, const WindingGrid& grid);

}  // namespace voxlab::voxelise
