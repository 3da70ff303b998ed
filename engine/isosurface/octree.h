// The Branch-On-Need octree (BONO) of Wilhelms & Van Gelder, built as thesis §2.4.2 describes:
// levels counted by the `place` loop, branch codes p_i = bit k of the range r_i, child ranges
// by eq. 2.6 and origins by eq. 2.7; every node keeps the minimum and maximum of its subtree.
// A query for threshold tau walks the tree, pruning nodes with no sample on each side of tau,
// and sets the cells of the selected leaves (1 to 8 cells each) in a CellMask; the shared tiler
// then tiles them in marching-cubes order, so only the traversal differs from marching cubes.
#pragma once

#include <cstdint>
#include <vector>

#include "core/mesh.h"
#include "core/volume.h"
#include "isosurface/cell_grid.h"
#include "isosurface/marching_cubes.h"

namespace voxlab::isosurface {

/// Counters of one octree query.
struct OctreeQueryStats {
  uint64_t nodes_visited = 0;    ///< nodes whose min/max was tested
  uint64_t leaves_selected = 0;  ///< leaves straddling tau
  uint64_t candidate_cells = 0;  ///< cells of the selected leaves (handed to the tiler)
  uint64_t mask_bytes = 0;       ///< bit volume of candidate cells
};

class BonoOctree {
 public:
  BonoOctree() = default;

  /// @brief Builds the BONO over the cells of `vol` (padded by the virtual shell if `shell`).
  /// Leaf min/max are computed in parallel (TBB) with a deterministic result.
  static BonoOctree build(const AnyVolume& vol, bool shell);

  /// @brief Sets in `mask` (a CellMask of grid()) every cell of every leaf whose subtree has a
  /// sample below tau and one at or above it (a shell sample counts as -infinity).
  void candidates(double tau, CellMask& mask, OctreeQueryStats* stats = nullptr) const;

  const CellGrid& grid() const { return grid_; }
  VoxelType type() const { return type_; }
  uint64_t numNodes() const { return num_nodes_; }
  uint64_t numLeaves() const { return num_nodes_ - num_internal_; }
  int depth() const { return int(place_.size()); }
  /// First node of each level (the thesis's place[]).
  const std::vector<uint64_t>& place() const { return place_; }
  /// @brief Node count the thesis's loop predicts for this grid (1 + sum over levels of
  /// prod((r_i >> k) + 1)); equals numNodes().
  static uint64_t thesisNodeCount(const CellGrid& g);
  /// @brief "Space required": min and max per node in the voxel type, one byte of branch code
  /// and flags per node, a 32-bit first-child index per internal node.
  uint64_t bytes() const;

 private:
  CellGrid grid_;
  VoxelType type_ = VoxelType::f32;
  int top_k_ = 0;
  uint64_t num_nodes_ = 0, num_internal_ = 0;
  std::vector<uint64_t> place_;
  // Per node (breadth-first, children of a node contiguous): code = branch bits p (bits 0-2)
  // | 8 if the subtree touches the shell; min/max as raw voxel values of type_.
  std::vector<uint8_t> code_;
  std::vector<uint32_t> first_child_;  ///< internal nodes only
  std::vector<uint8_t> minmax_;        ///< 2 * sizeof(voxel) bytes per node
  template <class T>
  friend struct OctreeImpl;
};

/// @brief Extracts the isosurface through the octree's candidate cells with the shared tiler.
/// The mesh equals marchingCubes(vol, tau, opt) exactly (same vertices, same order).
Mesh extractOctree(const BonoOctree& tree, const AnyVolume& vol, double tau, const McOptions& opt,
                   McStats* stats = nullptr, OctreeQueryStats* qstats = nullptr);

}  // namespace voxlab::isosurface
