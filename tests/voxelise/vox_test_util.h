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

}  // namespace voxlab::voxelise::testutil
