// Isosurface extraction straight from a sparse volume (issue 14): marching cubes over the bricks
// of cells that can hold a crossing, each brick densified from the tree with a one-sample halo
// (for the gradient normals) and run through the shared tiler (isosurface/tiler_impl.h), vertices
// on brick faces shared by their global edge key. The dense bounding box is never allocated.
//
// The output is the dense run's on the same samples (densify(): the active-voxel bounding box,
// inactive voxels read from the tree): the same vertices bit for bit, the same normals, the same
// triangles (vertex and triangle order differ; with mesh normals the triangles are put in the
// dense cell order first, so the area-weighted sums are the dense run's too). iso.marching_cubes
// runs it serially without row trimming, iso.fast in parallel over bricks with trimming.
//
// This header is OpenVDB-free; the tree is read in sparse_bricks.cpp.
#pragma once

#include <cstdint>
#include <utility>

#include "core/mesh.h"
#include "core/sparse_volume.h"
#include "isosurface/marching_cubes.h"

namespace voxlab::isosurface {

struct SparseExtractOptions {
  McOptions mc;
  /// Cells per brick edge, a multiple of the tree's 8-voxel leaf (rounded up to one).
  int brick_cells = 16;
  bool parallel = false;  ///< bricks in parallel (TBB); the output does not depend on the thread count
  bool trim = false;      ///< the flying-edges row trimming of iso.fast inside each brick
};

struct SparseExtractStats {
  McStats mc;  ///< cells_visited counts the cells of the visited bricks only
  uint64_t bricks_candidate =
      0;  ///< bricks next to a leaf, a tile face between values on both sides of tau, or the shell
  uint64_t bricks_skipped = 0;   ///< candidates whose corner samples provably lie on one side of tau
  uint64_t bricks_visited = 0;   ///< candidates densified and tiled
  uint64_t merged_vertices = 0;  ///< duplicate vertices on brick faces removed by edge key
  uint64_t brick_bytes = 0;      ///< brick meshes, face lists and the key table held until the join
};

/// @brief The isosurface value = tau of a sparse volume, as marchingCubes() of densify(s).
/// An empty grid gives an empty mesh.
/// @throws InputError if tau is NaN or the mesh would exceed 2^32 - 1 vertices
Mesh sparseExtract(const SparseVolume& s, double tau, const SparseExtractOptions& opt = {},
                   SparseExtractStats* stats = nullptr);

/// The value range of the samples densify(s) would hold (every value in the active box, active
/// or not: leaf voxels, tile values, the background); {0, 0} for an empty grid.
std::pair<double, double> sparseSampleRange(const SparseVolume& s);

}  // namespace voxlab::isosurface
