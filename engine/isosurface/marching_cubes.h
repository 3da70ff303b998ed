// Marching cubes (thesis §2.2.3): brute-force traversal of every cell in z, y, x order, case
// lookup in the table derived from Table 2.3 (isosurface/mc_tables.h), one shared vertex per
// transverse grid edge.
#pragma once

#include <cstdint>

#include "core/mesh.h"
#include "core/volume.h"

namespace voxlab::isosurface {

/// Options of marchingCubes().
struct McOptions {
  /// @brief Behave as if the volume were surrounded by a one-voxel shell of values below the
  /// threshold (thesis §2.2.1), so surfaces touching the border are closed. The shell is
  /// virtual (nothing is copied) and acts as -infinity: the closing caps lie exactly on the
  /// border faces of the volume.
  bool shell = false;
  /// Vertex normals: from the grey-level gradient (default) or area-weighted from the mesh.
  enum class Normals { gradient, mesh } normals = Normals::gradient;
  /// @brief Ambiguous faces (isosurface/mc_subcases.h): `none` uses the plain case table
  /// (holes are possible, Figure 2.6); `facial` decides each ambiguous face by its facial average
  /// (§2.2.4); `asymptotic` by the asymptotic decider (§2.3.2). Both close the surface.
  /// `mc33`: every transverse cell tiled by MC33 (isosurface/mc33.h), topologically correct
  /// with respect to the trilinear interpolant (beyond the thesis).
  enum class Ambiguity { none, facial, asymptotic, mc33 } ambiguity = Ambiguity::none;
  /// @brief Case table for cells not handled by `ambiguity`: the library's (Table 2.3 with
  /// cases 61 and 111 re-tiled, consistent across every face) or the table derived from
  /// Table 2.3 exactly as printed, whose inconsistent ambiguous faces leave holes (Fig. 2.6).
  enum class Table { library, thesis_printed } table = Table::library;
};

/// Counters of one marchingCubes() run.
struct McStats {
  uint64_t cells_visited = 0;     ///< cells examined; (nx+1)(ny+1)(nz+1) with the shell
  uint64_t transverse_cells = 0;  ///< cells whose case is neither 0 nor 255
  uint64_t ambiguous_cells =
      0;  ///< transverse cells with an ambiguous face (mc33: that needed a face or interior test)
  uint64_t interior_vertices = 0;  ///< vertices inside cells (sub-case loop centres, MC33 interior vertices)
  uint64_t triangles = 0;
  uint64_t vertices = 0;
  uint64_t work_bytes = 0;  ///< the tiler's own working set: edge caches and slab flags
};

/// @brief Extracts the isosurface value = threshold as a triangle mesh.
///
/// A sample is inside iff value >= threshold ("inside or on", eq. 2.5). Each transverse grid
/// edge gets exactly one vertex, linearly interpolated between its two samples and shared by
/// all cells around the edge (a slab-by-slab edge cache of O(nx * ny) indices). Positions are
/// world coordinates (vol.indexToWorld). Triangles are counter-clockwise seen from outside
/// (the low-value side). Gradient normals interpolate vol.gradient() at the two edge ends and
/// point outward (along -gradient); where that gradient vanishes the edge direction from the
/// inside to the outside sample is used, and on the virtual shell the outward border normal.
///
/// @param vol volume; cells are the (nx-1)(ny-1)(nz-1) cubes between samples
/// @param threshold iso value tau (must not be NaN)
/// @param opt shell padding and normal mode
/// @param stats optional counters, overwritten
/// @return mesh with positions, unit normals and triangles
/// @throws InputError if threshold is NaN or the mesh would exceed 2^32 - 1 vertices
template <class T>
Mesh marchingCubes(const Volume<T>& vol, double threshold, const McOptions& opt = {}, McStats* stats = nullptr);

/// @brief marchingCubes() on whichever voxel type the volume holds.
Mesh marchingCubes(const AnyVolume& vol, double threshold, const McOptions& opt = {}, McStats* stats = nullptr);

extern template Mesh marchingCubes<uint8_t>(const Volume<uint8_t>&, double, const McOptions&, McStats*);
extern template Mesh marchingCubes<int16_t>(const Volume<int16_t>&, double, const McOptions&, McStats*);
extern template Mesh marchingCubes<uint16_t>(const Volume<uint16_t>&, double, const McOptions&, McStats*);
extern template Mesh marchingCubes<float>(const Volume<float>&, double, const McOptions&, McStats*);

}  // namespace voxlab::isosurface
