// iso.fast: our best single-threshold extractor, organised as flying edges (Schroeder et al.) is:
// every grid point's inside test packed into bits, then passes over whole rows that count the
// crossed edges and triangles of each row, prefix sums that give every row's first vertex and
// triangle, and a last pass that writes each vertex and triangle once into arrays allocated
// once. Vertex ids come from those row offsets and running counters along the row, not from
// edge caches; transverse cells are found 64 at a time from the bits, and the row trimming of
// flying edges bounds the cells examined. Rows are independent, so the planes run in parallel
// (TBB) and the output is byte-identical for any number of threads. Same tiling, vertices and
// normals as marchingCubes() with the same McOptions (plain table, face decisions or MC33);
// vertices are ordered by edge row (x, y, z edges of row (j, k), then the interior vertices of
// cell row (j, k)), triangles in marchingCubes() order.
#pragma once

#include <cstdint>

#include "core/mesh.h"
#include "core/volume.h"
#include "isosurface/marching_cubes.h"

namespace voxlab::isosurface {

struct FastOptions {
  McOptions mc;
  /// Grid planes per parallel work unit (results never depend on it or on the thread count).
  int chunk_slabs = 8;
};

struct FastStats {
  McStats mc;  ///< cells_visited counts only the cells examined after trimming; work_bytes the bits and row tables
  uint64_t chunks = 0;  ///< parallel work units
};

Mesh fastExtract(const AnyVolume& vol, double tau, const FastOptions& opt = {}, FastStats* stats = nullptr);

}  // namespace voxlab::isosurface
