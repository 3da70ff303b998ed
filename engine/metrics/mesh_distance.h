// Surface-to-surface accuracy of a mesh against a reference mesh: symmetric distances by Embree
// point queries (mean, 95th percentile, Hausdorff), volumes by the divergence theorem, and the
// Dice overlap of the two solids voxelised by ray parity.
#pragma once

#include <cstdint>

#include "core/mesh.h"

namespace voxlab::metrics {

class EmbreeScene;

struct SurfaceDistance {
  double mean = 0;  ///< mean of the two directed area-weighted means
  double hd95 = 0;  ///< larger of the two directed area-weighted 95th percentiles
  double max = 0;   ///< Hausdorff distance (over vertices and samples, both directions)
  double mean_ab = 0, mean_ba = 0, max_ab = 0, max_ba = 0;
  uint64_t samples = 0;  ///< point queries made (both directions)
};

/// @brief Samples each mesh at its vertices and at the centroids of its triangles split in four
/// (area-weighted), and measures each sample's exact distance to the other mesh.
SurfaceDistance surfaceDistance(const Mesh& a, const EmbreeScene& sa, const Mesh& b, const EmbreeScene& sb);

/// Signed volume enclosed by a closed, outward-oriented mesh (sum of signed tetrahedra).
double meshVolume(const Mesh& m);

struct Overlap {
  double dice = 0;
  uint64_t voxels_a = 0, voxels_b = 0, voxels_both = 0;
  double voxel = 0;  ///< voxel size used
};
/// @brief Dice coefficient 2|A∩B| / (|A| + |B|) of the solids, each voxelised on one common grid
/// by the parity of its crossings along z through every column centre (closed meshes).
Overlap solidOverlap(const Mesh& a, const Mesh& b, double voxel);

}  // namespace voxlab::metrics
