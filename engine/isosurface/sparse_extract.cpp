// sparseExtract(): the bricks of planBricks() (sparse_bricks.cpp) densified with a one-sample
// halo and tiled by the shared tiler as parts of the dense volume over the active box (TileFrame),
// then joined: a vertex on a brick face is created by every brick whose cells use its edge, and
// the first one in brick order (z, y, x) keeps it. The brick order and the bricks' contents do
// not depend on the thread that tiles them, so the output is the same for any thread count.
#include "isosurface/sparse_extract.h"

#include <tbb/enumerable_thread_specific.h>
#include <tbb/parallel_for.h>

#include <algorithm>
#include <cmath>
#include <memory>
#include <numeric>
#include <vector>

#include "core/error.h"
#include "isosurface/sparse_internal.h"
#include "isosurface/tiler_impl.h"

namespace voxlab::isosurface {
namespace {

using detail::CellBox;
using detail::kNoVertex;
using detail::PlaneVertex;
using detail::TileFrame;
using sparse_internal::BrickPlan;

/// What one brick produced, held until the join.
struct Brick {
  Mesh mesh;
  McStats st;
  std::vector<PlaneVertex> faces;  ///< (dense edge key, local vertex) on the brick's faces
  std::vector<uint64_t> cells;     ///< dense cell key per triangle (mesh normals only)
  std::vector<uint32_t> remap;     ///< local vertex -> output vertex
  uint32_t first_new = 0;          ///< output index of the brick's first own vertex
};

/// The brick's voxels: its cells' corners and the one-sample halo the central differences read,
/// clipped to D (where the dense run's differences are one-sided too).
void brickVoxels(const BrickPlan& p, const Index3& b, Index3& v0, Index3& v1) {
  for (int a = 0; a < 3; ++a) {
    v0[a] = std::max(b[a] * p.size - 1, p.lo[a]);
    v1[a] = std::min(b[a] * p.size + p.size + 1, p.hi[a]);
  }
}

/// The brick's cells of D in the grid of its volume (grid point = voxel - v0 + pad).
CellBox brickCells(const BrickPlan& p, const Index3& b, const Index3& v0) {
  int64_t c0[3], c1[3];
  for (int a = 0; a < 3; ++a) {
    c0[a] = std::max(b[a] * p.size, p.lo[a] - p.pad) - v0[a] + p.pad;
    c1[a] = std::min(b[a] * p.size + p.size, p.hi[a] + p.pad) - v0[a] + p.pad;
  }
  return {c0[0], c1[0], c0[1], c1[1], c0[2], c1[2]};
}

/// One thread's tiler, brick volume and scratch outputs, reused for each brick it tiles: a brick
/// is tiled into the scratch (whose capacity stays) and copied out at its exact size, so the
/// bricks held until the join carry no growth slack.
template <class T>
struct Worker {
  Volume<T> vol;
  std::unique_ptr<detail::CellTiler<T>> tiler;
  Mesh mesh;
  std::vector<PlaneVertex> faces;
  std::vector<uint64_t> cells;
};

/// The worker's scratch outputs moved into the brick at their exact sizes.
template <class T>
void keepExact(Worker<T>& w, Brick& out) {
  out.mesh.positions.assign(w.mesh.positions.begin(), w.mesh.positions.end());
  out.mesh.normals.assign(w.mesh.normals.begin(), w.mesh.normals.end());
  out.mesh.triangles.assign(w.mesh.triangles.begin(), w.mesh.triangles.end());
  out.faces.assign(w.faces.begin(), w.faces.end());
  out.cells.assign(w.cells.begin(), w.cells.end());
  w.mesh.positions.clear();
  w.mesh.normals.clear();
  w.mesh.triangles.clear();
  w.faces.clear();
  w.cells.clear();
}

template <class T>
void tileBrick(const SparseVolume& s, const BrickPlan& p, const Index3& b, double tau, const SparseExtractOptions& opt,
               Worker<T>& w, Brick& out) {
  Index3 v0, v1;
  brickVoxels(p, b, v0, v1);
  if (w.vol.empty()) w.vol = Volume<T>(1, 1, 1, p.spacing, p.origin);
  sparse_internal::fetchBox(s, v0, v1, w.vol);
  TileFrame f;
  f.origin = p.origin;
  for (int a = 0; a < 3; ++a) {
    f.off[a] = v0[a] - p.lo[a];
    f.dims[a] = p.hi[a] - p.lo[a] + 1;
  }
  if (!w.tiler) w.tiler = std::make_unique<detail::CellTiler<T>>(w.vol, tau, opt.mc, w.mesh);
  detail::CellTiler<T>& t = *w.tiler;
  t.rebind(w.vol, f, w.mesh);
  const CellBox box = brickCells(p, b, v0);
  t.recordBoxFaces(box, &w.faces);
  if (opt.mc.normals == McOptions::Normals::mesh) t.recordTriangleCells(&w.cells);
  t.tileBox(box, out.st, opt.trim);
  t.finish(out.st, /*mesh_normals=*/false);
  keepExact(w, out);
}

template <class T>
std::vector<Brick> tileBricks(const SparseVolume& s, const BrickPlan& p, double tau, const SparseExtractOptions& opt,
                              uint64_t& work_bytes) {
  std::vector<Brick> bricks(p.bricks.size());
  tbb::enumerable_thread_specific<Worker<T>> workers;
  const auto body = [&](int64_t c0, int64_t c1) {
    Worker<T>& w = workers.local();
    for (int64_t c = c0; c < c1; ++c) tileBrick(s, p, p.bricks[size_t(c)], tau, opt, w, bricks[size_t(c)]);
  };
  const int64_t n = int64_t(bricks.size());
  if (opt.parallel)
    tbb::parallel_for(tbb::blocked_range<int64_t>(0, n, 4),
                      [&](const tbb::blocked_range<int64_t>& r) { body(r.begin(), r.end()); });
  else body(0, n);
  work_bytes = 0;
  for (const Worker<T>& w : workers)
    if (w.tiler) work_bytes += w.tiler->workBytes() + w.vol.bytes();
  return bricks;
}

/// Output indices: a face vertex already created by an earlier brick (same edge key) maps to
/// it, every other vertex gets the next index, in brick order.
uint64_t numberVertices(std::vector<Brick>& bricks, SparseExtractStats& ss) {
  size_t nfaces = 0;
  for (const Brick& b : bricks) nfaces += b.faces.size();
  sparse_internal::KeyMap keys(nfaces);
  uint64_t next = 0;
  for (Brick& b : bricks) {
    b.remap.assign(b.mesh.numVertices(), kNoVertex);
    for (const auto& [key, idx] : b.faces) {
      const uint32_t g = keys.find(key, kNoVertex);
      if (g == kNoVertex) continue;
      b.remap[idx] = g;
      ++ss.merged_vertices;
    }
    b.first_new = uint32_t(next);
    for (uint32_t& m : b.remap)
      if (m == kNoVertex) m = uint32_t(next++);
    if (next >= uint64_t(kNoVertex)) throw InputError("sparseExtract: the mesh exceeds 2^32 - 1 vertices");
    for (const auto& [key, idx] : b.faces) keys.findOrInsert(key, b.remap[idx]);
  }
  ss.brick_bytes += keys.bytes();
  return next;
}

/// Copies the bricks' vertices and triangles to their output places (in parallel when asked).
Mesh joinBricks(std::vector<Brick>& bricks, uint64_t nvertices, bool normals, bool parallel) {
  Mesh out;
  std::vector<size_t> tri_off(bricks.size() + 1, 0);
  for (size_t c = 0; c < bricks.size(); ++c) tri_off[c + 1] = tri_off[c] + bricks[c].mesh.triangles.size();
  out.positions.resize(size_t(nvertices) * 3);
  if (normals) out.normals.resize(size_t(nvertices) * 3);
  out.triangles.resize(tri_off.back());
  const auto copy = [&](int64_t c0, int64_t c1) {
    for (int64_t c = c0; c < c1; ++c) {
      const Brick& b = bricks[size_t(c)];
      for (size_t v = 0; v < b.remap.size(); ++v) {
        const uint32_t g = b.remap[v];
        if (g < b.first_new) continue;  // an earlier brick's vertex
        std::copy_n(&b.mesh.positions[3 * v], 3, &out.positions[size_t(g) * 3]);
        if (normals) std::copy_n(&b.mesh.normals[3 * v], 3, &out.normals[size_t(g) * 3]);
      }
      uint32_t* dst = out.triangles.data() + tri_off[size_t(c)];
      for (uint32_t t : b.mesh.triangles) *dst++ = b.remap[t];
    }
  };
  const int64_t n = int64_t(bricks.size());
  if (parallel)
    tbb::parallel_for(tbb::blocked_range<int64_t>(0, n, 16),
                      [&](const tbb::blocked_range<int64_t>& r) { copy(r.begin(), r.end()); });
  else copy(0, n);
  return out;
}

/// Mesh normals: the triangles in the dense run's order (by dense cell, each cell's triangles in
/// tiling order) first, so every vertex sums the same areas in the same order.
void meshNormalsInDenseOrder(const std::vector<Brick>& bricks, Mesh& m) {
  std::vector<uint64_t> cell;
  cell.reserve(m.numTriangles());
  for (const Brick& b : bricks) cell.insert(cell.end(), b.cells.begin(), b.cells.end());
  std::vector<uint32_t> order(cell.size());
  std::iota(order.begin(), order.end(), 0u);
  std::stable_sort(order.begin(), order.end(), [&](uint32_t a, uint32_t b) { return cell[a] < cell[b]; });
  MeshArray<uint32_t> tris(m.triangles.size());
  for (size_t t = 0; t < order.size(); ++t) std::copy_n(&m.triangles[3 * size_t(order[t])], 3, &tris[3 * t]);
  m.triangles = std::move(tris);
  m.computeVertexNormals();
}

void addCounts(const std::vector<Brick>& bricks, SparseExtractStats& ss) {
  for (const Brick& b : bricks) {
    ss.mc.cells_visited += b.st.cells_visited;
    ss.mc.transverse_cells += b.st.transverse_cells;
    ss.mc.ambiguous_cells += b.st.ambiguous_cells;
    ss.mc.interior_vertices += b.st.interior_vertices;
    ss.brick_bytes += b.mesh.bytes() + b.faces.size() * sizeof(PlaneVertex) + b.cells.size() * sizeof(uint64_t) +
                      b.remap.size() * sizeof(uint32_t);
  }
}

template <class T>
Mesh extract(const SparseVolume& s, double tau, const SparseExtractOptions& opt, SparseExtractStats& ss) {
  const BrickPlan p = sparse_internal::planBricks(s, tau, opt.mc.shell, opt.brick_cells);
  ss.bricks_candidate = p.candidates;
  ss.bricks_skipped = p.skipped;
  ss.bricks_visited = p.bricks.size();
  if (p.bricks.empty()) return Mesh{};
  std::vector<Brick> bricks = tileBricks<T>(s, p, tau, opt, ss.mc.work_bytes);
  addCounts(bricks, ss);
  const uint64_t nv = numberVertices(bricks, ss);
  Mesh m = joinBricks(bricks, nv, opt.mc.normals == McOptions::Normals::gradient, opt.parallel);
  if (opt.mc.normals == McOptions::Normals::mesh) meshNormalsInDenseOrder(bricks, m);
  return m;
}

}  // namespace

Mesh sparseExtract(const SparseVolume& s, double tau, const SparseExtractOptions& opt, SparseExtractStats* stats) {
  if (std::isnan(tau)) throw InputError("sparseExtract: threshold is NaN");
  SparseExtractStats ss;
  Mesh m = s.type() == VoxelType::f32 ? extract<float>(s, tau, opt, ss) : extract<uint8_t>(s, tau, opt, ss);
  ss.mc.triangles = m.numTriangles();
  ss.mc.vertices = m.numVertices();
  if (stats) *stats = ss;
  return m;
}

}  // namespace voxlab::isosurface
