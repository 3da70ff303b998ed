// Mesh voxelisation into a signed distance volume (thesis §5.4–5.6): a state field by scan
// conversion (inside / outside / on, eq. 5.2) with parity or generalised-winding-number signs,
// the narrow band of eq. 5.4, point–triangle distances by the 3D, 2D or an exact method
// (§5.5.2–5.5.4) and triangle culling by plane distance (§5.5.5); the naive all-pairs
// baseline of Table 5.2; and a dense exact mode.
#pragma once

#include <array>

#include <cstdint>
#include <memory>

#include "core/mesh.h"
#include "core/sparse_volume.h"
#include "core/volume.h"
#include "voxelise/triangle_distance.h"

namespace voxlab::voxelise {

enum class SignRule {
  Parity,   ///< odd number of crossings along the row before the voxel (the thesis's closed meshes)
  Winding,  ///< |generalised winding number| >= 1/2 (robust to holes, non-manifold edges; either global orientation)
};

enum class BandMode {
  Narrow,  ///< eq. 5.4: distances only where the renderer needs them, the sign elsewhere
  All,     ///< every voxel (the naive baseline of Table 5.2 when combined with triangles = all)
  Dense,  ///< narrow band as Narrow, then the exact distance of every other voxel (packet BVH queries, closest_packet.h)
};

enum class Candidates {
  All,     ///< every triangle for every voxel (the thesis)
  Binned,  ///< triangles binned into 4^3-voxel bricks by their box grown by the cull radius (beyond the thesis)
};

struct VoxeliseOptions {
  Index3 dims{60, 60, 60};
  Vec3 origin{0, 0, 0};   ///< world position of voxel (0, 0, 0)
  Vec3 spacing{1, 1, 1};  ///< world units per voxel along x, y, z
  SignRule sign = SignRule::Winding;
  BandMode band = BandMode::Narrow;
  DistanceMethod method = DistanceMethod::TwoD;
  bool cull = true;                             ///< §5.5.5: skip triangles whose plane is farther than cull_voxels
  double cull_voxels = 2 * 1.7320508075688772;  ///< 2√3 voxels (of the largest spacing)
  Candidates candidates = Candidates::All;
  bool inside_positive = true;  ///< eq. 5.3; false: inside negative (the OpenVDB convention)
  double far_voxels = 3;        ///< |value| of voxels outside the band (× smallest spacing)
  /// Winding sign: between exact evaluations near a cap, decide by the Biot–Savart bound on how
  /// fast the winding number can change along the row (same signs, far fewer evaluations);
  /// false evaluates every voxel near a cap exactly (the reference the walk is tested against).
  bool winding_walk = true;
  /// Winding sign: decide the voxels near a cap block by block after the scan (decideWindingBlocks
  /// in winding.h: 8^3 tiles halved to single voxels, same signs); false: per row as above.
  bool winding_blocks = true;
};

struct VoxeliseStats {
  uint64_t triangles = 0;
  uint64_t degenerate_triangles = 0;  ///< zero-area triangles (distance to their edges)
  uint64_t voxels = 0;
  uint64_t band_voxels = 0;  ///< voxels whose distance was computed (the thesis's "% of voxels")
  uint64_t on_voxels = 0;    ///< state 0: on the surface
  uint64_t inside_voxels = 0;
  uint64_t distance_computations = 0;      ///< (voxel, triangle) pairs entering the distance function (Table 5.1)
  uint64_t closest_part_computations = 0;  ///< pairs not culled by the plane test: closest part + distance computed
  uint64_t fallback_voxels =
      0;  ///< band voxels with no triangle within the cull radius: searched again without culling (all triangles; binned: an exact BVH query)
  uint64_t far_queries = 0;  ///< dense mode: voxels outside the band whose exact distance was computed
  uint64_t far_nodes = 0;    ///< dense mode: BVH node visits of the far-field packet queries (one per node and brick)
  uint64_t far_pair_tests =
      0;  ///< dense mode: (far voxel, triangle) pairs met in BVH leaves and seeds (float lower bound tested)
  uint64_t far_distances = 0;   ///< dense mode: of those, exact (double) point–triangle distances evaluated
  uint64_t crossings = 0;       ///< row–triangle crossings of the scan conversion (caps included)
  uint64_t boundary_edges = 0;  ///< chain boundary of the mesh (holes), winding sign only
  uint64_t cap_triangles = 0;
  uint64_t exact_winding_voxels = 0;                  ///< voxels near a cap whose winding number was evaluated exactly
  uint64_t winding_block_evaluations = 0;             ///< winding blocks: exact w_C evaluations at block centres
  uint64_t winding_block_voxels = 0;                  ///< winding blocks: voxels near a cap decided by a block's bound
  std::array<uint64_t, 3> winding_blocks_accepted{};  ///< winding blocks decided at once, by edge 8, 4, 2
  uint64_t sparse_blocks = 0;  ///< sparse: 8^3 blocks whose states were computed (those that may hold band voxels)
  uint64_t sparse_leaves = 0;  ///< sparse: of those, the blocks holding band voxels (the grid's leaves)
  double state_ms = 0, band_ms = 0, distance_ms = 0, far_ms = 0;
  double grid_ms = 0;  ///< sparse: the OpenVDB tree from the blocks, flood fill of the signs
};

struct VoxeliseResult {
  Volume<float> sdf;      ///< signed distance (world units); ±far outside the band
  Volume<uint8_t> band;   ///< 1 where the distance was computed (or is 0: on the surface)
  Volume<uint8_t> state;  ///< 0 outside, 1 on, 2 inside
  VoxeliseStats stats;
};

/// @brief Voxelises a triangle mesh. Deterministic for any number of threads.
/// @throws InputError for an empty mesh or a bad grid
VoxeliseResult voxeliseMesh(const Mesh& mesh, const VoxeliseOptions& opt);

/// @brief Voxelises a triangle mesh into a sparse volume: the band voxels of BandMode::Narrow
/// (eq. 5.4) with the same states and distances as voxeliseMesh, active in an OpenVDB float
/// tree; every other voxel reads ±far_voxels by its state (blocks without band voxels are tiles
/// signed by flood fill), voxels outside the grid as the outside. Memory and time follow the
/// surface: only the 8^3 blocks that may hold band voxels are visited, each with a halo of two
/// voxels. Deterministic for any number of threads.
/// @throws InputError for an empty mesh, a bad grid, or a band mode other than Narrow
SparseVolume voxeliseMeshSparse(const Mesh& mesh, const VoxeliseOptions& opt, VoxeliseStats& stats);

/// @brief A cubic grid of n^3 voxels around the mesh's bounding box: isotropic spacing so that the
/// longest extent spans n − 1 − 2·padding voxels, box centred. @throws InputError on an empty mesh
void cubicGridForMesh(const Mesh& mesh, int64_t n, double padding, VoxeliseOptions& opt);

}  // namespace voxlab::voxelise
