// Index-to-world orientation of volume files and the canonical frame every reader delivers.
//
// World frame: LPS (x toward the patient's left, y toward posterior, z toward superior, in the
// file's length unit, normally mm), the frame of DICOM and so of RT Structure Set contours.
// NIfTI (RAS) and NRRD files in a RAS or LAS `space` are converted into it; NRRD files without
// an anatomical space (no `space`, scanner-xyz, 3D-right-handed, 3D-left-handed) keep their
// coordinates as they are.
//
// Canonical volume: index axis i runs along +x, j along +y, k along +z with positive spacing,
// so index-to-world is origin + (i, j, k) * spacing (core/volume.h). Axis-aligned files whose
// axes are flipped or permuted are reordered voxel by voxel into that layout (exact, no
// interpolation); oblique files are refused with a message naming their matrix.
#pragma once

#include <array>
#include <string>

#include "core/volume.h"

namespace voxlab::io {

/// @brief Index-to-world affine: world = m * (i, j, k, 1); rows x, y, z (the fourth row is
/// 0 0 0 1 and not stored); column c < 3 is the world step of index axis c, column 3 the world
/// position of voxel (0, 0, 0).
struct Affine {
  std::array<std::array<double, 4>, 3> m{{{1, 0, 0, 0}, {0, 1, 0, 0}, {0, 0, 1, 0}}};
  bool operator==(const Affine& o) const { return m == o.m; }
};

/// Anatomical meaning of a file's world coordinates.
enum class WorldSpace { LPS, RAS, LAS, Unlabelled };

/// @brief The same matrix in LPS: RAS negates the x and y rows, LAS the y row; LPS and
/// Unlabelled are returned unchanged.
Affine toLps(const Affine& a, WorldSpace s);

/// @brief How a file's voxel order maps onto the canonical one.
struct Orientation {
  Affine file;       ///< the file's index-to-world, in LPS
  Affine canonical;  ///< after reordering: diagonal spacing and the origin
  /// File axis that runs along world axis a (0 = x, 1 = y, 2 = z) ...
  std::array<int, 3> file_axis{0, 1, 2};
  /// ... and whether it runs against it (the canonical order reverses that file axis).
  std::array<bool, 3> flipped{false, false, false};
  Index3 canonical_dims{1, 1, 1};

  bool reorders() const;
  Vec3 spacing() const { return {canonical.m[0][0], canonical.m[1][1], canonical.m[2][2]}; }
  Vec3 origin() const { return {canonical.m[0][3], canonical.m[1][3], canonical.m[2][3]}; }
};

/// Off-axis components at most this fraction of their axis step count as zero (float
/// quaternions and matrices written by scanners carry ~1e-8 of rounding).
constexpr double kAxisAlignedTolerance = 1e-6;

/// @brief Places a file of `dims` voxels with index-to-world `lps` in the canonical frame.
/// @throws InputError for a singular or non-finite matrix, and for an oblique one: "<file>:
///         oblique orientation (index-to-world [[...]]): axis 0 is 14.0° off the nearest world
///         axis; voxlab reads axis-aligned volumes only (resample the file onto an axis-aligned
///         grid first)".
Orientation canonicalOrientation(const Affine& lps, const Index3& dims, const std::string& file);

/// @brief Reorders a volume read in file order (dims as in the file) into the canonical order
/// of @p o and sets its spacing and origin. Flips alone are done in place; a permutation copies
/// the voxels into a new volume.
AnyVolume reorient(AnyVolume file_order, const Orientation& o);

/// @brief What a volume file's header says, checked against the file without reading the samples.
struct VolumeHeader {
  Index3 dims{0, 0, 0};               ///< as stored in the file (file axis order)
  std::string type;                   ///< stored sample type, e.g. "int16" or "double"
  VoxelType loaded = VoxelType::f32;  ///< type of the volume the reader returns
  Orientation orientation;
};

/// @brief The 4x4 matrix as text, rows in brackets: "[[-0.9,0,0,120],[0,0.9,0,-80],[0,0,1.5,-40],[0,0,0,1]]".
std::string affineText(const Affine& a);

}  // namespace voxlab::io
