// Marching tetrahedra (thesis §2.2.1 Figure 2.1, §2.3 Figure 2.8; Payne and Toga): every cell is
// split into five or six tetrahedra and each tetrahedron is tiled with zero, one or two
// triangles (16 cases, 3 up to symmetry). No case is ambiguous, so with a consistent split the
// surface is always closed where it does not leave the volume.
#pragma once

#include <cstdint>

#include "core/mesh.h"
#include "core/volume.h"

namespace voxlab::isosurface {

/// Options of marchingTetrahedra().
struct MtOptions {
  /// @brief Virtual one-voxel shell of values below the threshold around the volume (as
  /// McOptions::shell): surfaces touching the border are closed by caps lying exactly on the
  /// border faces. Nothing is copied; shell samples act as -infinity.
  bool shell = false;
  /// @brief Cell subdivision.
  ///  - five: one central tetrahedron on four alternate corners plus four corner tetrahedra.
  ///    The orientation alternates with the cell parity (i + j + k) & 1 (the mirror-image
  ///    patterns of thesis Figure 2.1), so the central tetrahedra always sit on the grid points
  ///    of even i + j + k and neighbouring cells split their shared face along the same diagonal.
  ///  - six: six tetrahedra sharing the main diagonal (i, j, k)-(i+1, j+1, k+1); every face is
  ///    split along its diagonal from the low to the high corner, so no alternation is needed.
  enum class Split { five, six } split = Split::five;
};

/// Counters of one marchingTetrahedra() run.
struct MtStats {
  uint64_t cells_visited = 0;          ///< (nx-1)(ny-1)(nz-1); (nx+1)(ny+1)(nz+1) with the shell
  uint64_t tetrahedra_visited = 0;     ///< 5 or 6 × cells_visited
  uint64_t transverse_tetrahedra = 0;  ///< tetrahedra with samples on both sides of the threshold
  uint64_t triangles = 0;
  uint64_t vertices = 0;
};

/// @brief Extracts the isosurface value = threshold by marching tetrahedra.
///
/// Conventions as marchingCubes(): a sample is inside iff value >= threshold; positions are
/// world coordinates (vol.indexToWorld); triangles are counter-clockwise seen from outside (the
/// low-value side), also for negative spacings; normals interpolate vol.gradient() at the two
/// ends of the vertex's segment and point outward (along -gradient), falling back to the segment
/// direction from the inside to the outside sample where that gradient vanishes, and to the
/// outward border normal on the virtual shell.
///
/// Each transverse grid segment used by the tetrahedra — cube edge, face diagonal or (six-split)
/// body diagonal — gets exactly one vertex, shared by all tetrahedra around it (slab-by-slab
/// caches of O(nx * ny) indices). The mesh is therefore combinatorially closed, manifold and
/// consistently oriented whenever the surface does not leave the volume (always with the shell).
/// Samples exactly equal to the threshold place vertices on grid points; the triangles there
/// may have zero area but stay combinatorially valid. A quad (two inside, two outside corners)
/// is split along its shorter diagonal.
///
/// @param vol volume; cells are the (nx-1)(ny-1)(nz-1) cubes between samples
/// @param threshold iso value tau (must not be NaN)
/// @param opt shell padding and split
/// @param stats optional counters, overwritten
/// @return mesh with positions, unit normals and triangles
/// @throws InputError if threshold is NaN or the mesh would exceed 2^32 - 1 vertices
template <class T>
Mesh marchingTetrahedra(const Volume<T>& vol, double threshold, const MtOptions& opt = {}, MtStats* stats = nullptr);

/// @brief marchingTetrahedra() on whichever voxel type the volume holds.
Mesh marchingTetrahedra(const AnyVolume& vol, double threshold, const MtOptions& opt = {}, MtStats* stats = nullptr);

extern template Mesh marchingTetrahedra<uint8_t>(const Volume<uint8_t>&, double, const MtOptions&, MtStats*);
extern template Mesh marchingTetrahedra<int16_t>(const Volume<int16_t>&, double, const MtOptions&, MtStats*);
extern template Mesh marchingTetrahedra<uint16_t>(const Volume<uint16_t>&, double, const MtOptions&, MtStats*);
extern template Mesh marchingTetrahedra<float>(const Volume<float>&, double, const MtOptions&, MtStats*);

}  // namespace voxlab::isosurface
