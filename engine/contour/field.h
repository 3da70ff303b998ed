// Volume construction from contour slices (thesis §6.9–6.10): every slice gets an NX x NY grid,
// each grid point the field f(x, y) against all contours of its slice — the decision function
// (eq. 6.2) or the signed distance (eq. 6.3), inside positive by the even-odd rule — so the
// stack becomes a volume whose zero isosurface (chapter 2 tilers) is the reconstructed surface.
#pragma once

#include <cstdint>
#include <string>

#include "core/contours.h"
#include "core/sparse_volume.h"
#include "core/volume.h"

namespace voxlab::contour {

struct FieldOptions {
  enum class Function { decision, distance } function = Function::distance;
  /// Distances only where the surface display needs them (eq. 6.4: a voxel is skipped when it
  /// is on a contour, or when it and all its 6-neighbours have uniform 27-neighbourhoods);
  /// every other voxel gets only its sign (± the band value).
  bool narrow_band = true;
  /// The §6.10 sector acceleration: an S x S grid of sectors per slice, each holding the
  /// segments that overlap it; a distance query searches rings of sectors outwards and stops
  /// once no unvisited sector can hold a closer segment. 0: every segment of the slice.
  int sectors = 16;
  /// The grid: nx x ny points over the extent, or a cell size (exactly one of the two).
  int nx = 0, ny = 0;
  double cell_size = 0;
  /// World rectangle [x0, x1] x [y0, y1] of the grid; unset = the contours' bounding box plus
  /// `margin_cells` cells on every side (with cell_size: aligned to multiples of the cell).
  bool has_extent = false;
  double x0 = 0, y0 = 0, x1 = 0, y1 = 0;
  double margin_cells = 2;
  /// Between slices: the thesis uses the slice planes as the volume's z planes and lets the
  /// tiler interpolate linearly. `z_subdivisions` > 1 adds planes between slices, valued by
  /// linear or monotone cubic (Fritsch–Carlson) interpolation along z.
  enum class Between { linear, cubic } between = Between::linear;
  int z_subdivisions = 1;
  /// End caps beyond the outermost slices (one extra plane a slice gap beyond each end):
  /// none = open ends; flat = the cap lies (within 1e-3 of a gap) in the last contour's plane;
  /// half = a dome whose apex is half a slice gap beyond the last contour (f_cap = d - 2 d_max).
  enum class Caps { none, flat, half } caps = Caps::half;
  /// Cancel zero-width channels: collinear segments covering the same stretch an even number
  /// of times (keyhole contours) are removed, so a keyhole reconstructs like nested contours.
  bool cancel_channels = true;
  /// Store the field as a sparse OpenVDB FloatGrid (active = distance voxels) and extract the
  /// dense volume from it; `vdb_path` non-empty also saves the grid.
  bool vdb = true;
  std::string vdb_path;
};

struct FieldStats {
  uint64_t slices = 0;                 ///< input slices (without cap planes)
  uint64_t planes = 0;                 ///< z planes of the output volume
  uint64_t grid_points = 0;            ///< NX * NY * (slices + cap planes)
  uint64_t segments = 0;               ///< contour segments after channel cancellation
  uint64_t segments_cancelled = 0;     ///< segments (or parts) removed as zero-width channels
  uint64_t distance_voxels = 0;        ///< grid points whose distance was computed
  uint64_t distance_computations = 0;  ///< point–segment distance evaluations
  uint64_t on_contour = 0;             ///< grid points exactly on a contour (state 0)
  uint64_t vdb_active_voxels = 0;
  uint64_t vdb_bytes = 0;  ///< memory of the sparse grid (OpenVDB memUsage)
  uint64_t dense_bytes = 0;
  double band_value = 0;  ///< |value| of voxels outside the band
  int nx = 0, ny = 0;
  double hx = 0, hy = 0, dz = 0;
};

/// @brief Builds the field volume of a contour stack (any slice order; slices are sorted).
/// Voxel (i, j, k) lies at (x0 + i hx, y0 + j hy, z_k); the slice planes are volume planes.
/// Deterministic and thread-count independent (TBB over slices).
/// @throws InputError for an empty stack, a bad grid, or slices closer than 1e-9
Volume<float> buildField(const ContourStack& stack, const FieldOptions& opt, FieldStats* stats = nullptr);

/// @brief The same field as a sparse grid, built plane by plane without the dense volume: the
/// grid buildField's `vdb` option stores the volume through (band voxels active, the rest ±band
/// by sign, pruned), so every voxel reads what buildField returns. Memory: the slice planes'
/// states, band flags and values, and the grid. opt.vdb is ignored (the output is the grid).
SparseVolume buildSparseField(const ContourStack& stack, const FieldOptions& opt, FieldStats* stats = nullptr);

/// @brief The segments of one slice after channel cancellation (exposed for tests).
struct Segment {
  Vec2d a, b;
};
/// Squared distance from (px, py) to the segment (the field's point-segment evaluation).
double segmentDistance2(double px, double py, const Segment& s);
std::vector<Segment> sliceSegments(const ContourSlice& slice, bool cancel_channels, uint64_t* cancelled = nullptr);

}  // namespace voxlab::contour
