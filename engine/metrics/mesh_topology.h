// Combinatorial topology of a triangle mesh straight from its index arrays (no OpenMesh, which
// refuses non-manifold faces): boundary / non-manifold / inconsistently oriented edges,
// connected components, Euler characteristic.
#pragma once

#include <cstdint>

#include "core/mesh.h"

namespace voxlab::metrics {

/// @brief Topology counts of a mesh.
///
/// Degenerate triangles (a repeated vertex index) and duplicates (the vertex set of an earlier
/// triangle, in either orientation) are counted and otherwise ignored; every other count is
/// over the remaining distinct triangles F and the vertices they reference (unreferenced
/// vertices are not counted). Edges are the undirected vertex pairs of those triangles, so a
/// repeated face shows as a duplicate, not as a third sheet on its edges.
struct TopologyReport {
  uint64_t vertices = 0;              ///< V: distinct vertices referenced by non-degenerate triangles
  uint64_t triangles = 0;             ///< all triangles of the mesh, degenerate ones included
  uint64_t edges = 0;                 ///< E: distinct undirected edges
  uint64_t boundary_edges = 0;        ///< edges used by exactly one triangle
  uint64_t nonmanifold_edges = 0;     ///< edges used by three or more triangles
  uint64_t inconsistent_edges = 0;    ///< edges used by two triangles traversing it in the same direction
  uint64_t nonmanifold_vertices = 0;  ///< vertices whose neighbourhood is no disc: bow-ties, ends of non-manifold edges
  uint64_t components = 0;            ///< connected components of triangles sharing a vertex
  uint64_t degenerate_triangles = 0;  ///< triangles with a repeated vertex index
  uint64_t zero_area_triangles = 0;   ///< non-degenerate triangles whose positions are collinear
  uint64_t duplicate_triangles = 0;   ///< triangles with the same vertex set as an earlier one
  int64_t euler = 0;                  ///< V - E + F
  bool watertight = false;            ///< F > 0, no boundary or non-manifold edges, no duplicates (closed surface)
  bool manifold = false;              ///< no non-manifold edges or vertices, no duplicates
  bool oriented = false;              ///< no inconsistent edges (every two-triangle edge used in both directions)
};

/// @brief Computes the TopologyReport of `m` with sorted edge and incidence lists:
/// O(F log F), deterministic.
TopologyReport meshTopology(const Mesh& m);

}  // namespace voxlab::metrics
