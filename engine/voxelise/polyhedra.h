// Convex polyhedra from exact vertex sets (the test meshes of thesis Table 5.1): the faces are
// the convex hull's facets, each polygon fanned into triangles from its first vertex, so the
// octahedron has 8 triangles, the dodecahedron 36 and the truncated icosahedron (soccer ball,
// 12 pentagons + 20 hexagons) 116, the counts of Table 5.1.
#pragma once

#include <string>
#include <vector>

#include "core/mesh.h"

namespace voxlab::voxelise {

/// Names accepted by polyhedron(): tetrahedron, cube, octahedron, dodecahedron, icosahedron,
/// truncated_icosahedron.
const std::vector<std::string>& polyhedronNames();

/// @brief The polyhedron with circumradius `radius` centred at `centre`, outward counter-clockwise
/// triangles. @throws InputError for an unknown name
Mesh polyhedron(const std::string& name, double radius = 1.0, Vec3 centre = {0, 0, 0});

/// Convex hull facets of a point set (coplanar points merged into one polygon, fanned). Exposed
/// for tests. O(n^4); meant for tens of points.
Mesh convexHullPolygons(const std::vector<Vec3>& pts);

}  // namespace voxlab::voxelise
