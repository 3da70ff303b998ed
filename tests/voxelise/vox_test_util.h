// Shared helpers of the voxelisation tests.
#pragma once

#include <gtest/gtest.h>
#include <tbb/global_control.h>

#include <cstring>
#include <iostream>

#include "voxelise/voxelise.h"

namespace voxlab::voxelise::testutil {

/// voxeliseMesh with at most `threads` TBB worker threads.
inline VoxeliseResult voxeliseWithThreads(const Mesh& m, const VoxeliseOptions& o, size_t threads) {
  tbb::global_control c(tbb::global_control::max_allowed_parallelism, threads);
  return voxeliseMesh(m, o);
}

/// The state field with and without the Biot–Savart walk (exact distances, binned candidates on
/// the grid of `o`): identical bytes, fewer evaluations. `walk_out` receives the walk's result.
inline void expectWalkChangesNothing(const Mesh& m, VoxeliseOptions o, VoxeliseResult* walk_out = nullptr) {
  o.method = DistanceMethod::Exact;
  o.candidates = Candidates::Binned;
  o.winding_blocks = false;
  o.winding_walk = true;
  VoxeliseResult walk = voxeliseMesh(m, o);
  o.winding_walk = false;
  const VoxeliseResult every = voxeliseMesh(m, o);
  ASSERT_GT(every.stats.exact_winding_voxels, 0u);
  EXPECT_LT(walk.stats.exact_winding_voxels, every.stats.exact_winding_voxels);
  ASSERT_EQ(walk.state.size(), every.state.size());
  EXPECT_EQ(std::memcmp(walk.state.data(), every.state.data(), walk.state.size()), 0);
  EXPECT_EQ(std::memcmp(walk.sdf.data(), every.sdf.data(), walk.sdf.size() * sizeof(float)), 0);
  std::cout << "[ walk     ] exact winding evaluations " << walk.stats.exact_winding_voxels << " of "
            << every.stats.exact_winding_voxels << "\n";
  if (walk_out) *walk_out = std::move(walk);
}

/// The state field decided block by block against every voxel near a cap evaluated exactly
/// (exact distances, binned candidates on the grid of `o`): identical bytes; every voxel the
/// reference evaluates is either evaluated or decided by a block. `blocks_out` receives the
/// blocks' result.
inline void expectBlocksChangeNothing(const Mesh& m, VoxeliseOptions o, VoxeliseResult* blocks_out = nullptr) {
  o.method = DistanceMethod::Exact;
  o.candidates = Candidates::Binned;
  o.winding_blocks = true;
  VoxeliseResult blocks = voxeliseMesh(m, o);
  o.winding_blocks = false;
  o.winding_walk = false;
  const VoxeliseResult every = voxeliseMesh(m, o);
  const VoxeliseStats &b = blocks.stats, &e = every.stats;
  ASSERT_GT(e.exact_winding_voxels, 0u);
  EXPECT_EQ(b.exact_winding_voxels + b.winding_block_voxels, e.exact_winding_voxels);
  EXPECT_LT(b.exact_winding_voxels + b.winding_block_evaluations, e.exact_winding_voxels);
  ASSERT_EQ(blocks.state.size(), every.state.size());
  EXPECT_EQ(std::memcmp(blocks.state.data(), every.state.data(), blocks.state.size()), 0);
  EXPECT_EQ(std::memcmp(blocks.sdf.data(), every.sdf.data(), blocks.sdf.size() * sizeof(float)), 0);
  std::cout << "[ blocks   ] exact " << b.exact_winding_voxels << " + centres " << b.winding_block_evaluations << " of "
            << e.exact_winding_voxels << "; accepted by edge 8/4/2: " << b.winding_blocks_accepted[0] << "/"
            << b.winding_blocks_accepted[1] << "/" << b.winding_blocks_accepted[2] << "\n";
  if (blocks_out) *blocks_out = std::move(blocks);
}

}  // namespace voxlab::voxelise::testutil
