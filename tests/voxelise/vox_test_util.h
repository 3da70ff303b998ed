// Shared helpers of the voxelisation tests.
#pragma once

#include <tbb/global_control.h>

#include "voxelise/voxelise.h"

namespace voxlab::voxelise::testutil {

/// voxeliseMesh with at most `threads` TBB worker threads.
inline VoxeliseResult voxeliseWithThreads(const Mesh& m, const VoxeliseOptions& o, size_t threads) {
  tbb::global_control c(tbb::global_control::max_allowed_parallelism, threads);
  return voxeliseMesh(m, o);
}

}  // namespace voxlab::voxelise::testutil
