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
#include "isosurface/mc33.h"

namespace voxlab::isosurface {

struct FastOptions {
  McOptions mc;
  /// Grid planes per parallel work unit (results never depend on it or on the thread count).
  int chunk_slabs = 8;
  /// The vertex pass's AVX2 lanes and the count and triangle passes' AVX-512 kernels where the CPU
  /// runs them; false: the scalar passes only (the same mesh, byte for byte; for A/B measurements).
  bool simd = true;
};

struct FastStats {
  McStats mc;      ///< cells_visited counts only the cells examined after trimming; work_bytes the bits and row tables
  Mc33Stats mc33;  ///< ambiguity: mc33 only: face and interior tests, ring tubes
  uint64_t chunks = 0;  ///< parallel work units
};

Mesh fastExtract(const AnyVolume& vol, double tau, const FastOptions& opt = {}, FastStats* stats = nullptr);

/// @brief fastExtract() on a volume of one voxel type (no AnyVolume copy).
/// @throws InputError if tau is NaN or the mesh would exceed 2^32 - 1 vertices
template <class T>
Mesh fastExtract(const Volume<T>& vol, double tau, const FastOptions& opt = {}, FastStats* stats = nullptr);

extern template Mesh fastExtract<uint8_t>(const Volume<uint8_t>&, double, const FastOptions&, FastStats*);
extern template Mesh fastExtract<int16_t>(const Volume<int16_t>&, double, const FastOptions&, FastStats*);
extern template Mesh fastExtract<uint16_t>(const Volume<uint16_t>&, double, const FastOptions&, FastStats*);
extern template Mesh fastExtract<float>(const Volume<float>&, double, const FastOptions&, FastStats*);

}  // namespace voxlab::isosurface
