#include "isosurface/mc33.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <vector>

#include "core/error.h"
#include "isosurface/fast.h"
#include "isosurface/mc33_tables.h"
#include "isosurface/mc_tables.h"
#include "isosurface/tiler_impl.h"

namespace voxlab::isosurface {

namespace {

using namespace mc33detail;

/// Parameter of the edge vertex from value va (at t = 0) to vb (t = 1), exactly one inside.
inline double edgeParam(double va, double vb, double tau) {
  if (!std::isfinite(va)) return 1;
  if (!std::isfinite(vb)) return 0;
  return std::clamp((tau - va) / (vb - va), 0.0, 1.0);
}

/// Cell-local position of the vertex on cube edge e.
inline Vec3 edgePoint(const double v[8], double tau, int e) {
  const int a = kMcEdgeVertices[size_t(e)][0], b = kMcEdgeVertices[size_t(e)][1];
  const double t = edgeParam(v[a], v[b], tau);
  const auto& oa = kMcVertexOffset[size_t(a)];
  const auto& ob = kMcVertexOffset[size_t(b)];
  return Vec3(oa[0] + t * (ob[0] - oa[0]), oa[1] + t * (ob[1] - oa[1]), oa[2] + t * (ob[2] - oa[2]));
}

/// Mean of the edge points of the edges in `mask` (the cell centre for an empty mask).
inline Vec3 meanEdgePoint(const Vec3 pts[12], uint16_t mask) {
  Vec3 sum;
  int n = 0;
  for (int e = 0; e < 12; ++e)
    if ((mask >> e) & 1) {
      sum += pts[e];
      ++n;
    }
  return n ? sum / double(n) : Vec3(0.5, 0.5, 0.5);
}

}  // namespace

namespace mc33detail {

/// Ring vertex k = C + kRingSpread (A_k - C) (see mc33InteriorPoints()): close to the mean A_k
/// of its neighbours on the cube edges (fewer folded triangles on noise than a tighter ring)
/// but strictly inside the cell even where A_k lies on a cube face.
constexpr double kRingSpread = 0.8;

void interiorPoints(const double v[8], double tau, unsigned c, const uint8_t* verts, int ntri, int ninterior,
                    Vec3* out) {
  if (ninterior <= 0) return;
  Vec3 pts[12];
  if (ninterior == 1) {  // fan vertex: the mean of all the cell's edge points
    const uint16_t used = mcTransverseEdges(uint8_t(c));
    for (int e = 0; e < 12; ++e)
      if ((used >> e) & 1) pts[e] = edgePoint(v, tau, e);
    out[0] = meanEdgePoint(pts, used);
    return;
  }
  // Ring: edge vertices adjacent to each interior vertex.
  uint16_t adj[kMc33MaxInterior] = {};
  for (int t = 0; t < ntri; ++t)
    for (int k = 0; k < 3; ++k) {
      const int id = verts[3 * t + k];
      if (id < kInterior || id >= kInterior + ninterior) continue;
      for (int o = 1; o < 3; ++o) {
        const int other = verts[3 * t + (k + o) % 3];
        if (other < kInterior) adj[id - kInterior] |= uint16_t(1u << other);
      }
    }
  uint16_t all = 0;
  for (int k = 0; k < ninterior; ++k) all |= adj[k];
  for (int e = 0; e < 12; ++e)
    if ((all >> e) & 1) pts[e] = edgePoint(v, tau, e);
  const Vec3 centre = meanEdgePoint(pts, all);
  for (int k = 0; k < ninterior; ++k) out[k] = centre + (meanEdgePoint(pts, adj[k]) - centre) * kRingSpread;
}

}  // namespace mc33detail

void mc33TileCell(const double v[8], double threshold, Mc33CellTiling& out, Mc33Stats* stats) {
  const Tables& T = tables();
  unsigned c = 0;
  double f[8];
  for (int i = 0; i < 8; ++i) {
    f[i] = v[i] - threshold;
    if (v[i] >= threshold) c |= 1u << i;
  }
  out.ntri = 0;
  out.ninterior = 0;
  if (c == 0 || c == 255) return;
  uint64_t face_tests = 0, interior_tests = 0;
  const Tiling& tl = T.cases[c].simple ? T.tilings[T.entries[T.cases[c].entry_base].tiling[0]]
                                       : lookup(c, f, face_tests, interior_tests);
  out.ntri = tl.ntri;
  out.ninterior = tl.ninterior;
  std::copy(tl.verts, tl.verts + 3 * tl.ntri, out.verts);
  if (stats) {
    stats->ambiguous_face_tests += face_tests;
    stats->interior_tests += interior_tests;
    stats->ring_tubes += tl.ring;
  }
}

void mc33InteriorPoints(const double v[8], double threshold, const Mc33CellTiling& tiling, Vec3* out) {
  unsigned c = 0;
  for (int i = 0; i < 8; ++i)
    if (v[i] >= threshold) c |= 1u << i;
  interiorPoints(v, threshold, c, tiling.verts, tiling.ntri, tiling.ninterior, out);
}

template <class T>
Mesh mc33(const Volume<T>& vol, double threshold, const Mc33Options& opt, Mc33Stats* stats) {
  if (std::isnan(threshold)) throw InputError("mc33: threshold is NaN");
  // iso.fast's row passes (isosurface/fast.h) with every transverse cell tiled by mc33TileCell():
  // the same inside test, vertex placement and triangle order as marchingCubes(), planes in
  // parallel with a thread-independent output.
  FastOptions fo;
  fo.mc.shell = opt.shell;
  fo.mc.normals = opt.normals == Mc33Options::Normals::mesh ? McOptions::Normals::mesh : McOptions::Normals::gradient;
  fo.mc.ambiguity = McOptions::Ambiguity::mc33;
  FastStats fs;
  Mesh mesh = fastExtract(vol, threshold, fo, &fs);
  Mc33Stats st = fs.mc33;
  st.cells_visited = fs.mc.cells_visited;
  st.transverse_cells = fs.mc.transverse_cells;
  st.triangles = fs.mc.triangles;
  st.vertices = fs.mc.vertices;
  st.interior_vertices = fs.mc.interior_vertices;
  if (stats) *stats = st;
  return mesh;
}

Mesh mc33(const AnyVolume& vol, double threshold, const Mc33Options& opt, Mc33Stats* stats) {
  return std::visit([&](const auto& v) { return mc33(v, threshold, opt, stats); }, vol);
}

template Mesh mc33<uint8_t>(const Volume<uint8_t>&, double, const Mc33Options&, Mc33Stats*);
template Mesh mc33<int16_t>(const Volume<int16_t>&, double, const Mc33Options&, Mc33Stats*);
template Mesh mc33<uint16_t>(const Volume<uint16_t>&, double, const Mc33Options&, Mc33Stats*);
template Mesh mc33<float>(const Volume<float>&, double, const Mc33Options&, Mc33Stats*);

}  // namespace voxlab::isosurface
