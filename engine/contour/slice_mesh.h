// Cutting a triangle mesh with planes z = const: the contour stacks whose ground truth is the
// mesh itself (reconstruction accuracy, §6.13), and the contour-fidelity check of a
// reconstructed surface (its cut at each input plane against the input contour).
#pragma once

#include <string>
#include <vector>

#include "core/contours.h"
#include "core/mesh.h"

namespace voxlab::contour {

struct Polyline {
  std::vector<Vec2d> points;
  bool closed = false;
};

/// @brief The intersection of the mesh with the plane z = @p z as chained polylines.
/// Vertices exactly on the plane count as above it (symbolic perturbation), so every crossing
/// edge has one point and no triangle is cut twice. Each crossing point is computed from its
/// edge's two vertices in index order (bit-identical in both triangles). Closed loops come from
/// a closed, consistently oriented mesh; open polylines from boundary edges.
/// @param nonmanifold set to true when an edge is cut by more than two triangles
std::vector<Polyline> slicePlane(const Mesh& mesh, double z, bool* nonmanifold = nullptr);

/// Plane positions: z0 + k * spacing strictly inside (zmin, zmax); z0 defaults to the centre of
/// the range plus half a spacing (the planes leave equal gaps at both ends, none tangent).
std::vector<double> planePositions(double zmin, double zmax, double spacing, bool has_first = false, double first = 0);

/// @brief Contour stack of a closed mesh cut at planePositions(). Loops of fewer than 3 distinct
/// points (tangent touches) are dropped and counted in @p dropped.
/// @throws InputError when a cut is open (the mesh has holes) or non-manifold, naming the plane
ContourStack sliceMesh(const Mesh& mesh, double spacing, bool has_first, double first, size_t* dropped = nullptr);

}  // namespace voxlab::contour
