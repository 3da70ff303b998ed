// Reading a sparse volume without OpenVDB headers: its active voxels leaf by leaf, and the value
// of any voxel through a per-thread accessor. For stages that visit a sparse volume's band (the
// accuracy metrics) and are compiled without OpenVDB (core/sparse_volume_vdb.h is slow to
// compile and memory-hungry).
#pragma once

#include <array>
#include <cstdint>
#include <memory>
#include <vector>

#include "core/sparse_volume.h"

namespace voxlab {

/// The active voxels of one leaf of a float or uint8 sparse volume: voxel index and value (as
/// double) in OpenVDB's leaf order.
struct SparseLeafVoxels {
  std::vector<std::array<int64_t, 3>> index;
  std::vector<double> value;
};

/// @brief The leaves of a sparse volume in the tree's order (deterministic for a given tree).
/// Each entry is read on demand by activeVoxels(leaf).
class SparseLeaves {
 public:
  explicit SparseLeaves(const SparseVolume& v);
  ~SparseLeaves();
  size_t size() const;
  /// The active voxels of leaf `q`, into `out` (cleared first). Safe to call from many threads.
  void activeVoxels(size_t q, SparseLeafVoxels& out) const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

/// @brief Random access to a sparse volume's values (active or not); one per thread.
class SparseProbe {
 public:
  explicit SparseProbe(const SparseVolume& v);
  ~SparseProbe();
  double value(int64_t i, int64_t j, int64_t k);
  bool isActive(int64_t i, int64_t j, int64_t k);

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace voxlab
