// iso.fast: our best single-threshold extractor. The shared tiler (isosurface/tiler_impl.h) run
// over fixed chunks of z-slabs in parallel (TBB), with flying-edges-style row trimming (parts of a
// cell row whose four sample rows are constant and equal are skipped unexamined), then the
// chunk meshes are joined in chunk order, merging the vertices on each chunk's bottom plane with
// those on the previous chunk's top plane. The chunking does not depend on the thread count, so
// the output is byte-identical for any number of threads. Same tiling as marchingCubes() with
// the same McOptions (plain table or face decisions); vertex order differs from marchingCubes()
// only in being chunk-major.
#pragma once

#include <cstdint>

#include "core/mesh.h"
#include "core/volume.h"
#include "isosurface/marching_cubes.h"

namespace voxlab::isosurface {

struct FastOptions {
  McOptions mc;
  /// Slabs per chunk (work unit); fixed so results do not depend on the thread count.
  int chunk_slabs = 8;
};

struct FastStats {
  McStats mc;  ///< cells_visited counts only the cells examined after trimming
  uint64_t chunks = 0;
  uint64_t merged_vertices = 0;  ///< duplicate vertices removed at chunk boundaries
  uint64_t chunk_bytes = 0;      ///< chunk meshes and boundary lists held until the join
};

Mesh fastExtract(const AnyVolume& vol, double tau, const FastOptions& opt = {}, FastStats* stats = nullptr);

}  // namespace voxlab::isosurface
