// Embedded test data for the contour reconstruction (chapter 6): the synthetic contour stacks
// of Table 6.1 and analytic phantom solids (whose meshes are the ground truth when sliced).
#pragma once

#include <string>
#include <vector>

#include "core/contours.h"
#include "core/mesh.h"

namespace voxlab::contour {

/// @brief One Table 6.1 case: its contours in a resolution x resolution square, and the grid the
/// thesis used (NX = NY = grid over [0, resolution]^2).
struct SyntheticCase {
  ContourStack stack;
  double resolution = 200;
  int grid = 50;
  double slice_gap = 20;
};
/// Names: 1to2, 1to2_complex, 1to4, 3to5, 1_2_3, s_to_o, c_hulls, spiral, offset, overlap, interior.
std::vector<std::string> syntheticCaseNames();
/// @throws InputError for an unknown name (listing the known ones)
SyntheticCase syntheticCase(const std::string& name);

/// @brief Analytic phantom solid (inside f > 0; f is a signed distance or close to one).
struct Phantom {
  std::string shape;
  double exact_volume = 0;
  int genus = 0;
  int components = 1;
  Vec3 lo, hi;  ///< bounding box of the solid
  double value(const Vec3& p) const;
};
/// Shapes: sphere (r = 20), torus_z (R = 20, r = 8, axis z: holes in the slices), torus_x (axis x:
/// slices branch 2 <-> 1), two_spheres (r = 14 at x = +-12, merging), ellipsoid (semi-axes 24, 16,
/// 10, rotated 30 deg about x then 20 deg about y). All centred at the origin.
std::vector<std::string> phantomNames();
Phantom phantom(const std::string& shape);
/// Ground-truth mesh of a phantom: marching cubes of its field at spacing @p h (vertex error
/// O(h^2 / radius): about 1e-3 at h = 0.25).
Mesh phantomMesh(const Phantom& ph, double h);

}  // namespace voxlab::contour
